package org.traindyn.examples.casestudy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.examples.Main;

/** {@code ./traindyn example}: the default run, the options and bad input. */
class CommandLineTest {

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        return Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private String err() {
        return err.toString(StandardCharsets.UTF_8);
    }

    @Test
    void theDefaultRunExitsZeroAndWritesEverything(@TempDir Path dir) {
        assertEquals(0, run("example", "--out", dir.toString()), err());
        String text = out.toString(StandardCharsets.UTF_8);
        assertTrue(text.contains("Running times, dynamics against constant rates"));
        assertTrue(text.contains("0 overlaps found"));
        for (String f : new String[] {"snapshot-01200.svg", "snapshot-02400.svg", "snapshot-02640.svg", "snapshot-06000.svg",
            "time-distance.svg", "comparison.svg", "trajectories.csv", "speed-distance-freight.svg"}) {
            assertTrue(Files.isRegularFile(dir.resolve(f)), f);
        }
    }

    @Test
    void noArgumentsRunTheExampleLikeTraindynAlone(@TempDir Path dir) {
        String before = System.getProperty("traindyn.out");
        System.setProperty("traindyn.out", dir.toString());
        try {
            assertEquals(0, run(), err());
        } finally {
            if (before == null) {
                System.clearProperty("traindyn.out");
            } else {
                System.setProperty("traindyn.out", before);
            }
        }
        assertTrue(out.toString(StandardCharsets.UTF_8).contains("TrainDyn case study"));
        assertTrue(Files.isRegularFile(dir.resolve("comparison.svg")));
    }

    @Test
    void seedAndDurationOptionsAreUsed(@TempDir Path dir) {
        assertEquals(0, run("example", "--out", dir.toString(), "--seed", "7", "--duration", "1200"), err());
        assertTrue(out.toString(StandardCharsets.UTF_8).contains("seed 7, 1200 s simulated"));
    }

    @Test
    void helpListsTheOptions() {
        assertEquals(0, run("example", "--help"));
        String text = out.toString(StandardCharsets.UTF_8);
        for (String o : new String[] {"--scenario", "--out", "--seed", "--duration", "interarrivalMinS"}) {
            assertTrue(text.contains(o), o);
        }
    }

    @Test
    void anUnknownScenarioFieldIsRefusedInOneLineNamingFileAndField(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("s.json");
        Files.writeString(f, "{\"seed\": 1, \"dwellA\": 60}");
        assertEquals(2, run("example", "--scenario", f.toString(), "--out", dir.toString()));
        String e = err();
        assertEquals(1, e.lines().count(), e);
        assertTrue(e.contains(f.toString()) && e.contains("dwellA") && e.contains("unknown field"), e);
    }

    @Test
    void anUnreadableScenarioFileOrBadOptionExitsTwo(@TempDir Path dir) {
        assertEquals(2, run("example", "--scenario", dir.resolve("missing.json").toString()));
        assertTrue(err().contains("missing.json"));
        assertEquals(2, run("example", "--seed", "x"));
        assertEquals(2, run("example", "--frobnicate"));
        assertEquals(2, run("example", "--duration", "-5"));
    }

    @Test
    void aWrongTypeIsRefused(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("s.json");
        Files.writeString(f, "{\"durationS\": \"long\"}");
        assertEquals(2, run("example", "--scenario", f.toString()));
        assertTrue(err().contains("durationS"));
    }

    @Test
    void theCommittedScenarioFileHoldsTheBuiltInDefaults() {
        Scenario s = ScenarioJson.read(Path.of("examples/data/scenario.json"));
        Scenario d = Scenario.DEFAULTS;
        assertEquals(d.toString(), s.toString());
        assertEquals(java.util.Arrays.toString(d.snapshotTimesS), java.util.Arrays.toString(s.snapshotTimesS));
        assertEquals(d.entrySpeedKmh, s.entrySpeedKmh);
        assertEquals(d.lineSpeedKmh, s.lineSpeedKmh);
        assertEquals(d.dwellStationAS, s.dwellStationAS);
        assertEquals(d.dwellRegionalS, s.dwellRegionalS);
        assertEquals(d.constantAccelerationMps2, s.constantAccelerationMps2);
        assertEquals(d.constantDecelerationMps2, s.constantDecelerationMps2);
    }

    @Test
    void theTrainFilesAreReadFromTheClasspath() {
        TrainCatalog c = TrainCatalog.load();
        assertEquals(41.7, c.characteristics(TrainType.REGIONAL).lengthM(), POSITION_ROUNDING_M);
        assertEquals(80.0 / 3.6, c.characteristics(TrainType.FREIGHT).maxSpeedMps(), SPEED_ROUNDING_MPS);
        assertEquals(6, c.characteristics(TrainType.INTERCITY).vehicles().size());
    }
}
