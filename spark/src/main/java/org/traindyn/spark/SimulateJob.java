package org.traindyn.spark;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.api.java.function.MapPartitionsFunction;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.sql.Dataset;
import org.apache.spark.sql.Encoders;
import org.apache.spark.sql.SparkSession;
import org.traindyn.cli.Arguments;
import org.traindyn.dispatch.DispatchingRules;
import org.traindyn.io.OperationsOutput;
import org.traindyn.operations.Punctuality;
import org.traindyn.operations.Replication;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableSimulation;

/**
 * {@code traindyn-spark simulate}: the replications of {@code traindyn simulate} as a Spark job. The network and
 * timetable are read and checked once on the driver and their files shipped to the executors (a broadcast); each
 * task runs its replications (seed {@code S + i} for the i-th, as on one machine) and sends back one
 * {@link ReplicationRecord} each; the records are collected as a {@code Dataset}, and the statistics and files are
 * the library's own, computed from them on the driver. With the same seed the outputs are byte for byte those of
 * {@code traindyn simulate}.
 */
final class SimulateJob {

    /** The options that take no value. */
    static final Set<String> FLAGS = Set.of("--help");
    /** The options that take a value. */
    static final Set<String> OPTIONS = Set.of("--network", "--timetable", "--rolling-stock", "--replications", "--seed",
            "--out", "--master", "--per-task", "--dispatching", "--hold", "--supervision",
            "--motion");
    /** The most replications, as {@code traindyn simulate}: all of them come back to the driver for the files. */
    static final int MAX_REPLICATIONS = 10_000;

    private final Path networkFile;
    private final Path timetableFile;
    private final Path rollingStock;
    private final int replications;
    private final Long seedOption;
    private final String outDir;
    private final String master;
    private final int perTask;
    private final DispatchingRules rules;
    private final boolean atEvents;
    private final boolean closedForm;

    private SimulateJob(Arguments args) {
        networkFile = Arguments.path(args.required("--network"), "--network");
        timetableFile = Arguments.path(args.required("--timetable"), "--timetable");
        replications = (int) Options.integer(args, "--replications", 1, MAX_REPLICATIONS, 1);
        String seedText = args.optional("--seed");
        if (seedText != null) {
            try {
                seedOption = Long.parseLong(seedText.trim());
            } catch (NumberFormatException e) {
                throw new BadUsageException("--seed must be a whole number, was '" + Arguments.abbreviated(seedText)
                        + "'");
            }
        } else {
            seedOption = null;
        }
        outDir = Options.outDir(args, "--out");
        String stockDir = args.optional("--rolling-stock");
        rollingStock = stockDir == null ? null : Arguments.path(stockDir, "--rolling-stock");
        if (rollingStock != null && !Files.isDirectory(rollingStock)) {
            throw new BadUsageException("--rolling-stock " + stockDir + " is not a directory");
        }
        master = args.optional("--master");
        perTask = (int) Options.integer(args, "--per-task", 1, MAX_REPLICATIONS, 1);
        rules = Options.dispatching(args);
        atEvents = Options.supervisionAtEvents(args);
        closedForm = Options.motionInClosedForm(args);
        args.rejectUnused();
    }

    static void usage(PrintStream out) {
        out.println("usage: traindyn-spark simulate --network FILE --timetable FILE [--rolling-stock DIR]");
        out.println("                               [--replications N] [--seed S] [--out DIR] [--master URL]");
        out.println("                               [--per-task K]");
        out.println("                               [--dispatching first-come-first-served|priorities|reservation-only]");
        out.println("                               [--hold SECONDS] [--supervision every-period|at-events]");
        out.println("                               [--motion rk4|closed-form]");
        out.println("  --network, --timetable, --rolling-stock, --replications, --seed, --out, --dispatching, --hold,");
        out.println("  --supervision, --motion:");
        out.println("                     as traindyn simulate");
        out.println("                     (traindyn simulate --help); the same seed gives the same files, byte for byte");
        out.println("  --master URL       Spark master: local[N] runs N tasks at once on this machine (default: the");
        out.println("                     master spark-submit was given, else " + Sessions.DEFAULT_MASTER + ")");
        out.println("  --per-task K       replications per Spark task, 1 - " + MAX_REPLICATIONS + " (default 1)");
        out.println("  --help             this text");
        out.println("The files are read on the driver and shipped to the executors: they need no shared file system.");
        out.println("A run stopped by a deadlock or an error of the simulation is reported and makes the exit status 1;");
        out.println("bad input or usage exits with status 2, before Spark starts.");
    }

    /**
     * Reads the options and the input files on the driver, before Spark starts.
     *
     * @param args the command's arguments
     * @return the job, ready to run
     * @throws BadUsageException for bad usage
     * @throws org.traindyn.io.DataFormatException for bad input
     */
    static Prepared prepare(Arguments args) {
        SimulateJob job = new SimulateJob(args);
        return new Prepared(job, TimetableScenario.read(job.networkFile, job.timetableFile, job.rollingStock));
    }

    /** A job whose input is read and checked: what runs it needs only a session. */
    static final class Prepared {
        private final SimulateJob job;
        private final TimetableScenario.OnDriver input;

        private Prepared(SimulateJob job, TimetableScenario.OnDriver input) {
            this.job = job;
            this.input = input;
        }

        /** @return the master it asks for with {@code --master}, or null */
        String master() {
            return job.master;
        }

        /**
         * Runs the replications on a session, writes the outputs and prints the summary.
         *
         * @param spark the session
         * @param out standard output
         * @param err standard error
         * @return the exit status: 0, or 1 if a replication stopped before its end or failed
         */
        int run(SparkSession spark, PrintStream out, PrintStream err) {
            return job.run(spark, input, out, err);
        }
    }

    /**
     * The replications as a Dataset: one record per replication, {@code perTask} of them per task.
     *
     * @param spark the session
     * @param scenario what the executors read the timetable from
     * @param firstSeed the seed of the first replication
     * @param count how many
     * @param perTask how many one task runs
     * @param rules the dispatching rules of every replication
     * @return the records, not yet computed
     */
    static Dataset<ReplicationRecord> replications(SparkSession spark, TimetableScenario scenario, long firstSeed,
                                                   int count, int perTask, DispatchingRules rules) {
        return replications(spark, scenario, firstSeed, count, perTask, rules, false, false);
    }

    /**
     * As {@link #replications(SparkSession, TimetableScenario, long, int, int, DispatchingRules)}, the trains
     * supervised at events or every period, their motion planned in closed form or with RK4.
     *
     * @param spark the session
     * @param scenario what the executors read the timetable from
     * @param firstSeed the seed of the first replication
     * @param count how many
     * @param perTask how many one task runs
     * @param rules the dispatching rules of every replication
     * @param atEvents true to supervise the trains at events
     * @param closedForm true to plan the trains' motion in closed form
     * @return the records, not yet computed
     */
    static Dataset<ReplicationRecord> replications(SparkSession spark, TimetableScenario scenario, long firstSeed,
                                                   int count, int perTask, DispatchingRules rules,
                                                   boolean atEvents, boolean closedForm) {
        Broadcast<TimetableScenario> shipped = JavaSparkContext.fromSparkContext(spark.sparkContext())
                .broadcast(scenario);
        int tasks = (count + perTask - 1) / perTask;
        // The rules go to the executors by name and hold time (they are not serializable themselves).
        String rulesName = rules.name();
        double holdS = rules.holdS();
        MapPartitionsFunction<Long, ReplicationRecord> run = indices -> {
            DispatchingRules named = DispatchingRules.named(rulesName);
            TimetableSimulation simulation = shipped.value().simulation().withDispatching(
                    named.order() == DispatchingRules.Order.PRIORITIES ? named.withHoldS(holdS) : named)
                    .withSupervisionAtEvents(atEvents).withClosedForm(closedForm);
            List<ReplicationRecord> out = new ArrayList<>();
            while (indices.hasNext()) {
                int i = indices.next().intValue();
                long seed = firstSeed + i;
                try {
                    // As TimetableSimulation.replicate: perturbed, and trajectories kept for the first only.
                    out.add(ReplicationRecords.of(i, simulation.run(seed, true, i == 0)));
                } catch (RuntimeException e) {
                    out.add(ReplicationRecords.failed(i, seed, e));
                }
            }
            return out.iterator();
        };
        return spark.range(0, count, 1, tasks).mapPartitions(run, Encoders.bean(ReplicationRecord.class));
    }

    private int run(SparkSession spark, TimetableScenario.OnDriver input, PrintStream out, PrintStream err) {
        Timetable timetable = input.timetable();
        long seed = seedOption != null ? seedOption : timetable.seed();
        long t0 = System.nanoTime();
        List<ReplicationRecord> records = new ArrayList<>(
                replications(spark, input.shipped(), seed, replications, perTask, rules, atEvents, closedForm)
                        .collectAsList());
        double wallS = (System.nanoTime() - t0) / 1e9;
        records.sort(Comparator.comparingInt(ReplicationRecord::getIndex));
        for (ReplicationRecord r : records) {
            if (r.getError() != null) {
                // The first in seed order, as traindyn simulate reports it.
                err.println("traindyn-spark: simulate: " + r.getError().replaceAll("\\s*\\R\\s*", " ")
                        + " (nothing was written)");
                return 1;
            }
        }
        List<Replication> runs = new ArrayList<>();
        for (ReplicationRecord r : records) {
            runs.add(ReplicationRecords.replication(r, timetable));
        }
        Punctuality stats = Punctuality.of(timetable, runs);
        if (outDir != null) {
            OperationsOutput.write(Paths.get(outDir), timetable, runs, stats);
        }
        out.print(OperationsOutput.summary(timetable, runs, stats, rules));
        if (atEvents) {
            out.println("supervision: at events");
        }
        if (closedForm) {
            out.println("motion: closed form");
        }
        double each = 0.0;
        for (Replication r : runs) {
            each += r.runTimeS();
        }
        int tasks = (replications + perTask - 1) / perTask;
        out.printf(Locale.ROOT, "run time %.2f s on Spark %s (%d task%s, %d at once); one replication %.2f s on"
                + " average%n", wallS, spark.sparkContext().master(), tasks, tasks == 1 ? "" : "s",
                spark.sparkContext().defaultParallelism(), each / runs.size());
        if (outDir != null) {
            out.println("wrote " + outDir + ": " + String.join(", ", OperationsOutput.FILES));
        }
        return runs.stream().allMatch(Replication::complete) ? 0 : 1;
    }
}
