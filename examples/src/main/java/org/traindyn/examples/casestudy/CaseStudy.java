package org.traindyn.examples.casestudy;

import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.function.DoubleConsumer;
import org.traindyn.cli.Arguments;
import org.traindyn.cli.UsageException;
import org.traindyn.io.DataFormatException;

/**
 * {@code ./traindyn example}: runs the case study with the dynamics and again at constant rates,
 * prints the summary and the comparison, and writes snapshots, charts and trajectories.
 */
public final class CaseStudy {

    /** Exit code for bad input or usage, as the rest of the command line. */
    public static final int EXIT_BAD_INPUT = 2;
    /** Wall time after which progress is shown on stderr, ns. */
    private static final long QUIET_NS = 1_000_000_000L;

    private CaseStudy() {
    }

    /**
     * Runs the example.
     *
     * @param args options: {@code [--scenario FILE] [--out DIR] [--seed N] [--duration S] [--help]}
     * @param out standard output (tables)
     * @param err standard error (progress, errors)
     * @return 0 on success, 2 on bad input or usage
     */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (List.of(args).contains("--help") || List.of(args).contains("-h")) {
            usage(out);
            return 0;
        }
        try {
            Options o = Options.parse(args);
            if (o.help) {
                usage(out);
                return 0;
            }
            Scenario sc = o.scenarioFile == null ? Scenario.DEFAULTS : ScenarioJson.read(o.scenarioFile);
            if (o.seed != null) {
                sc = sc.withSeed(o.seed);
            }
            if (o.durationS != null) {
                sc = sc.withDuration(o.durationS);
                String cycles = ScenarioJson.cycles(sc.durationS, sc.calculationPeriodS);
                if (cycles != null) {
                    throw new IllegalArgumentException("--duration " + o.durationS + ": " + cycles);
                }
            }
            execute(sc, o.outDir, out, err);
            return 0;
        } catch (UsageException | IllegalArgumentException | DataFormatException | UncheckedIOException e) {
            err.println("traindyn example: " + oneLine(e.getMessage()) + " (traindyn example --help lists the options)");
            return EXIT_BAD_INPUT;
        }
    }

    /**
     * Runs both models of a scenario and writes everything.
     *
     * @param sc the scenario
     * @param outDir the output directory
     * @param out where the tables go
     * @param err where progress goes
     * @return the two runs, dynamics first
     */
    public static CaseStudyResult[] execute(Scenario sc, Path outDir, PrintStream out, PrintStream err) {
        TrainCatalog catalog = TrainCatalog.load();
        Progress progress = new Progress(err, sc.durationS);
        CaseStudyResult dyn = new CaseStudyModel(sc, catalog, Kinematics.DYNAMICS).run(progress.phase(0));
        CaseStudyResult constant = new CaseStudyModel(sc, catalog, Kinematics.CONSTANT_ACCELERATION)
                .run(progress.phase(1));
        progress.show(true, "writing the files");
        List<Path> files = Outputs.write(outDir, dyn, constant);
        progress.done();
        out.println("TrainDyn case study: three stations, one direction; " + sc);
        out.println();
        out.println("Trains moved by their dynamics (TrainDynamics, DynTrain):");
        out.print(Tables.summary(dyn));
        out.println();
        out.printf(Locale.ROOT, "Running times, dynamics against constant rates (AnyLogic way: acceleration %s m/s2,"
                + " deceleration %s m/s2, same cruise speeds):%n", sc.constantAccelerationMps2, sc.constantDecelerationMps2);
        out.print(Tables.comparison(dyn, constant));
        out.println();
        out.println("Wrote " + files.size() + " files under " + outDir + ":");
        for (Path f : files) {
            out.println("  " + f.getFileName());
        }
        return new CaseStudyResult[] {dyn, constant};
    }

    /**
     * Prints the case study's options and scenario fields.
     *
     * @param out where to
     */
    public static void usage(PrintStream out) {
        out.println("usage: traindyn example [case-study] [--scenario FILE] [--out DIR] [--seed N] [--duration S]");
        out.println("  runs the case study (three stations, one direction) with the dynamics and at constant");
        out.println("  rates; prints the summary and comparison tables, writes snapshots, charts and CSV.");
        out.println("  --scenario FILE  JSON scenario; its fields override the defaults (unknown fields refused)");
        out.println("  --out DIR        output directory (default: out, or the system property traindyn.out)");
        out.println("  --seed N         random seed, overrides the scenario's");
        out.println("  --duration S     simulated time in s (1 to 86400), overrides the scenario's");
        out.println("  --help           this text");
        out.println("scenario fields and defaults:");
        for (Map.Entry<String, String> e : ScenarioJson.defaults().entrySet()) {
            out.printf(Locale.ROOT, "  %-26s %s%n", e.getKey(), e.getValue());
        }
    }

    private static String oneLine(String message) {
        return message == null ? "error" : message.replaceAll("\\s*\\R\\s*", " ");
    }

    /** The command-line options. */
    private static final class Options {
        Path scenarioFile;
        /** out/, or the system property traindyn.out: lets a test run the no-argument command into a temp dir. */
        Path outDir = Path.of(System.getProperty("traindyn.out", "out"));
        Long seed;
        Double durationS;
        boolean help;

        /** Reads the options with the library's parser, as {@code traindyn runtime} does. */
        static Options parse(String[] args) {
            Arguments a = new Arguments(args, Set.of("--help", "-h"), Set.of("--scenario", "--out", "--seed", "--duration"));
            Options o = new Options();
            o.help = a.flag("--help");
            String scenario = a.optional("--scenario");
            String out = a.optional("--out");
            String seed = a.optional("--seed");
            String duration = a.optional("--duration");
            a.rejectUnused();
            o.scenarioFile = scenario == null ? null : Path.of(scenario);
            o.outDir = out == null ? o.outDir : Path.of(out);
            o.seed = seed == null ? null : parse("--seed", seed, Long::parseLong);
            o.durationS = duration == null ? null : parse("--duration", duration, Double::parseDouble);
            if (o.durationS != null && !ScenarioJson.DURATION_S.contains(o.durationS)) {
                throw new IllegalArgumentException("--duration " + ScenarioJson.DURATION_S.refusal(o.durationS, 1.0, "s"));
            }
            return o;
        }

        private static <N> N parse(String option, String value, java.util.function.Function<String, N> parser) {
            try {
                return parser.apply(value);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException(option + " expects a number, got '" + value + "'", e);
            }
        }
    }

    /** A progress line on stderr, once the work has taken over a second of wall time. */
    private static final class Progress {
        private final PrintStream err;
        private final double durationS;
        private final long startNs = System.nanoTime();
        private long lastNs;
        private boolean shown;

        Progress(PrintStream err, double durationS) {
            this.err = err;
            this.durationS = durationS;
        }

        DoubleConsumer phase(int index) {
            String name = Kinematics.values()[index].label();
            return t -> show(false, String.format(Locale.ROOT, "run %d/2 (%s): %.0f of %.0f s simulated", index + 1,
                    name, t, durationS));
        }

        /** Shows a state, at most four times a second unless {@code now} (a phase change). */
        void show(boolean now, String what) {
            long t = System.nanoTime();
            if (t - startNs > QUIET_NS && (now || t - lastNs > QUIET_NS / 4)) {
                lastNs = t;
                shown = true;
                // Padded, so that a shorter text overwrites the whole of the previous one.
                err.printf(Locale.ROOT, "\rtraindyn example: %-60s", what);
                err.flush();
            }
        }

        void done() {
            show(true, String.format(Locale.ROOT, "done in %.1f s", (System.nanoTime() - startNs) / 1e9));
            if (shown) {
                err.println();
            }
        }
    }
}
