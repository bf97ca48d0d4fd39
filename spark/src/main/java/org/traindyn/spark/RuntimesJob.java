package org.traindyn.spark;

import java.io.IOException;
import java.io.PrintStream;
import java.io.Serializable;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.apache.hadoop.fs.FileSystem;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.api.java.function.FlatMapFunction;
import org.apache.spark.api.java.function.MapPartitionsFunction;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.sql.Dataset;
import org.apache.spark.sql.Encoders;
import org.apache.spark.sql.SparkSession;
import org.traindyn.TrainCharacteristics;
import org.traindyn.cli.Arguments;
import org.traindyn.io.AtomicFiles;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.runtime.RunningTimeException;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.TimedPoint;

/**
 * {@code traindyn-spark runtimes}: the running times of the (train, path) pairs of a batch file
 * ({@link RuntimeBatch}) as a Spark job, a Dataset map from pair to {@link RuntimeRecord}. The files are read and
 * checked once on the driver and shipped to the executors; each pair is computed as {@code traindyn runtime}
 * computes it. The results go to CSV on the driver and, if asked, to Parquet through Spark.
 */
final class RuntimesJob {

    /** The options that take no value. */
    static final Set<String> FLAGS = Set.of("--help");
    /** The options that take a value. */
    static final Set<String> OPTIONS = Set.of("--pairs", "--out", "--parquet", "--master", "--per-task",
            "--mass-model", "--step", "--integrator");
    /** With no {@code --per-task}, this many tasks per core the master has: small enough to balance the load. */
    static final int TASKS_PER_CORE = 4;

    private final Path pairsFile;
    private final String outDir;
    private final String parquet;
    private final String master;
    private final Integer perTask;
    private final CalculatorSettings settings;

    private RuntimesJob(Arguments args) {
        pairsFile = Arguments.path(args.required("--pairs"), "--pairs");
        outDir = Options.outDir(args, "--out");
        parquet = args.optional("--parquet");
        if (parquet != null && !parquet.contains("://") && Files.exists(Arguments.path(parquet, "--parquet"))) {
            throw new BadUsageException("--parquet " + parquet + " exists already: Spark writes a new folder");
        }
        master = args.optional("--master");
        String k = args.optional("--per-task");
        perTask = k == null ? null : (int) Options.integer(args, "--per-task", 1, RuntimeBatch.MAX_PAIRS, 1);
        settings = CalculatorSettings.of(args);
        args.rejectUnused();
    }

    static void usage(PrintStream out) {
        out.println("usage: traindyn-spark runtimes --pairs FILE [--out DIR] [--parquet DIR] [--master URL]");
        out.println("                               [--per-task K] [--mass-model point|strip] [--step SECONDS]");
        out.println("                               [--integrator rk4|euler|dp]");
        out.println("  --pairs FILE       CSV: a header line 'train,path', then one pair a line; a train is a train file");
        out.println("                     (TrainDyn JSON, railtoolkit YAML, OSRD rolling stock) or a catalogue name");
        out.println("                     (traindyn trains), a path a TrainDyn route JSON or railtoolkit running-path");
        out.println("                     YAML; file names relative to FILE's folder; lines starting with # are skipped");
        out.println("  --out DIR          write DIR/runtimes.csv (one line per pair: running time, distance, energy,");
        out.println("                     top speed) and DIR/points.csv (arrival at each stop and point of interest)");
        out.println("  --parquet DIR      also write DIR/runtimes and DIR/points as Parquet, unrounded (any file system");
        out.println("                     Spark writes to: a folder here, hdfs://..., s3a://...); DIR must not exist");
        out.println("  --master URL       Spark master: local[N] runs N tasks at once on this machine (default: the");
        out.println("                     master spark-submit was given, else " + Sessions.DEFAULT_MASTER + ")");
        out.println("  --per-task K       pairs per Spark task (default: " + TASKS_PER_CORE + " tasks per core)");
        out.println("  --mass-model, --step, --integrator: as traindyn runtime (traindyn runtime --help)");
        out.println("  --help             this text");
        out.println("A pair that cannot be run (a train too weak for a climb) is reported in its line and makes the exit");
        out.println("status 1; bad input or usage exits with status 2, before Spark starts.");
    }

    /**
     * Reads the options and the batch with every file it names, on the driver, before Spark starts.
     *
     * @param args the command's arguments
     * @return the job, ready to run
     */
    static Prepared prepare(Arguments args) {
        RuntimesJob job = new RuntimesJob(args);
        return new Prepared(job, RuntimeBatch.read(job.pairsFile));
    }

    /** A job whose input is read and checked. */
    static final class Prepared {
        private final RuntimesJob job;
        private final RuntimeBatch batch;

        private Prepared(RuntimesJob job, RuntimeBatch batch) {
            this.job = job;
            this.batch = batch;
        }

        /** @return the master it asks for with {@code --master}, or null */
        String master() {
            return job.master;
        }

        /**
         * Computes the pairs on a session, writes the files and prints the summary.
         *
         * @param spark the session
         * @param out standard output
         * @param err standard error
         * @return the exit status: 0, or 1 if a pair could not be computed
         */
        int run(SparkSession spark, PrintStream out, PrintStream err) {
            return job.run(spark, batch, out, err);
        }
    }

    /** What every task needs: the batch and the settings. */
    private static final class Work implements Serializable {
        private static final long serialVersionUID = 1L;
        final RuntimeBatch batch;
        final CalculatorSettings settings;

        Work(RuntimeBatch batch, CalculatorSettings settings) {
            this.batch = batch;
            this.settings = settings;
        }
    }

    /**
     * The results as a Dataset: pair i (from 0) to its record.
     *
     * @param spark the session
     * @param batch the batch
     * @param settings the calculation's settings
     * @param tasks the number of tasks
     * @return the records, not yet computed
     */
    static Dataset<RuntimeRecord> results(SparkSession spark, RuntimeBatch batch, CalculatorSettings settings,
                                          int tasks) {
        Broadcast<Work> work = JavaSparkContext.fromSparkContext(spark.sparkContext())
                .broadcast(new Work(batch, settings));
        MapPartitionsFunction<Long, RuntimeRecord> compute = indices -> {
            Work w = work.value();
            RuntimeBatch.Models models = w.batch.models();
            RunningTimeCalculator calc = w.settings.calculator();
            List<RuntimeRecord> out = new ArrayList<>();
            while (indices.hasNext()) {
                int i = indices.next().intValue();
                out.add(compute(i, w.batch.pairs().get(i), models, calc));
            }
            return out.iterator();
        };
        return spark.range(0, batch.pairs().size(), 1, tasks).mapPartitions(compute,
                Encoders.bean(RuntimeRecord.class));
    }

    /** One pair, as {@code traindyn runtime} computes it. */
    private static RuntimeRecord compute(int i, RuntimeBatch.Pair p, RuntimeBatch.Models models,
                                         RunningTimeCalculator calc) {
        TrainCharacteristics train = models.train(p);
        Route route = models.route(p);
        RuntimeRecord r = new RuntimeRecord();
        r.setPair(i + 1);
        r.setLine(p.line);
        r.setTrain(p.train);
        r.setPath(p.path);
        r.setTrainName(train.name());
        r.setPathName(route.name());
        List<PointRecord> points = new ArrayList<>();
        RunningTimeResult res;
        try {
            res = calc.calculate(train, route);
        } catch (IllegalArgumentException | RunningTimeException e) {
            r.setError(e.getMessage() == null ? e.toString() : e.getMessage().replaceAll("\\s*\\R\\s*", " "));
            r.setRunningTimeS(Double.NaN);
            r.setDistanceM(Double.NaN);
            r.setEnergyKWh(Double.NaN);
            r.setMaxSpeedMps(Double.NaN);
            r.setPoints(points);
            return r;
        }
        r.setRunningTimeS(res.runningTimeS());
        r.setDistanceM(res.distanceM());
        r.setEnergyKWh(res.tractionEnergyKWh());
        r.setMaxSpeedMps(res.maxSpeedMps());
        int k = 0;
        for (TimedPoint t : res.points()) {
            PointRecord pr = new PointRecord();
            pr.setPair(i + 1);
            pr.setIndex(++k);
            pr.setName(t.name());
            boolean stop = t.kind() == TimedPoint.Kind.STOP;
            pr.setKind(stop ? "stop" : "point_of_interest");
            pr.setPositionM(t.positionM());
            pr.setTimeS(t.timeS());
            pr.setSpeedMps(t.speedMps());
            pr.setDepartureS(stop ? t.departureS() : Double.NaN);
            points.add(pr);
        }
        r.setPoints(points);
        return r;
    }

    private int run(SparkSession spark, RuntimeBatch batch, PrintStream out, PrintStream err) {
        int n = batch.pairs().size();
        int k = perTask != null ? perTask
                : Math.max(1, (n + TASKS_PER_CORE * spark.sparkContext().defaultParallelism() - 1)
                        / (TASKS_PER_CORE * spark.sparkContext().defaultParallelism()));
        int tasks = (n + k - 1) / k;
        if (parquet != null && exists(spark, parquet)) {
            err.println("traindyn-spark: --parquet " + parquet + " exists already: Spark writes a new folder");
            return Main.EXIT_BAD_INPUT;
        }
        long t0 = System.nanoTime();
        Dataset<RuntimeRecord> results = results(spark, batch, settings, tasks);
        if (parquet != null) {
            results = results.persist(); // computed once, for the driver's files and for Parquet
        }
        List<RuntimeRecord> all = new ArrayList<>(results.collectAsList());
        double wallS = (System.nanoTime() - t0) / 1e9;
        all.sort(Comparator.comparingInt(RuntimeRecord::getPair));
        if (outDir != null) {
            Path dir = Paths.get(outDir);
            new AtomicFiles().add(dir.resolve("runtimes.csv"), RuntimesOutput.runtimesCsv(all))
                    .add(dir.resolve("points.csv"), RuntimesOutput.pointsCsv(all)).commit();
        }
        if (parquet != null) {
            String base = parquet.endsWith("/") ? parquet : parquet + "/";
            results.drop("points").orderBy("pair").write().parquet(base + "runtimes");
            FlatMapFunction<RuntimeRecord, PointRecord> points = r -> r.getPoints().iterator();
            results.flatMap(points, Encoders.bean(PointRecord.class)).orderBy("pair", "index").write()
                    .parquet(base + "points");
            results.unpersist();
        }
        out.print(RuntimesOutput.summary(all));
        out.printf(Locale.ROOT, "run time %.2f s on Spark %s (%d task%s, %d at once)%n", wallS,
                spark.sparkContext().master(), tasks, tasks == 1 ? "" : "s", spark.sparkContext().defaultParallelism());
        if (outDir != null) {
            out.println("wrote " + outDir + ": runtimes.csv, points.csv");
        }
        if (parquet != null) {
            out.println("wrote " + parquet + ": runtimes, points (Parquet)");
        }
        return all.stream().allMatch(r -> r.getError() == null) ? 0 : 1;
    }

    private static boolean exists(SparkSession spark, String dir) {
        try {
            org.apache.hadoop.fs.Path p = new org.apache.hadoop.fs.Path(dir);
            FileSystem fs = p.getFileSystem(spark.sparkContext().hadoopConfiguration());
            return fs.exists(p);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot look at --parquet " + dir + ": " + e.getMessage(), e);
        }
    }
}
