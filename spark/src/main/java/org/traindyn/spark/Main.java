package org.traindyn.spark;

import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.util.Arrays;
import java.util.List;
import java.util.Set;
import org.apache.spark.sql.SparkSession;
import org.traindyn.cli.Arguments;
import org.traindyn.cli.UsageException;
import org.traindyn.io.DataFormatException;

/**
 * Entry point of {@code traindyn-spark} ({@code ./traindyn-spark} on a local master, or the same JAR given to
 * {@code spark-submit}): the replications of {@code traindyn simulate} and batches of running times as Spark jobs.
 * Options and input files are checked before Spark starts; bad ones exit with status 2 and one line on stderr.
 */
public final class Main {

    /** Exit code for bad input or bad usage, as the library's command line. */
    public static final int EXIT_BAD_INPUT = 2;

    private static final Set<String> HELP = Set.of("--help", "-h", "help");

    private Main() {
    }

    /**
     * Runs a command and exits with its status.
     *
     * @param args command-line arguments
     */
    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    /**
     * Runs a command: starts a Spark session for it (or takes the one running in this JVM) and stops the session
     * it started.
     *
     * @param args command-line arguments
     * @param out standard output
     * @param err standard error
     * @return the exit status: 0 on success, 1 if a replication or a pair failed, 2 on bad input or usage
     */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (args.length == 0 || HELP.contains(args[0])) {
            if (args.length > 1 && args[1].equals("simulate")) {
                SimulateJob.usage(out);
            } else if (args.length > 1 && args[1].equals("runtimes")) {
                RuntimesJob.usage(out);
            } else {
                usage(args.length == 0 ? err : out);
                return args.length == 0 ? EXIT_BAD_INPUT : 0;
            }
            return 0;
        }
        String command = args[0];
        List<String> rest = Arrays.asList(args).subList(1, args.length);
        String[] options = rest.toArray(new String[0]);
        try {
            switch (command) {
                case "simulate": {
                    if (rest.contains("--help") || rest.contains("-h")) {
                        SimulateJob.usage(out);
                        return 0;
                    }
                    SimulateJob.Prepared job = SimulateJob.prepare(
                            new Arguments(options, SimulateJob.FLAGS, SimulateJob.OPTIONS));
                    return onSpark("traindyn simulate", job.master(), spark -> job.run(spark, out, err), err);
                }
                case "runtimes": {
                    if (rest.contains("--help") || rest.contains("-h")) {
                        RuntimesJob.usage(out);
                        return 0;
                    }
                    RuntimesJob.Prepared job = RuntimesJob.prepare(
                            new Arguments(options, RuntimesJob.FLAGS, RuntimesJob.OPTIONS));
                    return onSpark("traindyn runtimes", job.master(), spark -> job.run(spark, out, err), err);
                }
                default:
                    throw new BadUsageException("unknown command '" + Arguments.abbreviated(command) + "'");
            }
        } catch (UsageException | BadUsageException e) {
            String help = command.equals("simulate") || command.equals("runtimes")
                    ? "traindyn-spark " + command + " --help lists its options" : "traindyn-spark --help lists the commands";
            err.println("traindyn-spark: " + oneLine(e.getMessage()) + " (" + help + ")");
            return EXIT_BAD_INPUT;
        } catch (DataFormatException | UncheckedIOException e) {
            err.println("traindyn-spark: " + oneLine(e.getMessage()));
            return EXIT_BAD_INPUT;
        }
    }

    /** A job on a session. */
    interface Job {
        /**
         * @param spark the session
         * @return the exit status
         */
        int run(SparkSession spark);
    }

    private static int onSpark(String appName, String masterOption, Job job, PrintStream err) {
        String master = Sessions.master(masterOption);
        // A session already running in this JVM (an application or a test that calls run) is used as it is.
        boolean running = SparkSession.getDefaultSession().isDefined();
        SparkSession spark;
        try {
            spark = running ? SparkSession.getDefaultSession().get() : Sessions.start(appName, master);
        } catch (Exception e) {
            // Spark throws its SparkException (a master URL it cannot parse) undeclared, as Scala code may.
            err.println("traindyn-spark: cannot start Spark on master " + master + ": " + oneLine(e.getMessage()));
            return EXIT_BAD_INPUT;
        }
        try {
            return job.run(spark);
        } catch (DataFormatException | UncheckedIOException | UsageException | BadUsageException e) {
            throw e;
        } catch (Exception e) {
            // A job Spark gave up on (a task failed on every attempt, executors lost): Spark's log has the details.
            Throwable root = e;
            while (root.getCause() != null && root.getCause() != root) {
                root = root.getCause();
            }
            err.println("traindyn-spark: the Spark job failed: " + oneLine(String.valueOf(root.getMessage())));
            return 1;
        } finally {
            if (!running) {
                spark.stop();
            }
        }
    }

    private static String oneLine(String message) {
        return message == null ? "error" : message.replaceAll("\\s*\\R\\s*", " ");
    }

    static void usage(PrintStream out) {
        out.println("usage: traindyn-spark COMMAND [OPTIONS]");
        out.println("commands:");
        out.println("  simulate   the replications of traindyn simulate as a Spark job, one task per replication;");
        out.println("             the same files as traindyn simulate. Options: traindyn-spark simulate --help");
        out.println("  runtimes   running times of a list of (train, path) pairs as a Spark job, written as CSV");
        out.println("             (and Parquet). Options: traindyn-spark runtimes --help");
        out.println("  help       this text (also --help or -h); traindyn-spark help COMMAND shows a command's options");
        out.println("Every command takes --master URL (local[N] on this machine; under spark-submit, its own --master).");
        out.println("Bad input or usage exits with status 2 and one line on stderr naming the file, field and reason.");
    }
}
