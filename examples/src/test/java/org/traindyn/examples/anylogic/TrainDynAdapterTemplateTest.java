package org.traindyn.examples.anylogic;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;

import com.anylogic.engine.markup.RailwayTrack;
import com.anylogic.libraries.rail.Train;
import java.io.IOException;
import java.io.StringWriter;
import java.net.URL;
import java.net.URLClassLoader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.tools.JavaCompiler;
import javax.tools.StandardJavaFileManager;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.examples.casestudy.TrainCatalog;
import org.traindyn.examples.casestudy.TrainType;
import org.traindyn.host.TrainHost;
import org.traindyn.physics.ConstantDecelerationBraking;

/**
 * The AnyLogic adapter template of the guide ({@code examples/anylogic/TrainDynAdapter.java}) compiles for
 * Java 11 against small stand-ins of the AnyLogic classes it calls (test code only), drives a stand-in
 * train as TrainDynamics asks, and every AnyLogic call in it is marked in the README's guide.
 */
class TrainDynAdapterTemplateTest {

    private static final Path TEMPLATE = Paths.get("examples/anylogic/TrainDynAdapter.java");
    private static final double PX_PER_M = 10.0;

    @TempDir
    static Path classes;
    private static Class<?> adapterClass;

    @BeforeAll
    static void compileTheTemplate() throws Exception {
        JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
        StringWriter out = new StringWriter();
        try (StandardJavaFileManager files = javac.getStandardFileManager(null, null, StandardCharsets.UTF_8)) {
            List<String> options = List.of("--release", "11", "-Xlint:all", "-Werror", "-classpath",
                    System.getProperty("java.class.path"), "-d", classes.toString());
            boolean ok = javac.getTask(out, files, null, options, null,
                    files.getJavaFileObjects(TEMPLATE.toFile())).call();
            assertTrue(ok, "the template must compile without warnings for Java 11:\n" + out);
        }
        @SuppressWarnings("resource") // kept open for the class it loaded; the JVM ends after the tests
        URLClassLoader loader = new URLClassLoader(new URL[] {classes.toUri().toURL()},
                TrainDynAdapterTemplateTest.class.getClassLoader());
        adapterClass = loader.loadClass("TrainDynAdapter");
    }

    private static TrainHost adapter(Train train, TrainCharacteristics tc) throws Exception {
        return (TrainHost) adapterClass.getConstructor(Train.class, TrainCharacteristics.class, double.class)
                .newInstance(train, tc, PX_PER_M);
    }

    private static void moveTo(TrainHost adapter, RailwayTrack[] route, RailwayTrack target, double offsetM)
            throws Exception {
        adapterClass.getMethod("moveTo", RailwayTrack[].class, RailwayTrack.class, double.class)
                .invoke(adapter, route, target, offsetM);
    }

    @Test
    void theTemplateDrivesAStandInTrainTheWayTrainDynamicsAsks() throws Exception {
        TrainCharacteristics tc = TrainCatalog.load().characteristics(TrainType.REGIONAL);
        double b = ((ConstantDecelerationBraking) tc.braking()).decelerationMps2();
        RailwayTrack line = new RailwayTrack("line", 3000.0);
        RailwayTrack platform = new RailwayTrack("platform", 500.0);
        Train train = new Train();
        train.head.track = line;
        train.head.offsetPx = 100.0 * PX_PER_M;
        TrainHost host = adapter(train, tc);
        moveTo(host, new RailwayTrack[] {line, platform}, platform, 490.0);
        // 2900 m left on the line, 490 m on the platform; the head's 1000 px are 100 m.
        assertEquals(3390.0, host.stopTargetDistanceM(), POSITION_ROUNDING_M);
        assertEquals(line, host.trackKey());

        TrainDynamics td = new TrainDynamics();
        td.setCalculationPeriod(1.0);
        td.addTrain(host);
        td.accelerate(host, 30.0);
        td.calculateSpeeds(0.0);
        // Standing: an acceleration and a cruise speed, for TrainMoveTo's start option "accelerate".
        assertEquals(2, train.calls.size(), train.calls.toString());
        assertTrue(train.calls.get(0).startsWith("setAcceleration ") && train.calls.get(0).endsWith(" MPS_SQ"),
                train.calls.toString());
        assertTrue(train.calls.get(1).startsWith("setCruiseSpeed ") && train.calls.get(1).endsWith(" MPS"),
                train.calls.toString());

        // Moving at 25 m/s with the braking point 10 m ahead: the first piece, then the stop handed over
        // at the service deceleration (a constant-deceleration train's brakes give it everywhere).
        train.speedMps = 25.0;
        double brakingM = 25.0 * 25.0 / (2.0 * b);
        train.head.track = platform;
        train.head.offsetPx = (490.0 - brakingM - 10.0) * PX_PER_M;
        train.calls.clear();
        td.calculateSpeeds(1.0);
        String last = train.calls.get(train.calls.size() - 1);
        assertEquals(String.format(java.util.Locale.ROOT, "setDeceleration %.9f MPS_SQ", b), last, train.calls.toString());
        assertTrue(train.calls.stream().anyMatch(c -> c.startsWith("accelerateTo ")), train.calls.toString());
        // While it brakes by itself the dynamics leaves it alone.
        train.calls.clear();
        train.speedMps = 20.0;
        train.head.offsetPx += 30.0 * PX_PER_M;
        td.calculateSpeeds(2.0);
        assertTrue(train.calls.isEmpty(), train.calls.toString());
    }

    @Test
    void everyAnyLogicCallOfTheTemplateIsMarkedInTheGuide() throws IOException {
        String template = Files.readString(TEMPLATE);
        String readme = Files.readString(Paths.get("README.md"));
        int guide = readme.indexOf("## Use from AnyLogic");
        assertTrue(guide >= 0, "README has the AnyLogic guide");
        String section = readme.substring(guide, readme.indexOf("\n## ", guide + 5));
        Pattern call = Pattern.compile("\\.(\\w+)\\([^\\n]*// AnyLogic: (.*)$", Pattern.MULTILINE);
        Matcher m = call.matcher(template);
        List<String> names = new ArrayList<>();
        while (m.find()) {
            String name = m.group(1);
            names.add(name);
            assertTrue(section.contains("`" + name + "("), "the guide marks " + name + "() (" + m.group(2) + ")");
        }
        // getSpeed, setAcceleration, setDeceleration (twice), setCruiseSpeed, accelerateTo, length, getTrack, getOffset, getCar.
        assertEquals(10, names.size(), names.toString());
    }
}
