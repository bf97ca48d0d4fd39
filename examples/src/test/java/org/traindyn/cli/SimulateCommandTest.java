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
        for (String o : new String[] {"--network", "--timetable", "--replications", "--seed", "--out", "--threads"}) {
            assertTrue(h[1].contains(o), o);
        }
        assertTrue(run("--help")[1].contains("simulate"));
    }
}
