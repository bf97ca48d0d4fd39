package org.traindyn.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code traindyn simulate} through the launcher's main class on the passing-loop files of examples/data. */
class SimulateCommandTest {

    static final List<String> FILES = List.of("events.csv", "trajectories.csv", "punctuality-stations.csv",
            "punctuality-trains.csv", "propagation.csv", "replications.csv", "time-distance.svg", "delay-distribution.svg");

    @TempDir
    Path tmp;

    static String[] run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = org.traindyn.examples.Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        return new String[] {String.valueOf(status), out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8)};
    }

    String[] simulate(Path out, String... more) {
        String[] base = {"simulate", "--network", "examples/data/passing-loop.network.json", "--timetable",
            "examples/data/passing-loop.timetable.json", "--out", out.toString()};
        String[] all = new String[base.length + more.length];
        System.arraycopy(base, 0, all, 0, base.length);
        System.arraycopy(more, 0, all, base.length, more.length);
        return run(all);
    }

    @Test
    void itWritesEveryOutputAndTheSameBytesTwice() throws IOException {
        String[] a = simulate(tmp.resolve("a"), "--replications", "3", "--seed", "5");
        assertEquals("0", a[0], a[2]);
        assertTrue(a[1].contains("4 trains, 3 replications (seeds 5 to 7)"), a[1]);
        assertTrue(a[1].contains("Loop         pass           6      0.0"), "no perturbation in the file: on time\n" + a[1]);
        String[] b = simulate(tmp.resolve("b"), "--replications", "3", "--seed", "5", "--threads", "1");
        assertEquals("0", b[0], b[2]);
        for (String f : FILES) {
            assertArrayEquals(Files.readAllBytes(tmp.resolve("a").resolve(f)), Files.readAllBytes(tmp.resolve("b").resolve(f)), f);
        }
        List<String> events = Files.readAllLines(tmp.resolve("a").resolve("events.csv"));
        assertEquals(1 + 3 * (4 + 4 + 5 + 5), events.size(), "a header and each train's events in each replication");
        assertTrue(events.get(2).startsWith("1,5,E1,intercity,pass,Loop,main,6:05:00,6:04:42.7,"), events.get(2));
    }

    @Test
    void helpListsTheOptions() {
        String[] h = run("simulate", "--help");
        assertEquals("0", h[0]);
        for (String o : new String[] {"--network", "--timetable", "--replications", "--seed", "--out", "--threads",
            "--dispatching first-come-first-served|priorities|reservation-only", "--hold SECONDS",
            "--supervision every-period|at-events"}) {
            assertTrue(h[1].contains(o), o);
        }
        assertTrue(run("--help")[1].contains("simulate"));
    }

    /** The arrival at East of each train of the first replication, from events.csv: train id to actual time. */
    static java.util.Map<String, String> arrivalsAtEast(Path out) throws IOException {
        java.util.Map<String, String> m = new java.util.TreeMap<>();
        for (String line : Files.readAllLines(out.resolve("events.csv"))) {
            String[] f = line.split(",");
            if (f.length > 8 && f[0].equals("1") && f[4].equals("arrival") && f[5].equals("East")) {
                m.put(f[2], f[8]);
            }
        }
        return m;
    }

    String[] overtaking(Path out, String... more) {
        String[] base = {"simulate", "--network", "examples/data/passing-loop.network.json", "--timetable",
            "examples/data/overtaking.timetable.json", "--out", out.toString()};
        String[] all = new String[base.length + more.length];
        System.arraycopy(base, 0, all, 0, base.length);
        System.arraycopy(more, 0, all, base.length, more.length);
        return run(all);
    }

    @Test
    void theDispatchingRuleIsASettingAndTheSummaryNamesIt() throws IOException {
        String[] fcfs = overtaking(tmp.resolve("fcfs"));
        assertEquals("0", fcfs[0], fcfs[2]);
        assertTrue(fcfs[1].contains("\ndispatching: first-come-first-served\n"), fcfs[1]);
        String[] prio = overtaking(tmp.resolve("prio"), "--dispatching", "priorities");
        assertEquals("0", prio[0], prio[2]);
        assertTrue(prio[1].contains("\ndispatching: priorities, hold 300 s\n"), prio[1]);
        String[] held = overtaking(tmp.resolve("held"), "--dispatching", "priorities", "--hold", "120");
        assertEquals("0", held[0], held[2]);
        assertTrue(held[1].contains("\ndispatching: priorities, hold 120 s\n"), held[1]);
        String[] plain = overtaking(tmp.resolve("plain"), "--dispatching", "reservation-only");
        assertEquals("0", plain[0], plain[2]);
        assertTrue(plain[1].contains("\ndispatching: reservation-only\n"), plain[1]);
        // By priorities the intercity overtakes the freight at the loop; otherwise it arrives after it.
        java.util.Map<String, String> f = arrivalsAtEast(tmp.resolve("fcfs"));
        java.util.Map<String, String> p = arrivalsAtEast(tmp.resolve("prio"));
        java.util.Map<String, String> h = arrivalsAtEast(tmp.resolve("held"));
        assertEquals(java.util.Map.of("F1", "6:22:27.5", "IC1", "6:26:50.8"), f);
        assertEquals(java.util.Map.of("F1", "6:33:13", "IC1", "6:21:19.7"), p);
        assertEquals(f, h, "held at most 120 s, the freight is not held for the intercity");
    }

    /**
     * {@code --supervision at-events}: the trains' authorities looked at when they must ask for more rather than every
     * second; the passing-loop day keeps every event's time to the tenth of a second printed, the overtaking by
     * priorities still happens, and the summary says how the trains were supervised.
     */
    @Test
    void theSupervisionAtEventsIsASettingThatKeepsTheDay() throws IOException {
        String[] every = simulate(tmp.resolve("every"), "--replications", "2", "--seed", "5");
        String[] events = simulate(tmp.resolve("events"), "--replications", "2", "--seed", "5", "--supervision",
                "at-events");
        assertEquals("0", events[0], events[2]);
        assertTrue(events[1].contains("\nsupervision: at events\n"), events[1]);
        assertTrue(!every[1].contains("supervision:"), every[1]);
        List<String> a = Files.readAllLines(tmp.resolve("every").resolve("events.csv"));
        List<String> b = Files.readAllLines(tmp.resolve("events").resolve("events.csv"));
        assertEquals(a, b, "every event of both replications at the same time");
        assertTheIntercityOvertakesByPriorities(tmp.resolve("prio-events"), "--supervision", "at-events");
        String[] bad = overtaking(tmp.resolve("bad"), "--supervision", "sometimes");
        assertEquals("2", bad[0]);
        assertTrue(bad[2].contains("--supervision must be every-period or at-events, was 'sometimes'"), bad[2]);
    }

    /**
     * {@code --motion closed-form}: each piece of a train's motion planned to its natural end in closed form instead
     * of integrated every second; the passing-loop day keeps every event's line as printed (time, speed and place:
     * RK4 at the timetable's 1 s period is that exact there), supervised every period and at events; the overtaking
     * by priorities still happens, the summary says how the motion was planned, and another value is refused.
     */
    @Test
    void theMotionInClosedFormIsASettingThatKeepsTheDay() throws IOException {
        String[] rk4 = simulate(tmp.resolve("rk4"), "--replications", "2", "--seed", "5");
        String[] closed = simulate(tmp.resolve("closed"), "--replications", "2", "--seed", "5", "--motion",
                "closed-form");
        String[] atEvents = simulate(tmp.resolve("at-events"), "--replications", "2", "--seed", "5", "--motion",
                "closed-form", "--supervision", "at-events");
        assertEquals("0", closed[0], closed[2]);
        assertEquals("0", atEvents[0], atEvents[2]);
        assertTrue(closed[1].contains("\nmotion: closed form\n"), closed[1]);
        assertTrue(!rk4[1].contains("motion:"), rk4[1]);
        List<String> a = Files.readAllLines(tmp.resolve("rk4").resolve("events.csv"));
        assertEquals(a, Files.readAllLines(tmp.resolve("closed").resolve("events.csv")), "every event, closed form");
        assertEquals(a, Files.readAllLines(tmp.resolve("at-events").resolve("events.csv")),
                "every event, closed form supervised at events");
        assertTheIntercityOvertakesByPriorities(tmp.resolve("prio-closed"), "--motion", "closed-form");
        String[] bad = overtaking(tmp.resolve("bad"), "--motion", "euler");
        assertEquals("2", bad[0]);
        assertTrue(bad[2].contains("--motion must be rk4 or closed-form, was 'euler'"), bad[2]);
    }

    /** Dispatched by priorities with more options, the intercity reaches East before the freight it passes. */
    private void assertTheIntercityOvertakesByPriorities(Path out, String... more) throws IOException {
        String[] args = new String[more.length + 2];
        args[0] = "--dispatching";
        args[1] = "priorities";
        System.arraycopy(more, 0, args, 2, more.length);
        String[] prio = overtaking(out, args);
        assertEquals("0", prio[0], prio[2]);
        java.util.Map<String, String> p = arrivalsAtEast(out);
        assertTrue(p.get("IC1").compareTo(p.get("F1")) < 0, "the intercity overtakes the freight: " + p);
    }

    @Test
    void aBadDispatchingRuleOrHoldTimeIsRefusedNamingTheOption() {
        String[] unknown = run("simulate", "--network", "examples/data/passing-loop.network.json", "--timetable",
                "examples/data/overtaking.timetable.json", "--dispatching", "fifo");
        assertEquals("2", unknown[0]);
        assertTrue(unknown[2].contains("--dispatching must be first-come-first-served, priorities or reservation-only,"
                + " was 'fifo'"), unknown[2]);
        String[] alone = run("simulate", "--network", "examples/data/passing-loop.network.json", "--timetable",
                "examples/data/overtaking.timetable.json", "--hold", "60");
        assertEquals("2", alone[0]);
        assertTrue(alone[2].contains("--hold goes with --dispatching priorities only"), alone[2]);
        for (String bad : new String[] {"-1", "NaN", "Infinity", "soon"}) {
            String[] r = run("simulate", "--network", "examples/data/passing-loop.network.json", "--timetable",
                    "examples/data/overtaking.timetable.json", "--dispatching", "priorities", "--hold", bad);
            assertEquals("2", r[0], bad);
            assertTrue(r[2].startsWith("traindyn: --hold must be a"), r[2]);
        }
    }
}
