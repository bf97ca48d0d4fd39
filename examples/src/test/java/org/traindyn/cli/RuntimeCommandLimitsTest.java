package org.traindyn.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.LIMIT_MPS;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.junit.jupiter.api.Test;

/**
 * The runtime command on cases found in review of the running-time calculation, as files in the project's own
 * formats ({@code src/test/resources/runtime-limits/}, each saying in its description what it is): each exits 2 with
 * one line naming the cause, or gives a run that keeps to its limits. The same cases through the API:
 * {@code runtime.RunningTimeCalculatorTest}, {@code driving.BrakingPointTest}, {@code driving.StepCapTest}.
 */
class RuntimeCommandLimitsTest {

    private static final ObjectMapper JSON = new ObjectMapper();
    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        out.reset();
        err.reset();
        return org.traindyn.examples.Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private static String file(String name) throws Exception {
        return Paths.get(RuntimeCommandLimitsTest.class.getResource("/runtime-limits/" + name).toURI()).toString();
    }

    private static String example(String name) {
        // The tests run in the project's root (the POM's traindyn.root).
        return Paths.get("examples", "data", name).toString();
    }

    private String stderr() {
        return err.toString(StandardCharsets.UTF_8);
    }

    private void assertRefusedInOneLine(int status, String... parts) {
        assertEquals(2, status, stderr());
        assertEquals("", out.toString(StandardCharsets.UTF_8), "nothing on stdout");
        String e = stderr();
        assertEquals(1, e.split("\n").length, e);
        for (String p : parts) {
            assertTrue(e.contains(p), "'" + p + "' not in: " + e);
        }
    }

    @Test
    void weakForceBrakesOfATenthOfTheRangeAreRefusedAsInput() throws Exception {
        // Found in review: examples/data/train.json with "brakingForceN": 1000 on 0-5000 m, 100 km/h, -40 permille gave
        // exit 0, maxSpeed_mps 51.41 against 27.78, then STOPPED at 5000 m 0.97 s after 51.22 m/s.
        int status = run("runtime", "--train", file("weak-brakes-1000N-train.json"), "--path", file("fall-route.json"),
                "--json");
        assertRefusedInOneLine(status, "weak-brakes-1000N-train.json", "brakingForceN",
                "a deceleration of 0.00390 m/s^2", "between 0.01 m/s^2 and 5 m/s^2");
    }

    @Test
    void weakForceBrakesInRangeAreRefusedForTheFall() throws Exception {
        // The same with 5000 N (0.0195 m/s^2): braking fully at rest the train still gains 0.337 m/s^2 on -40 permille.
        int status = run("runtime", "--train", file("weak-brakes-5000N-train.json"), "--path", file("fall-route.json"),
                "--json");
        assertRefusedInOneLine(status, "fall-route.json", "brakes are too weak for the fall",
                "by 0.337 m/s^2 at rest", "keep to 100.0 km/h");
    }

    @Test
    void twoStopsAtOnePositionAreRefusedNamingBoth() throws Exception {
        // Found in review: examples/data/route.json with stops at 6000 m, dwell 10 and 20: the train left the first, ran to
        // 6010.7 m and was STOPPED at 6000.0 m 9.7 s later. Now one line that says to give one stop.
        int status = run("runtime", "--train", example("train.json"), "--path", file("two-stops-route.json"), "--json");
        assertRefusedInOneLine(status, "two-stops-route.json", "stops[1].positionM", "\"A\" is already at 6000.0 m",
                "give one stop with the whole dwell");
    }

    @Test
    void theBrakingPointBeforeTheRestrictionIsMetFromTheFiles() throws Exception {
        // Found in review: 26.767 m/s at 1879.0 m where the limit is 26.389 (95 km/h), default settings. The CSV trajectory
        // of --out shows every sample from the restriction's start to where the rear has cleared it.
        Path dir = java.nio.file.Files.createTempDirectory("runtime-limits-bp");
        int status = run("runtime", "--train", file("braking-point-train.json"), "--path", file("braking-point-route.json"),
                "--out", dir.resolve("run").toString());
        assertEquals(0, status, stderr());
        double max = 0.0;
        int inside = 0;
        for (String line : java.nio.file.Files.readAllLines(dir.resolve("run").resolve("trajectory.csv"))) {
            String[] f = line.split(",");
            if (!Character.isDigit(f[0].charAt(0))) {
                continue;
            }
            double s = Double.parseDouble(f[1]);
            if (s >= 1879 && s <= 1881 + 117.556) {
                max = Math.max(max, Double.parseDouble(f[2]));
                inside++;
            }
        }
        assertTrue(inside > 0);
        // The CSV keeps 6 decimals or more: within a micrometre per second of 95 km/h.
        assertTrue(max <= 95 / 3.6 + LIMIT_MPS, max + " m/s in the restriction");
    }

    @Test
    void aLongStepOnTheClimbKeepsToTheLimit() throws Exception {
        // Found in review: "--step 5 on a 3186 m, +22.7 permille line lets a train that starts at its limit run 32.46 m/s for
        // the whole route (26.39 at --step 2)". The example freight train holds 95 km/h there at every step.
        for (String step : new String[] {"2", "5", "10", "60"}) {
            int status = run("runtime", "--train", example("train.json"), "--path", file("climb-route.json"), "--json",
                    "--step", step);
            assertEquals(0, status, stderr());
            JsonNode r = JSON.readTree(out.toString(StandardCharsets.UTF_8));
            assertTrue(r.get("maxSpeed_mps").asDouble() <= 26.3889, "step " + step + ": " + r);
            assertEquals(3186.0, r.get("distance_m").asDouble());
            JsonNode end = r.get("points").get(r.get("points").size() - 1);
            assertEquals(3186.0, end.get("position_m").asDouble());
            assertEquals(0.0, end.get("speed_mps").asDouble());
        }
    }
}
