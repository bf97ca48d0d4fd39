package org.traindyn.docs;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.lang.reflect.Method;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import javax.tools.JavaCompiler;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The README's "Use from Java" model is compiled and run, so that the guide cannot rot. */
public class ReadmeJavaExampleTest {

    @TempDir
    Path tmp;

    /**
     * @return the Java code between the README's use-from-java markers
     * @throws java.io.IOException if the README cannot be read
     */
    public static String snippet() throws java.io.IOException {
        return snippet(Paths.get("README.md"));
    }

    /**
     * @param readmeFile the README
     * @return the Java code between its use-from-java markers
     * @throws java.io.IOException if it cannot be read
     */
    public static String snippet(Path readmeFile) throws java.io.IOException {
        String readme = Files.readString(readmeFile);
        int start = readme.indexOf("<!-- use-from-java:start -->");
        int end = readme.indexOf("<!-- use-from-java:end -->");
        assertTrue(start >= 0 && end > start, "README markers missing");
        String block = readme.substring(start, end);
        return block.substring(block.indexOf("```java") + 7, block.lastIndexOf("```"));
    }

    /**
     * @param className name of the class to wrap the README's model in
     * @param readmeFile the README
     * @return a compilable program whose main method is the README's model, with the imports it names
     * @throws java.io.IOException if the README cannot be read
     */
    public static String program(String className, Path readmeFile) throws java.io.IOException {
        return String.join("\n",
                "import org.traindyn.*;",
                "import org.traindyn.blocks.*;",
                "import org.traindyn.kernel.Simulation;",
                "import org.traindyn.network.*;",
                "import org.traindyn.physics.*;",
                "import org.traindyn.units.Speed;",
                "public class " + className + " {",
                "  public static void main(String[] args) {",
                snippet(readmeFile),
                "  }",
                "}");
    }

    @Test
    void theUseFromJavaModelCompilesAndRuns() throws Exception {
        assertEquals("3 trains ran", run(program("ReadmeModel", Paths.get("README.md"))));
    }

    /**
     * The README's model event-driven: its lines for that after {@code RailModel.create}, and the cyclic calculation
     * left out, as the README says.
     */
    @Test
    void theUseFromJavaModelRunsEventDrivenWithoutACyclicEvent() throws Exception {
        String readme = Files.readString(Paths.get("README.md"));
        int start = readme.indexOf("<!-- use-from-java-events:start -->");
        int end = readme.indexOf("<!-- use-from-java-events:end -->");
        assertTrue(start >= 0 && end > start, "README markers missing");
        String block = readme.substring(start, end);
        String events = block.substring(block.indexOf("```java") + 7, block.lastIndexOf("```"));
        String create = "RailModel model = RailModel.create(sim, net);";
        String cyclic = "sim.scheduleCyclic(0, 1, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));";
        String source = program("ReadmeModel", Paths.get("README.md"));
        assertTrue(source.contains(create) && source.contains(cyclic), "the model creates its rail model and calculates"
                + " every second");
        source = source.replace(create, create + "\n" + events).replace(cyclic, "");
        assertEquals("3 trains ran", run(source));
    }

    /** Compiles a program for Java 11 and runs its main method: the last line it printed. */
    private String run(String source) throws Exception {
        Path src = tmp.resolve("ReadmeModel.java");
        Files.writeString(src, source);
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        ByteArrayOutputStream diagnostics = new ByteArrayOutputStream();
        int rc = javac.run(null, diagnostics, diagnostics, "--release", "11", "-cp",
                System.getProperty("java.class.path"), "-d", tmp.toString(), src.toString());
        assertEquals(0, rc, diagnostics.toString(StandardCharsets.UTF_8));
        PrintStream original = System.out;
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try (URLClassLoader loader = new URLClassLoader(new URL[] {tmp.toUri().toURL()},
                getClass().getClassLoader())) {
            System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
            Method main = loader.loadClass("ReadmeModel").getMethod("main", String[].class);
            main.invoke(null, (Object) new String[0]);
        } finally {
            System.setOut(original);
        }
        List<String> lines = out.toString(StandardCharsets.UTF_8).lines().collect(java.util.stream.Collectors.toList());
        return lines.isEmpty() ? "" : lines.get(lines.size() - 1);
    }
}
