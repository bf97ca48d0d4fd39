package org.traindyn.cli;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.function.IntConsumer;
import org.traindyn.dispatch.DispatchingRules;
import org.traindyn.io.DataFormatException;
import org.traindyn.io.DataFiles;
import org.traindyn.io.OperationsOutput;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Punctuality;
import org.traindyn.operations.Replication;
import org.traindyn.operations.ReplicationException;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableSimulation;

/** {@code traindyn simulate}: a timetable run on a network, once or in replications, with punctuality statistics. */
final class SimulateCommand {

    /** The options that take no value. */
    static final Set<String> FLAGS = Set.of("--help");
    /** The options that take a value. */
    static final Set<String> OPTIONS = Set.of("--network", "--timetable", "--rolling-stock", "--replications", "--seed",
            "--out", "--threads", "--dispatching", "--hold", "--supervision", "--motion");
    /** The names {@code --dispatching} takes. */
    static final String RULES = "first-come-first-served, priorities or reservation-only";
    /** The most replications of one command: 10,000 days of the case study take hours already. */
    static final int MAX_REPLICATIONS = 10_000;
    /** The most threads. */
    static final int MAX_THREADS = 256;
    /** A progress line is printed only for runs longer than this, s. */
    private static final double PROGRESS_AFTER_S = 2.0;

    private SimulateCommand() {
    }

    static void usage(PrintStream out) {
        out.println("usage: traindyn simulate --network FILE --timetable FILE [--rolling-stock DIR] [--replications N]");
        out.println("                         [--seed S] [--out DIR] [--threads T]");
        out.println("                         [--dispatching first-come-first-served|priorities|reservation-only]");
        out.println("                         [--hold SECONDS] [--supervision every-period|at-events]");
        out.println("                         [--motion rk4|closed-form]");
        out.println("  --network FILE     network: TrainDyn network JSON (\"format\": \"traindyn-network/1\") or an OSRD");
        out.println("                     railjson 3.4 infrastructure, recognised from the content");
        out.println("  --timetable FILE   timetable: TrainDyn timetable JSON (\"format\": \"traindyn-timetable/1\"; its");
        out.println("                     train files are read relative to it) or OSRD train schedules (a JSON array);");
        out.println("                     each file at most 16 MiB");
        out.println("  --rolling-stock DIR  where OSRD schedules find their rolling_stock_name: the \"name\" of an OSRD");
        out.println("                     rolling-stock file there (default: the timetable's folder)");
        out.println("  --replications N   runs with seeds S, S+1, ..., S+N-1, 1 - " + MAX_REPLICATIONS + " (default 1)");
        out.println("  --seed S           seed of the first run (default: the timetable's seed, else 1)");
        out.println("  --out DIR          write events.csv, trajectories.csv (first run), punctuality-stations.csv,");
        out.println("                     punctuality-trains.csv, propagation.csv, replications.csv, time-distance.svg");
        out.println("                     and delay-distribution.svg: all of them or none");
        out.println("  --threads T        parallel runs, 1 - " + MAX_THREADS + " (default: the number of processors)");
        out.println("  --dispatching R    the order in which trains get single line: first-come-first-served (default),");
        out.println("                     priorities (the timetable's priorities, higher first, then its planned times;");
        out.println("                     a train of higher priority behind passes another at a passing place), or");
        out.println("                     reservation-only (routes reserved as trains come, no direction locks)");
        out.println("  --hold SECONDS     with priorities only: a train waits at most for one that comes to the single");
        out.println("                     line within this time, >= 0 (default " + String.format(Locale.ROOT, "%.0f",
                DispatchingRules.DEFAULT_HOLD_S) + ")");
        out.println("  --supervision S    every-period (default): every train's authority looked at every calculation");
        out.println("                     period; at-events: when it must ask for more, when its motion changes, and");
        out.println("                     at the release of what it waits for (deadlocks reported when they form)");
        out.println("  --motion M         rk4 (default): each train's motion integrated every calculation period;");
        out.println("                     closed-form: each piece planned to its natural end in closed form, the");
        out.println("                     fast way with --supervision at-events (events within milliseconds of rk4's)");
        out.println("  --help             this text");
        out.println("Prints punctuality per station and per train and the delays passed on between trains. A run ended");
        out.println("stopped by a deadlock or by an error of the simulation (a collision it reports) is reported, counted");
        out.println("apart, and makes the exit status 1; bad input or usage exits with status 2.");
    }

    /** Runs the command; returns the exit status. */
    static int run(Arguments args, PrintStream out, PrintStream err) {
        if (args.flag("--help")) {
            usage(out);
            return 0;
        }
        Path networkFile = Arguments.path(args.required("--network"), "--network");
        Path timetableFile = Arguments.path(args.required("--timetable"), "--timetable");
        int replications = (int) integer(args, "--replications", 1, MAX_REPLICATIONS, 1);
        String seedText = args.optional("--seed");
        Long seedOption = null;
        if (seedText != null) {
            try {
                seedOption = Long.parseLong(seedText.trim());
            } catch (NumberFormatException e) {
                throw new UsageException("--seed must be a whole number, was '" + Arguments.abbreviated(seedText) + "'");
            }
        }
        int threads = (int) integer(args, "--threads", 1, MAX_THREADS, Runtime.getRuntime().availableProcessors());
        String outDir = args.optional("--out");
        if (outDir != null) {
            Path dir = Arguments.path(outDir, "--out");
            if (Files.exists(dir) && !Files.isDirectory(dir)) {
                throw new UsageException("--out " + outDir + " is not a directory");
            }
        }
        String stockDir = args.optional("--rolling-stock");
        Path rollingStock = stockDir == null ? null : Arguments.path(stockDir, "--rolling-stock");
        if (rollingStock != null && !Files.isDirectory(rollingStock)) {
            throw new UsageException("--rolling-stock " + stockDir + " is not a directory");
        }
        DispatchingRules rules = dispatching(args.optional("--dispatching"), args.optional("--hold"));
        boolean atEvents = supervisionAtEvents(args.optional("--supervision"));
        boolean closedForm = motionInClosedForm(args.optional("--motion"));
        args.rejectUnused();

        Infrastructure infra = DataFiles.readInfrastructure(networkFile);
        Timetable timetable = DataFiles.readTimetable(timetableFile, infra, rollingStock);
        TimetableSimulation simulation;
        try {
            simulation = TimetableSimulation.of(timetable).withDispatching(rules).withSupervisionAtEvents(atEvents)
                    .withClosedForm(closedForm);
        } catch (IllegalStateException | IllegalArgumentException e) {
            throw new DataFormatException(timetableFile, "trains", e.getMessage(), e);
        }
        long seed = seedOption != null ? seedOption : timetable.seed();
        long t0 = System.nanoTime();
        List<Replication> runs;
        try {
            runs = simulation.replicate(seed, replications, threads, true, progress(err, replications, t0));
        } catch (ReplicationException e) {
            // Not bad input: the simulation itself failed (it reports what it could not do rather than go on).
            err.println("traindyn: simulate: " + e.getMessage().replaceAll("\\s*\\R\\s*", " ")
                    + " (nothing was written)");
            return 1;
        }
        double wallS = (System.nanoTime() - t0) / 1e9;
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
        out.printf(Locale.ROOT, "run time %.2f s on %d thread%s; one replication %.2f s on average%n", wallS,
                Math.min(threads, replications), Math.min(threads, replications) == 1 ? "" : "s", each / runs.size());
        if (outDir != null) {
            out.println("wrote " + outDir + ": " + String.join(", ", OperationsOutput.FILES));
        }
        return runs.stream().allMatch(Replication::complete) ? 0 : 1;
    }

    /**
     * Whether {@code --supervision} asks for the supervision at events.
     *
     * @param value the option's value, or null (every period)
     * @return true for {@code at-events}
     * @throws UsageException naming the values it takes
     */
    static boolean supervisionAtEvents(String value) {
        return twoWay("--supervision", value, "every-period", "at-events");
    }

    /**
     * Whether {@code --motion} asks for the motion planned in closed form.
     *
     * @param value the option's value, or null (RK4)
     * @return true for {@code closed-form}
     * @throws UsageException naming the values it takes
     */
    static boolean motionInClosedForm(String value) {
        return twoWay("--motion", value, "rk4", "closed-form");
    }

    /** An option of two values: false for the first (or none), true for the second; another refused naming both. */
    private static boolean twoWay(String option, String value, String off, String on) {
        if (value == null || value.trim().equals(off)) {
            return false;
        }
        if (value.trim().equals(on)) {
            return true;
        }
        throw new UsageException(option + " must be " + off + " or " + on + ", was '" + Arguments.abbreviated(value)
                + "'");
    }

    /**
     * The dispatching rules of {@code --dispatching} and {@code --hold}.
     *
     * @param name the value of {@code --dispatching}, or null (first come, first served)
     * @param hold the value of {@code --hold}, or null (the default hold time)
     * @return the rules
     * @throws UsageException for an unknown name, a hold time that is no finite number of seconds &gt;= 0, or a hold
     *     time without {@code --dispatching priorities}
     */
    static DispatchingRules dispatching(String name, String hold) {
        DispatchingRules rules = DispatchingRules.firstComeFirstServed();
        if (name != null) {
            try {
                rules = DispatchingRules.named(name.trim());
            } catch (IllegalArgumentException e) {
                throw new UsageException("--dispatching must be " + RULES + ", was '" + Arguments.abbreviated(name) + "'");
            }
        }
        if (hold == null) {
            return rules;
        }
        if (!rules.dispatches() || rules.order() != DispatchingRules.Order.PRIORITIES) {
            throw new UsageException("--hold goes with --dispatching priorities only (the dispatching is "
                    + rules.name() + ")");
        }
        double s;
        try {
            s = Double.parseDouble(hold.trim());
        } catch (NumberFormatException e) {
            throw new UsageException("--hold must be a number of seconds, was '" + Arguments.abbreviated(hold) + "'");
        }
        if (!(s >= 0.0) || Double.isInfinite(s)) {
            throw new UsageException(String.format(Locale.ROOT, "--hold must be a finite number of seconds >= 0, was %s",
                    s));
        }
        return rules.withHoldS(s);
    }

    /** A progress line on stderr for runs that take a while, at most every two seconds. */
    private static IntConsumer progress(PrintStream err, int total, long t0) {
        boolean console = System.console() != null;
        long[] lastPrinted = {t0};
        return done -> {
            synchronized (lastPrinted) {
                long now = System.nanoTime();
                double elapsed = (now - t0) / 1e9;
                if (elapsed < PROGRESS_AFTER_S || (now - lastPrinted[0]) / 1e9 < PROGRESS_AFTER_S && done < total) {
                    return;
                }
                lastPrinted[0] = now;
                double left = elapsed / done * (total - done);
                String line = String.format(Locale.ROOT, "simulate: %d of %d replications done, %.0f s, about %.0f s left",
                        done, total, elapsed, left);
                if (console) {
                    err.print("\r" + line + (done == total ? "\n" : ""));
                } else {
                    err.println(line);
                }
                err.flush();
            }
        };
    }

    private static long integer(Arguments args, String option, long min, long max, long dflt) {
        String v = args.optional(option);
        if (v == null) {
            return dflt;
        }
        long n;
        try {
            n = Long.parseLong(v.trim());
        } catch (NumberFormatException e) {
            throw new UsageException(option + " must be a whole number, was '" + Arguments.abbreviated(v) + "'");
        }
        if (n < min || n > max) {
            throw new UsageException(String.format(Locale.ROOT, "%s must be between %d and %d, was %d", option, min, max, n));
        }
        return n;
    }

}
