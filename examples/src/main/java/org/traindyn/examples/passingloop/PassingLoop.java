package org.traindyn.examples.passingloop;

import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.function.Function;
import org.traindyn.dispatch.DeadlockException;
import org.traindyn.dispatch.DispatchingRules;
import org.traindyn.cli.Arguments;
import org.traindyn.cli.UsageException;
import org.traindyn.examples.casestudy.TrainCatalog;
import org.traindyn.io.DataFormatException;
import org.traindyn.physics.PhysicalRange;

/**
 * {@code ./traindyn example passing-loop}: runs the passing-loop example, prints a table per train, the
 * crossings and the verdict, and writes the snapshots, the time–distance graph and the trajectories.
 */
public final class PassingLoop {

    /** The example's name on the command line. */
    public static final String NAME = "passing-loop";
    /** Exit code for bad input or usage, as the rest of the command line. */
    public static final int EXIT_BAD_INPUT = 2;
    /** Exit code when the run stopped on a deadlock. */
    public static final int EXIT_DEADLOCK = 1;
    private static final PhysicalRange DURATION_S = PhysicalRange.of("s", 1.0, 86_400.0);
    private static final PhysicalRange HEADWAY_S = PhysicalRange.of("s", 60.0, 7200.0);
    private static final int MAX_TRAINS = 50;

    private PassingLoop() {
    }

    /**
     * Runs the example.
     *
     * @param args options: {@code [--out DIR] [--seed N] [--duration S] [--trains N] [--headway S]
     *     [--dispatching RULES] [--help]}
     * @param out standard output (tables)
     * @param err standard error (errors)
     * @return 0 on success, 1 if the run stopped on a deadlock, 2 on bad input or usage
     */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (List.of(args).contains("--help") || List.of(args).contains("-h")) {
            usage(out);
            return 0;
        }
        LoopScenario sc;
        Path outDir;
        try {
            Arguments a = new Arguments(args, Set.of("--help"), Set.of("--out", "--seed", "--duration", "--trains",
                    "--headway", "--dispatching"));
            String dispatching = a.optional("--dispatching");
            String o = a.optional("--out");
            String seed = a.optional("--seed");
            String duration = a.optional("--duration");
            String trains = a.optional("--trains");
            String headway = a.optional("--headway");
            a.flag("--help");
            a.rejectUnused();
            outDir = o == null ? Path.of(System.getProperty("traindyn.out", "out")).resolve(NAME) : Path.of(o);
            int n = trains == null ? LoopScenario.DEFAULTS.trainsEachWay : parse("--trains", trains, Integer::parseInt);
            if (n < 1 || n > MAX_TRAINS) {
                throw new IllegalArgumentException("--trains must be between 1 and " + MAX_TRAINS + ", was " + n);
            }
            double h = headway == null ? LoopScenario.DEFAULTS.headwayS
                    : HEADWAY_S.check("--headway", parse("--headway", headway, Double::parseDouble));
            long s = seed == null ? LoopScenario.DEFAULTS.seed : parse("--seed", seed, Long::parseLong);
            sc = LoopScenario.of(s, n, h);
            if (duration != null) {
                sc = sc.withDuration(DURATION_S.check("--duration", parse("--duration", duration, Double::parseDouble)));
            }
            if (dispatching != null) {
                sc = sc.withDispatching(DispatchingRules.named(dispatching));
            }
        } catch (UsageException | IllegalArgumentException e) {
            return refuse(err, e.getMessage());
        }
        try {
            execute(sc, outDir, out);
            return 0;
        } catch (DeadlockException e) {
            err.println("traindyn example " + NAME + ": " + oneLine(e.getMessage()));
            return EXIT_DEADLOCK;
        } catch (DataFormatException | UncheckedIOException e) {
            return refuse(err, e.getMessage());
        }
    }

    private static int refuse(PrintStream err, String message) {
        err.println("traindyn example " + NAME + ": " + oneLine(message) + " (traindyn example " + NAME
                + " --help lists the options)");
        return EXIT_BAD_INPUT;
    }

    /**
     * Runs a scenario, prints its tables and writes its files.
     *
     * @param sc the scenario
     * @param outDir the output directory
     * @param out where the tables go
     * @return the run
     */
    public static PassingLoopResult execute(LoopScenario sc, Path outDir, PrintStream out) {
        PassingLoopModel model = new PassingLoopModel(sc, TrainCatalog.load());
        PassingLoopResult r = model.run();
        List<Path> files = LoopOutputs.write(outDir, model.line(), r);
        out.println("TrainDyn passing loop: 20 km single line, 800 m loop in the middle, both directions; " + sc);
        out.println();
        out.print(LoopTables.trains(r));
        out.println();
        out.print(LoopTables.crossings(r));
        out.println();
        out.print(LoopTables.verdict(r));
        out.println();
        out.println("Wrote " + files.size() + " files under " + outDir + ":");
        for (Path f : files) {
            out.println("  " + f.getFileName());
        }
        return r;
    }

    static void usage(PrintStream out) {
        out.println("usage: traindyn example " + NAME + " [--out DIR] [--seed N] [--duration S] [--trains N]"
                + " [--headway S] [--dispatching RULES]");
        out.println("  a 20 km single line with an 800 m passing loop in the middle and signals at the loop and the");
        out.println("  stations; regional and freight trains from both ends cross at the loop, kept apart by the");
        out.println("  library's route reservation alone. Prints a table per train and the crossings; writes");
        out.println("  snapshots with the signal aspects, a time-distance graph and the trajectories as CSV.");
        out.println("  --out DIR        output directory (default: out/" + NAME + ", or traindyn.out/" + NAME + ")");
        out.println("  --seed N         random seed of the departure delays (default " + LoopScenario.DEFAULTS.seed + ")");
        out.println("  --trains N       trains from each end, 1 to " + MAX_TRAINS + " (default "
                + LoopScenario.DEFAULTS.trainsEachWay + ")");
        out.println("  --headway S      time between departures from one end, 60 to 7200 s (default "
                + Math.round(LoopScenario.DEFAULTS.headwayS) + ")");
        out.println("  --duration S     simulated time, 1 to 86400 s (default: (trains - 1) x headway + "
                + Math.round(LoopScenario.RUN_OUT_S) + ")");
        out.println("  --dispatching R  first-come-first-served (default), priorities, or reservation-only (the");
        out.println("                   interlocking alone: no direction locks; trains that lock each other are reported)");
        out.println("  --help           this text");
    }

    private static <N> N parse(String option, String value, Function<String, N> parser) {
        try {
            return parser.apply(value);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(option + " expects a number, got '" + Arguments.abbreviated(value) + "'", e);
        }
    }

    private static String oneLine(String message) {
        return message == null ? "error" : message.replaceAll("\\s*\\R\\s*", " ");
    }
}
