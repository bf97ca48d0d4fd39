package org.traindyn.examples.passingloop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.examples.Main;

/** {@code ./traindyn example passing-loop} and the list of examples: the runs, the options and bad input. */
class PassingLoopCommandLineTest {

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        out.reset();
        err.reset();
        return Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private String out() {
        return out.toString(StandardCharsets.UTF_8);
    }

    private String err() {
        return err.toString(StandardCharsets.UTF_8);
    }

    @Test
    void theDefaultRunSaysEveryTrainCrossedAndLeft(@TempDir Path dir) {
        assertEquals(0, run("example", "passing-loop", "--out", dir.toString()), err());
        String text = out();
        assertTrue(text.startsWith("TrainDyn passing loop: "), text);
        assertTrue(text.contains("Every train crossed at the loop and left: 3 crossings, 6 of 6 trains left;"
                + " 0 overlaps found in 5401 calculations"), text);
        assertTrue(Files.isRegularFile(dir.resolve("time-distance.svg")) && Files.isRegularFile(dir.resolve("trajectories.csv")));
        assertEquals("", err());
    }

    @Test
    void theOptionsAreUsed(@TempDir Path dir) {
        assertEquals(0, run("example", "passing-loop", "--out", dir.toString(), "--seed", "7", "--trains", "2",
                "--headway", "2400", "--duration", "4000"), err());
        assertTrue(out().contains("seed 7, 2 trains each way every 40 min (departures up to 120 s late), 4000 s simulated"),
                out());
        assertTrue(out().contains("2 crossings, 4 of 4 trains left"), out());
    }

    /**
     * A departure every 20 min is shorter than the freight's 22 min from end to end: the next train from the
     * far end then waits for it at its station, and they pass there, on the station's two tracks. The
     * verdict says so instead of claiming every crossing was at the loop.
     */
    @Test
    void crossingsAwayFromTheLoopAreReportedAsSuch(@TempDir Path dir) {
        assertEquals(0, run("example", "passing-loop", "--out", dir.toString(), "--headway", "1200"), err());
        assertTrue(out().contains("NOT every train crossed at the loop and left (2 crossings away from the loop)"), out());
        assertTrue(out().contains("NOT loop"), out());
    }

    /**
     * Two trains of each direction between the stations at once (a departure every 8 min): dispatched, a train enters
     * a line only when the track of the loop beyond it has room for it, so they wait at the ends and the loop in turn
     * and every train leaves.
     */
    @Test
    void twoTrainsEachWayBetweenTheStationsAtOnceAllLeaveWhenDispatched(@TempDir Path dir) {
        assertEquals(0, run("example", "passing-loop", "--out", dir.toString(), "--headway", "480"), err());
    }

    /**
     * The same traffic with route reservation alone (no dispatcher): the trains lock each other at the single loop,
     * E1 in the main track waiting for W2's line, W2 for the siding held by W1, W1 for E2's line, E2 for the main
     * track. The run stops, naming them; exit status 1, one line.
     */
    @Test
    void aDeadlockStopsTheRunWithOneLineNamingTheTrains(@TempDir Path dir) {
        // Two trains each way between the stations at once with one loop: they lock each other in a cycle.
        assertEquals(1, run("example", "passing-loop", "--out", dir.toString(), "--headway", "480",
                "--dispatching", "reservation-only"));
        String e = err();
        assertEquals(1, e.lines().count(), e);
        assertTrue(e.startsWith("traindyn example passing-loop: deadlock at "), e);
        for (String t : new String[] {"'E1'", "'E2'", "'W1'", "'W2'"}) {
            assertTrue(e.contains(t), t + " in " + e);
        }
    }

    @Test
    void badOptionsAreRefusedInOneLineWithStatusTwo(@TempDir Path dir) {
        String[][] cases = {{"--seed", "x"}, {"--frobnicate", "1"}, {"--duration", "0"}, {"--duration", "-5"},
            {"--duration", "1e9"}, {"--trains", "0"}, {"--trains", "2.5"}, {"--trains", "51"}, {"--headway", "10"},
            {"--headway", "NaN"}, {"--seed"}, {"stray"}};
        String[] expected = {"--seed expects a number, got 'x'", "unknown option --frobnicate", "--duration must be between",
            "--duration must be between", "--duration must be between", "--trains must be between 1 and 50, was 0",
            "--trains expects a number, got '2.5'", "--trains must be between 1 and 50, was 51", "--headway must be between",
            "--headway must be between", "--seed needs a value", "unexpected argument 'stray'"};
        for (int i = 0; i < cases.length; i++) {
            String[] args = new String[cases[i].length + 4];
            args[0] = "example";
            args[1] = "passing-loop";
            args[2] = "--out";
            args[3] = dir.resolve("never").toString();
            System.arraycopy(cases[i], 0, args, 4, cases[i].length);
            assertEquals(2, run(args), String.join(" ", cases[i]));
            String e = err();
            assertEquals(1, e.lines().count(), e);
            assertTrue(e.startsWith("traindyn example passing-loop: " + expected[i]), e);
            assertTrue(e.contains("(traindyn example passing-loop --help lists the options)"), e);
            assertEquals("", out());
        }
        assertFalse(Files.exists(dir.resolve("never")), "nothing written");
    }

    @Test
    void anUnknownExampleIsRefusedInOneLine() {
        assertEquals(2, run("example", "frobnicate"));
        assertEquals(1, err().lines().count(), err());
        assertTrue(err().startsWith("traindyn example: unknown example 'frobnicate' (the examples are case-study,"
                + " passing-loop and peers"), err());
    }

    @Test
    void exampleHelpListsTheExamplesAndEachItsOptions() {
        assertEquals(0, run("example", "--help"));
        String list = out();
        assertTrue(list.contains("  case-study ") && list.contains("  passing-loop "), list);
        assertTrue(list.contains("--scenario"), "the case study's options still listed: " + list);
        assertEquals(0, run("help", "example"));
        assertEquals(list, out());
        assertEquals(0, run("example", "passing-loop", "--help"));
        for (String o : new String[] {"--out", "--seed", "--duration", "--trains", "--headway"}) {
            assertTrue(out().contains(o), o + " in " + out());
        }
    }

    @Test
    void theCaseStudyRunsByItsNameToo(@TempDir Path dir) {
        assertEquals(0, run("example", "case-study", "--out", dir.toString(), "--duration", "600"), err());
        assertTrue(out().contains("TrainDyn case study"), out());
    }
}
