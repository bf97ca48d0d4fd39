package org.traindyn.packaging;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static org.traindyn.testing.Tolerances.REFERENCE_TIME_SHARE;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.DataInputStream;
import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.jar.Attributes;
import java.util.jar.JarEntry;
import java.util.jar.JarFile;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.cli.Main;

/**
 * Checks {@code traindyn-standalone.jar} as a user gets it: alone on the class path of a fresh JVM, the way an
 * AnyLogic model or an application that carries its own Jackson or Commons Math loads it.
 *
 * <p>An integration test (failsafe, {@code mvn verify}): the JAR is built in {@code package}, after the unit
 * tests. To check another use of the JAR, add a probe program as a text block and a test that
 * {@link #compile}s and {@link #runJava runs} it, as {@link #javaProgramComputesARunningTimeWithTheJarAlone}.
 */
class StandaloneJarIT {

    private static final String SHADED = "org.traindyn.shaded.";
    /** Class-file major version of Java 11, the release of AnyLogic 8.7/8.8 (DESIGN.md §4.4). */
    private static final int JAVA_11 = 55;
    private static final long TIMEOUT_S = 120;
    /** The repository root, where the tests run (root POM): README.md, examples/data and ../shared are there. */
    private static final Path BASEDIR = Paths.get("").toAbsolutePath();

    /** A class or two of each bundled library, to be loadable only under its relocated name. */
    private static final List<String> ONE_CLASS_PER_LIBRARY = List.of(
            "org.apache.commons.math3.analysis.solvers.BrentSolver",
            "org.apache.commons.math3.ode.nonstiff.DormandPrince54Integrator",
            "com.fasterxml.jackson.core.JsonFactory",
            "com.fasterxml.jackson.databind.ObjectMapper",
            "com.fasterxml.jackson.annotation.JsonProperty",
            "com.fasterxml.jackson.dataformat.yaml.YAMLFactory",
            "org.yaml.snakeyaml.Yaml",
            "com.fasterxml.jackson.dataformat.xml.XmlFactory",
            "com.ctc.wstx.stax.WstxInputFactory",
            "org.codehaus.stax2.XMLStreamReader2");

    /**
     * Computes the running time of OSRD's standard train (DESIGN.md §5: 416.7 s) with the paper's and the
     * adaptive integrator, then reports which of the class names in its arguments load.
     */
    private static final String RUNNING_TIME_PROBE = """
            import org.traindyn.TrainCharacteristics;
            import org.traindyn.Vehicle;
            import org.traindyn.physics.DavisResistance;
            import org.traindyn.physics.TabulatedTractiveEffort;
            import org.traindyn.physics.integration.DormandPrinceIntegrator;
            import org.traindyn.runtime.Route;
            import org.traindyn.runtime.RunningTimeCalculator;
            import org.traindyn.units.Speed;

            public class RunningTimeProbe {
                public static void main(String[] args) {
                    double vmax = 83.33333333333333;
                    TrainCharacteristics train = TrainCharacteristics.builder("OSRD standard train")
                            .vehicle(Vehicle.tractionUnit("standard").massKg(850_000).rotatingMassFactor(1.05)
                                    .lengthM(400).maxSpeed(Speed.ofMps(vmax)).build())
                            .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(new double[] {0, vmax},
                                    new double[] {450_000, 180_000}))
                            .resistance(new DavisResistance(5525.0, 244.8, 13.2192))
                            .brakingDecelerationMps2(0.5)
                            .build();
                    Route route = Route.builder("osrd").section(0, 10_000, Speed.ofMps(44.4), 0)
                            .stop("A", 6000, 0).build();
                    System.out.println("rk4_s=" + RunningTimeCalculator.withDefaults()
                            .calculate(train, route).runningTimeS());
                    System.out.println("dormandPrince_s=" + RunningTimeCalculator.withDefaults()
                            .withIntegrator(DormandPrinceIntegrator::new).calculate(train, route).runningTimeS());
                    for (String name : args) {
                        boolean loads;
                        try {
                            Class.forName(name, false, RunningTimeProbe.class.getClassLoader());
                            loads = true;
                        } catch (ClassNotFoundException e) {
                            loads = false;
                        }
                        System.out.println(name + "=" + (loads ? "loads" : "absent"));
                    }
                }
            }
            """;

    @TempDir
    static Path tmp;

    /** The JAR, copied into an empty folder so that nothing beside it (target/lib) can be picked up. */
    private static Path jar;

    @BeforeAll
    static void copyTheJarAlone() throws IOException {
        String property = System.getProperty("traindyn.standaloneJar");
        Path built = property != null ? Paths.get(property) : BASEDIR.resolve("core/target/traindyn-standalone.jar");
        if (!Files.isRegularFile(built)) {
            fail(built + " is missing: run mvn verify, which builds it in package before this test");
        }
        Path dir = Files.createDirectories(tmp.resolve("alone"));
        jar = Files.copy(built, dir.resolve(built.getFileName()));
    }

    @Test
    void jarHoldsTheLibrariesOnlyUnderTheShadedPackage() throws IOException {
        List<String> strays = new ArrayList<>();
        try (JarFile jf = new JarFile(jar.toFile())) {
            Attributes manifest = jf.getManifest().getMainAttributes();
            assertEquals("org.traindyn.cli.Main", manifest.getValue(Attributes.Name.MAIN_CLASS));
            // A Class-Path (lib/...) would pull the unrelocated libraries in when they lie beside the JAR.
            assertNull(manifest.getValue(Attributes.Name.CLASS_PATH));
            for (JarEntry e : Collections.list(jf.entries())) {
                String name = e.getName();
                if (name.endsWith(".class") && !name.startsWith("org/traindyn/")) {
                    strays.add(name);
                }
                if (name.startsWith("META-INF/services/") && !e.isDirectory()
                        && !name.startsWith("META-INF/services/" + SHADED)) {
                    strays.add(name);
                }
                if (name.matches("META-INF/[^/]*\\.(SF|DSA|RSA|EC)")) {
                    strays.add(name);
                }
            }
            for (String kept : List.of("META-INF/LICENSE", "META-INF/NOTICE", "META-INF/LICENSE.txt",
                    "META-INF/NOTICE.txt", "META-INF/FastDoubleParser-LICENSE", "META-INF/Schubfach-LICENSE",
                    "META-INF/services/" + SHADED + "com.fasterxml.jackson.core.JsonFactory", "META-INF/stax2-api-LICENSE",
                    "org/traindyn/io/catalogue/catalogue.json")) {
                assertNotNull(jf.getEntry(kept), kept + " missing");
            }
        }
        assertEquals(List.of(), strays, "classes outside org.traindyn, foreign service files or signatures");
    }

    @Test
    void classesTargetJava11() throws IOException {
        Map<Integer, Integer> ours = new TreeMap<>();
        List<String> tooNew = new ArrayList<>();
        try (JarFile jf = new JarFile(jar.toFile())) {
            for (JarEntry e : Collections.list(jf.entries())) {
                if (!e.getName().endsWith(".class")) {
                    continue;
                }
                int major = classFileMajorVersion(jf, e);
                if (e.getName().startsWith("org/traindyn/shaded/")) {
                    if (major > JAVA_11) {
                        tooNew.add(e.getName() + " " + major);
                    }
                } else {
                    ours.merge(major, 1, Integer::sum);
                }
            }
        }
        assertEquals(Set.of(JAVA_11), ours.keySet(), "our classes by major version: " + ours);
        assertEquals(List.of(), tooNew, "bundled classes newer than Java 11");
    }

    @Test
    void commandLineComputesTheExampleLikeTheLibrary() throws Exception {
        String[] args = {"runtime", "--train", BASEDIR.resolve("examples/data/train.json").toString(), "--path",
            BASEDIR.resolve("examples/data/route.json").toString(), "--json"};
        String out = runJava(List.of(jar), "org.traindyn.cli.Main", args);
        JsonNode json = new ObjectMapper().readTree(out);
        assertEquals("Example freight train", json.get("train").asText());
        assertEquals(10_000.0, json.get("distance_m").asDouble());
        assertTrue(json.get("runningTime_s").asDouble() > 0, out);
        assertEquals(inProcess(args), out, "the standalone JAR and target/classes disagree");
    }

    @Test
    void commandLineReadsRailtoolkitYaml() throws Exception {
        // YAML goes through the relocated jackson-dataformat-yaml and SnakeYAML; the files are reference data.
        Path reference = BASEDIR.getParent().resolve("shared/reference/railtoolkit");
        assumeTrue(Files.isDirectory(reference), "reference data absent: " + reference);
        String[] args = {"runtime", "--train", reference.resolve("trains/local.yaml").toString(), "--path",
            reference.resolve("paths/const.yaml").toString(), "--json"};
        String out = runJava(List.of(jar), "org.traindyn.cli.Main", args);
        assertEquals(inProcess(args), out, "the standalone JAR and target/classes disagree");
    }

    @Test
    void commandLineReadsRailmlAndTheCatalogue() throws Exception {
        // XML goes through the relocated jackson-dataformat-xml, Woodstox and Stax2; the catalogue is inside the JAR.
        Path railml = BASEDIR.resolve("core/src/test/resources/org/traindyn/io/railml/small-3.2.xml");
        String[] network = {"network", railml.toString()};
        assertEquals(inProcess(network), runJava(List.of(jar), "org.traindyn.cli.Main", network));
        String[] run = {"runtime", "--train", "ICE1", "--network", railml.toString(), "--from", "ne_a", "--to", "ne_d",
            "--json"};
        assertEquals(inProcess(run), runJava(List.of(jar), "org.traindyn.cli.Main", run));
    }

    @Test
    void javaProgramComputesARunningTimeWithTheJarAlone() throws Exception {
        Path classes = compile("RunningTimeProbe", RUNNING_TIME_PROBE);
        List<String> names = new ArrayList<>(ONE_CLASS_PER_LIBRARY);
        for (String name : ONE_CLASS_PER_LIBRARY) {
            names.add(SHADED + name);
        }
        String out = runJava(List.of(jar, classes), "RunningTimeProbe", names.toArray(new String[0]));
        Map<String, String> result = new TreeMap<>();
        for (String line : out.split("\\R")) {
            String[] kv = line.split("=", 2);
            result.put(kv[0], kv.length > 1 ? kv[1] : "");
        }
        assertEquals(416.7, Double.parseDouble(result.get("rk4_s")), 416.7 * REFERENCE_TIME_SHARE, out);
        assertEquals(416.7, Double.parseDouble(result.get("dormandPrince_s")), 416.7 * REFERENCE_TIME_SHARE, out);
        for (String name : ONE_CLASS_PER_LIBRARY) {
            assertEquals("absent", result.get(name), name + " must not be loadable from the standalone JAR");
            assertEquals("loads", result.get(SHADED + name), SHADED + name);
        }
    }

    @Test
    void discreteEventModelOfTheReadmeRunsToTheEndWithTheJarAlone() throws Exception {
        // The README's "Use from Java" model: network, source, TrainDynamics on a cyclic event, dispose.
        String source = org.traindyn.docs.ReadmeJavaExampleTest.program("ReadmeModelProbe", BASEDIR.resolve("README.md"));
        Path classes = compile("ReadmeModelProbe", source);
        String out = runJava(List.of(jar, classes), "ReadmeModelProbe");
        assertEquals("3 trains ran", out.strip(), out);
    }

    /** Reads the major version from a class file's header (magic, minor, major). */
    private static int classFileMajorVersion(JarFile jf, JarEntry e) throws IOException {
        try (DataInputStream in = new DataInputStream(jf.getInputStream(e))) {
            if (in.readInt() != 0xCAFEBABE) {
                throw new IOException(e.getName() + " is not a class file");
            }
            in.readUnsignedShort();
            return in.readUnsignedShort();
        }
    }

    /**
     * Compiles one probe program against the standalone JAR alone, as Java 11 source (an AnyLogic model's code).
     *
     * @param className the probe's class name, in the unnamed package
     * @param source its source text
     * @return the folder of its class files
     */
    private static Path compile(String className, String source) throws IOException {
        Path src = Files.createDirectories(tmp.resolve("src-" + className));
        Path out = Files.createDirectories(tmp.resolve("classes-" + className));
        Path file = Files.writeString(src.resolve(className + ".java"), source);
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        StringWriter diagnostics = new StringWriter();
        // --release 11 also refuses class files of a later release on the class path.
        boolean ok = javac.getTask(diagnostics, null, null,
                List.of("--release", "11", "-proc:none", "-cp", jar.toString(), "-d", out.toString()), null,
                javac.getStandardFileManager(null, null, StandardCharsets.UTF_8).getJavaFileObjects(file.toFile()))
                .call();
        assertTrue(ok, "probe does not compile against the standalone JAR:\n" + diagnostics);
        return out;
    }

    /**
     * Runs a main class in a child JVM with exactly the given class path and returns its standard output.
     * Fails the test if the JVM exits with another status than 0 or runs longer than {@value #TIMEOUT_S} s.
     */
    private static String runJava(List<Path> classPath, String mainClass, String... args)
            throws IOException, InterruptedException {
        List<String> command = new ArrayList<>();
        command.add(Paths.get(System.getProperty("java.home"), "bin", "java").toString());
        command.add("-cp");
        command.add(String.join(File.pathSeparator, classPath.stream().map(Path::toString).toList()));
        command.add(mainClass);
        command.addAll(List.of(args));
        Path stdout = Files.createTempFile(tmp, "stdout", ".txt");
        Path stderr = Files.createTempFile(tmp, "stderr", ".txt");
        ProcessBuilder pb = new ProcessBuilder(command).directory(tmp.toFile())
                .redirectOutput(stdout.toFile()).redirectError(stderr.toFile());
        // The child must see only its -cp; options injected through the environment could add to it.
        pb.environment().remove("CLASSPATH");
        pb.environment().remove("JAVA_TOOL_OPTIONS");
        pb.environment().remove("JDK_JAVA_OPTIONS");
        Process p = pb.start();
        if (!p.waitFor(TIMEOUT_S, TimeUnit.SECONDS)) {
            p.destroyForcibly();
            fail(String.join(" ", command) + ": still running after " + TIMEOUT_S + " s");
        }
        String err = Files.readString(stderr);
        assertEquals(0, p.exitValue(), String.join(" ", command) + " failed:\n" + err);
        return Files.readString(stdout);
    }

    /** Runs the command line in this JVM, on target/classes and the unrelocated libraries. */
    private static String inProcess(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int rc = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        assertEquals(0, rc, err.toString(StandardCharsets.UTF_8));
        return out.toString(StandardCharsets.UTF_8);
    }
}
