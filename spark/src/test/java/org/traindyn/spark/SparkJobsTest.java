package org.traindyn.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.apache.spark.sql.Encoders;
import org.apache.spark.sql.Row;
import org.apache.spark.sql.SparkSession;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.io.OperationsOutput;

/**
 * Both jobs on a local master of two cores ({@code local[2]}), against the single-machine commands of the library
 * run in this JVM: {@code traindyn-spark simulate} writes the files of {@code traindyn simulate} byte for byte, and
 * {@code traindyn-spark runtimes} gives every figure of {@code traindyn runtime --json}. Small inputs, one Spark
 * session for all, so that the module adds seconds to the build, not minutes.
 */
class SparkJobsTest {

    private static final Path CASE_STUDY = ShortDay.CASE_STUDY;
    private static final Path REFERENCE = Path.of("..", "shared", "reference");
    private static final Path OSRD_SYNTHETIC = Path.of("core", "src", "test", "resources", "org", "traindyn", "io", "osrd");
    private static final ObjectMapper JSON = new ObjectMapper();

    private static SparkSession spark;

    @BeforeAll
    static void startSpark() {
        spark = Sessions.start("SparkJobsTest", "local[2]");
    }

    @AfterAll
    static void stopSpark() {
        spark.stop();
    }

    /** The output of a command run in this JVM. */
    private static final class Run {
        final int status;
        final String out;
        final String err;

        Run(int status, String out, String err) {
            this.status = status;
            this.out = out;
            this.err = err;
        }
    }

    private interface Command {
        int run(String[] args, PrintStream out, PrintStream err);
    }

    private static Run run(Command c, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = c.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(status, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    private static void assertSameFiles(Path expected, Path actual) throws IOException {
        for (String name : OperationsOutput.FILES) {
            assertArrayEquals(Files.readAllBytes(expected.resolve(name)), Files.readAllBytes(actual.resolve(name)),
                    name + " differs");
        }
    }

    @Test
    void simulateOnSparkWritesTheFilesOfTraindynSimulateByteForByte(@TempDir Path tmp) throws IOException {
        Path timetable = ShortDay.write(tmp.resolve("day"));
        String network = tmp.resolve("day").resolve("network.json").toString();
        Run one = run(org.traindyn.cli.Main::run, "simulate", "--network", network, "--timetable",
                timetable.toString(), "--replications", "6", "--seed", "11", "--threads", "2", "--out",
                tmp.resolve("one").toString());
        assertEquals(0, one.status, one.err);
        // Two replications per task: the first task's first keeps the trajectories, as on one machine.
        Run many = run(Main::run, "simulate", "--network", network, "--timetable", timetable.toString(),
                "--replications", "6", "--seed", "11", "--master", "local[2]", "--per-task", "2", "--out",
                tmp.resolve("spark").toString());
        assertEquals(0, many.status, many.err);
        assertSameFiles(tmp.resolve("one"), tmp.resolve("spark"));
        // The replications differ from each other (the perturbations are drawn), so an order mixed up would show.
        List<String> totals = new ArrayList<>();
        for (String line : Files.readAllLines(tmp.resolve("spark").resolve("replications.csv")).subList(1, 7)) {
            totals.add(line.split(",")[5]);
        }
        assertTrue(totals.stream().distinct().count() > 1, "the six replications have the same total delay: " + totals);
        // The console summary is the same too, but for the lines with the wall time and the folder written.
        assertEquals(withoutRunTime(one.out), withoutRunTime(many.out));
        assertTrue(many.out.contains("on Spark local[2] (3 tasks, 2 at once)"), many.out);
    }

    @Test
    void simulateOnSparkDispatchesByTheRuleItIsGivenAsTraindynSimulateDoes(@TempDir Path tmp) throws IOException {
        // The intercity overtakes the freight at the loop only by priorities, and only if the freight may wait long
        // enough: the rule, the hold time, the supervision and the motion's planning reach the executors.
        String network = "examples/data/passing-loop.network.json";
        String timetable = "examples/data/overtaking.timetable.json";
        for (String[] rule : new String[][] {{"--dispatching", "priorities"},
            {"--dispatching", "priorities", "--hold", "120"},
            {"--dispatching", "priorities", "--supervision", "at-events"},
            {"--dispatching", "priorities", "--supervision", "at-events", "--motion", "closed-form"}}) {
            String name = String.join("-", rule).replace("--", "");
            List<String> common = new ArrayList<>(List.of("simulate", "--network", network, "--timetable", timetable,
                    "--replications", "2", "--seed", "3"));
            common.addAll(List.of(rule));
            List<String> one = new ArrayList<>(common);
            one.addAll(List.of("--threads", "2", "--out", tmp.resolve("one-" + name).toString()));
            List<String> many = new ArrayList<>(common);
            many.addAll(List.of("--master", "local[2]", "--out", tmp.resolve("spark-" + name).toString()));
            Run a = run(org.traindyn.cli.Main::run, one.toArray(new String[0]));
            assertEquals(0, a.status, a.err);
            Run b = run(Main::run, many.toArray(new String[0]));
            assertEquals(0, b.status, b.err);
            assertSameFiles(tmp.resolve("one-" + name), tmp.resolve("spark-" + name));
            assertEquals(withoutRunTime(a.out), withoutRunTime(b.out));
            assertTrue(b.out.contains(Arrays.asList(rule).contains("--hold") ? "dispatching: priorities, hold 120 s"
                    : "dispatching: priorities, hold 300 s"), b.out);
            assertEquals(Arrays.asList(rule).contains("--supervision"), b.out.contains("\nsupervision: at events\n"),
                    b.out);
            assertEquals(Arrays.asList(rule).contains("--motion"), b.out.contains("\nmotion: closed form\n"), b.out);
        }
        assertTrue(!Arrays.equals(Files.readAllBytes(tmp.resolve("spark-dispatching-priorities").resolve("events.csv")),
                Files.readAllBytes(tmp.resolve("spark-dispatching-priorities-hold-120").resolve("events.csv"))),
                "the hold time changes the runs");
    }

    @Test
    void osrdSchedulesFindTheirRollingStockOnTheExecutors(@TempDir Path tmp) throws IOException {
        // The rolling stock is found by name among the .json files of the schedules' folder: they are shipped too.
        String infra = OSRD_SYNTHETIC.resolve("synthetic_infra.json").toString();
        String schedules = OSRD_SYNTHETIC.resolve("synthetic_schedules.json").toString();
        Run one = run(org.traindyn.cli.Main::run, "simulate", "--network", infra, "--timetable", schedules,
                "--replications", "2", "--threads", "2", "--out", tmp.resolve("one").toString());
        assertEquals(0, one.status, one.err);
        Run many = run(Main::run, "simulate", "--network", infra, "--timetable", schedules, "--replications", "2",
                "--master", "local[2]", "--out", tmp.resolve("spark").toString());
        assertEquals(0, many.status, many.err);
        assertSameFiles(tmp.resolve("one"), tmp.resolve("spark"));
    }

    private static String withoutRunTime(String summary) {
        return summary.replaceAll("(?m)^(run time|wrote) .*$", "");
    }

    @Test
    void runtimesOnSparkGiveTheFiguresOfTraindynRuntime(@TempDir Path tmp) throws IOException {
        Path rt = REFERENCE.resolve("railtoolkit");
        String[][] pairs = {
            {rt.resolve("trains/local.yaml").toAbsolutePath().toString(), rt.resolve("paths/const.yaml").toAbsolutePath().toString()},
            {rt.resolve("trains/freight.yaml").toAbsolutePath().toString(), rt.resolve("paths/slope.yaml").toAbsolutePath().toString()},
            {REFERENCE.resolve("osrd/standard_train.json").toAbsolutePath().toString(), rt.resolve("paths/speed.yaml").toAbsolutePath().toString()},
            {"ICE1", CASE_STUDY.resolve("route.json").toAbsolutePath().toString()},
            // Too weak for the climbs of the real-world path: reported in its line, the others computed.
            {REFERENCE.resolve("osrd/dual-mode_rolling_stock.json").toAbsolutePath().toString(), rt.resolve("paths/realworld.yaml").toAbsolutePath().toString()},
        };
        StringBuilder batch = new StringBuilder("# a test batch\ntrain,path\n");
        for (String[] p : pairs) {
            batch.append('"').append(p[0]).append("\",\"").append(p[1]).append("\"\n");
        }
        Path file = tmp.resolve("pairs.csv");
        Files.writeString(file, batch);
        Run many = run(Main::run, "runtimes", "--pairs", file.toString(), "--master", "local[2]", "--per-task", "2",
                "--out", tmp.resolve("out").toString(), "--parquet", tmp.resolve("parquet").toString());
        assertEquals(1, many.status, "one pair fails: " + many.err + many.out);
        assertTrue(many.out.contains("5 pairs: 4 computed, 1 failed"), many.out);

        List<String[]> lines = csv(tmp.resolve("out").resolve("runtimes.csv"));
        List<String[]> points = csv(tmp.resolve("out").resolve("points.csv"));
        assertEquals(pairs.length, lines.size());
        for (int i = 0; i < pairs.length; i++) {
            String[] line = lines.get(i);
            Run one = run(org.traindyn.cli.Main::run, "runtime", "--train", pairs[i][0], "--path", pairs[i][1], "--json");
            if (i == 4) {
                assertEquals(2, one.status, "traindyn runtime refuses the pair too");
                assertTrue(one.err.contains("stalls") && line[10].contains("stalls"), one.err + " / " + line[10]);
                continue;
            }
            assertEquals(0, one.status, one.err);
            JsonNode json = JSON.readTree(one.out);
            // The same numbers, read back from both: the CSV rounds as --json does.
            assertEquals(json.get("runningTime_s").asDouble(), Double.parseDouble(line[5]), 0.0, "pair " + (i + 1));
            assertEquals(json.get("distance_m").asDouble(), Double.parseDouble(line[6]), 0.0);
            assertEquals(json.get("energy_kWh").asDouble(), Double.parseDouble(line[7]), 0.0);
            assertEquals(json.get("maxSpeed_mps").asDouble(), Double.parseDouble(line[8]), 0.0);
            List<String[]> mine = new ArrayList<>();
            for (String[] p : points) {
                if (p[0].equals(line[0])) {
                    mine.add(p);
                }
            }
            assertEquals(json.get("points").size(), mine.size(), "pair " + (i + 1));
            assertEquals(json.get("points").size(), Integer.parseInt(line[9]));
            for (int k = 0; k < mine.size(); k++) {
                JsonNode p = json.get("points").get(k);
                String[] q = mine.get(k);
                assertEquals(p.get("name").asText(), q[4]);
                assertEquals(p.get("kind").asText(), q[5]);
                assertEquals(p.get("position_m").asDouble(), Double.parseDouble(q[6]), 0.0);
                assertEquals(p.get("time_s").asDouble(), Double.parseDouble(q[7]), 0.0);
                assertEquals(p.get("speed_mps").asDouble(), Double.parseDouble(q[8]), 0.0);
                if (p.has("departure_s")) {
                    assertEquals(p.get("departure_s").asDouble(), Double.parseDouble(q[9]), 0.0);
                }
            }
        }
        // Parquet holds the same pairs and points, unrounded.
        List<Row> parquet = spark.read().parquet(tmp.resolve("parquet").resolve("runtimes").toString())
                .orderBy("pair").collectAsList();
        assertEquals(pairs.length, parquet.size());
        assertEquals(Double.parseDouble(lines.get(0)[5]), parquet.get(0).<Double>getAs("runningTimeS"), 0.0005);
        assertEquals(points.size(), spark.read().parquet(tmp.resolve("parquet").resolve("points").toString()).count());
    }

    /** The fields of a CSV file's lines after the header (quoted fields as our writers quote them). */
    private static List<String[]> csv(Path file) throws IOException {
        List<String[]> out = new ArrayList<>();
        try (Stream<String> lines = Files.lines(file)) {
            lines.skip(1).forEach(l -> out.add(RuntimeBatch.fields(file, "", l).toArray(new String[0])));
        }
        return out;
    }

    @Test
    void aNegativeZeroAndNaNComeBackFromTheExecutorsAsTheyWent() {
        // "%.3f" writes -0.0 as "-0.000": a record that lost the sign of a zero would change a file's bytes.
        EventRecord e = new EventRecord();
        e.setKind("PASS");
        e.setPlannedS(-0.0);
        e.setActualS(Double.NaN);
        e.setCaughtFromS(Map.of("IC0620", -0.0));
        EventRecord back = spark.createDataset(List.of(e), Encoders.bean(EventRecord.class)).repartition(2)
                .collectAsList().get(0);
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(back.getPlannedS()));
        assertTrue(Double.isNaN(back.getActualS()));
        assertEquals(Double.doubleToRawLongBits(-0.0), Double.doubleToRawLongBits(back.getCaughtFromS().get("IC0620")));
        assertNull(back.getStation());
    }
}
