package org.traindyn.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.apache.spark.sql.SparkSession;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The command line: help, and bad usage and bad input refused with status 2 before Spark starts. */
class MainTest {

    private static String[] run(int expectedStatus, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        String[] texts = {out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8)};
        assertEquals(expectedStatus, status, texts[0] + texts[1]);
        return texts;
    }

    @Test
    void helpListsTheCommandsAndEachCommandItsOptions() {
        assertTrue(run(0, "--help")[0].contains("  simulate   the replications of traindyn simulate"));
        assertTrue(run(0, "help", "runtimes")[0].startsWith("usage: traindyn-spark runtimes --pairs FILE"));
        assertTrue(run(0, "simulate", "--help")[0].startsWith("usage: traindyn-spark simulate --network FILE"));
        assertTrue(run(2)[1].startsWith("usage: traindyn-spark COMMAND"), "no command: the usage, on stderr");
    }

    @Test
    void badUsageAndBadInputExitWithTwoBeforeSparkStarts(@TempDir Path tmp) throws IOException {
        assertEquals("traindyn-spark: unknown command 'simulat' (traindyn-spark --help lists the commands)\n",
                run(2, "simulat")[1]);
        assertEquals("traindyn-spark: --network is required (traindyn-spark simulate --help lists its options)\n",
                run(2, "simulate", "--timetable", "t.json")[1]);
        assertEquals("traindyn-spark: --per-task must be between 1 and 10000, was 0 (traindyn-spark simulate --help"
                + " lists its options)\n", run(2, "simulate", "--network", "n.json", "--timetable", "t.json",
                "--per-task", "0")[1]);
        assertEquals("traindyn-spark: --dispatching must be first-come-first-served, priorities or reservation-only, was"
                + " 'fifo' (traindyn-spark simulate --help lists its options)\n", run(2, "simulate", "--network", "n.json",
                "--timetable", "t.json", "--dispatching", "fifo")[1]);
        assertEquals("traindyn-spark: --hold goes with --dispatching priorities only (the dispatching is"
                + " first-come-first-served) (traindyn-spark simulate --help lists its options)\n", run(2, "simulate",
                "--network", "n.json", "--timetable", "t.json", "--hold", "60")[1]);
        assertEquals("traindyn-spark: --hold must be a finite number of seconds >= 0, was -1.0 (traindyn-spark simulate"
                + " --help lists its options)\n", run(2, "simulate", "--network", "n.json", "--timetable", "t.json",
                "--dispatching", "priorities", "--hold", "-1")[1]);
        assertEquals("traindyn-spark: --supervision must be every-period or at-events, was 'sometimes' (traindyn-spark"
                + " simulate --help lists its options)\n", run(2, "simulate", "--network", "n.json", "--timetable",
                "t.json", "--supervision", "sometimes")[1]);
        assertEquals("traindyn-spark: --motion must be rk4 or closed-form, was 'euler' (traindyn-spark simulate --help"
                + " lists its options)\n", run(2, "simulate", "--network", "n.json", "--timetable", "t.json",
                "--motion", "euler")[1]);
        Path none = tmp.resolve("none.json");
        assertEquals("traindyn-spark: " + none + ": cannot read the file: it does not exist\n",
                run(2, "simulate", "--network", none.toString(), "--timetable", none.toString())[1]);
        Path pairs = Files.writeString(tmp.resolve("pairs.csv"), "train,path\nICE1\n");
        assertEquals("traindyn-spark: " + pairs + ": line 2: a pair has two fields, train and path; this line has 1\n",
                run(2, "runtimes", "--pairs", pairs.toString())[1]);
        assertEquals("traindyn-spark: --parquet " + tmp + " exists already: Spark writes a new folder"
                + " (traindyn-spark runtimes --help lists its options)\n",
                run(2, "runtimes", "--pairs", pairs.toString(), "--parquet", tmp.toString())[1]);
        assertEquals("traindyn-spark: --step must be between 0.01 s and 60 s, was 0.0 s (traindyn-spark runtimes --help"
                + " lists its options)\n", run(2, "runtimes", "--pairs", pairs.toString(), "--step", "0")[1]);
        assertTrue(SparkSession.getDefaultSession().isEmpty(), "no session was started for input refused");
    }

    @Test
    void aMasterSparkCannotParseIsRefusedInOneLine(@TempDir Path tmp) throws IOException {
        Path pairs = Files.writeString(tmp.resolve("pairs.csv"), "train,path\nICE1,"
                + ShortDay.CASE_STUDY.resolve("route.json").toAbsolutePath() + "\n");
        String err = run(2, "runtimes", "--pairs", pairs.toString(), "--master", "nowhere", "--out",
                tmp.resolve("out").toString())[1];
        assertTrue(err.startsWith("traindyn-spark: cannot start Spark on master nowhere: Could not parse Master URL"),
                err);
        assertEquals(1, err.lines().count(), err);
        assertTrue(Files.notExists(tmp.resolve("out")), "nothing written");
    }

    @Test
    void aMasterGivenTwiceDifferentlyIsRefused() {
        // spark-submit hands its --master over as the system property spark.master.
        System.setProperty("spark.master", "yarn");
        try {
            String m = Sessions.master("local[2]");
            throw new AssertionError("accepted " + m);
        } catch (BadUsageException e) {
            assertEquals("--master local[2] differs from the master spark-submit was given (yarn); give it once",
                    e.getMessage());
        } finally {
            System.clearProperty("spark.master");
        }
        assertEquals("local[*]", Sessions.master(null));
        assertEquals("local[3]", Sessions.master("local[3]"));
    }
}
