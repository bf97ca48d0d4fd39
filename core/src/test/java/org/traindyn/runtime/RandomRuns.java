package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.atomic.AtomicLong;
import org.traindyn.testing.RegressionSeeds;

/**
 * The random-scenario suite of the running-time calculation: each seed's case ({@link RandomScenario}) is
 * computed twice, once with its trajectory, whose invariants are checked ({@link RunInvariants}), and once
 * without, which must give the same result to the last bit. {@link RandomRunsTest} runs a few hundred seeds
 * in {@code mvn test}; the long run is this class's {@link #main}, started by {@code tools/random-runs.sh}.
 */
public final class RandomRuns {

    /**
     * A calculation that takes longer than this has unbounded work, s: the case's drawing and its first
     * calculation (with its trajectory) are timed, not the checks. The slowest case in range found so far (seed
     * 8609: a 10 km train creeping at 0.033 m/s for 168 km, 12 days of running time, where the speed's time
     * constant is 0.106 s: 4.9 million steps of the paper's Euler) takes 5 to 10 s, as the machine is loaded; the
     * calculation's cap of pieces per leg (FastestRun, 2·10^7) is four times its steps. It is outside the seeds of
     * {@code mvn test} and not a kept case (11 s): the long run ({@code tools/random-runs.sh}) meets it.
     */
    static final double SLOW_CASE_S = 30.0;

    /** This suite's name in the seeds file of the kept regression cases. */
    static final String SUITE = "runtime.RandomRunsTest";

    /** The long run prints its progress this often, ns (a minute). */
    private static final long PROGRESS_NANOS = 60_000_000_000L;

    private RandomRuns() {
    }

    /** What one case gave. */
    public static final class Report {
        /** The case's seed. */
        public final long seed;
        /** "ok", "refused REASON" (a {@link RunningTimeException}) or "error" (any other exception). */
        public final String outcome;
        /** Integrator, mass model and step. */
        public final String settings;
        /** What broke, one line each ({@link RunInvariants}, determinism, a slow case). */
        public final List<String> violations;
        /** Wall-clock time of the case, its drawing and both calculations, s. */
        public final double seconds;
        /** Samples of its trajectory. */
        public final int samples;
        /** {@link RunInvariants#worstShareOfTolerance}. */
        final double worstShareOfTolerance;
        /** {@link RunInvariants#worstPositionM}: RK4 and Dormand-Prince steps only. */
        final double worstPositionM;
        final double worstSpeedMps;

        Report(long seed, String outcome, String settings, List<String> violations, double seconds, int samples,
               double worstShareOfTolerance, double worstPositionM, double worstSpeedMps) {
            this.seed = seed;
            this.settings = settings;
            this.outcome = outcome;
            this.violations = violations;
            this.seconds = seconds;
            this.samples = samples;
            this.worstShareOfTolerance = worstShareOfTolerance;
            this.worstPositionM = worstPositionM;
            this.worstSpeedMps = worstSpeedMps;
        }
    }

    /**
     * Runs one seed's case.
     *
     * @param seed the seed
     * @return what it gave
     */
    public static Report runCase(long seed) {
        long start = System.nanoTime();
        RandomScenario sc;
        try {
            sc = RandomScenario.generate(seed);
        } catch (IllegalArgumentException e) {
            List<String> v = new ArrayList<>();
            v.add("the generator drew an invalid case: " + e.getMessage());
            return new Report(seed, "generator", "", v, 0.0, 0, 0, 0, 0);
        }
        return runCase(sc, start);
    }

    /**
     * Runs a kept regression case of this suite ({@link RegressionSeeds}) and asserts what the seeds file says of it:
     * no violation, and the outcome it expects, if it expects one.
     *
     * @param kept the case, whose suite must be this one
     * @return what it gave, for the covering test's own checks
     */
    public static Report assertKept(RegressionSeeds.Seed kept) {
        assertEquals(SUITE, kept.suite, kept.toString());
        Report r = runCase(kept.seed);
        assertTrue(r.violations.isEmpty(), kept + ": " + String.join("\n", r.violations));
        if (kept.expectsAnOutcome()) {
            assertEquals(kept.expects, r.outcome, kept.toString());
        }
        return r;
    }

    static Report runCase(RandomScenario sc, long startNanos) {
        List<String> violations = new ArrayList<>();
        RunningTimeCalculator calc = sc.calculator();
        String outcome;
        int samples = 0;
        RunInvariants inv = new RunInvariants(sc.train, sc.route, sc.massModel, sc.integrator, sc.stepS);
        double calcSeconds = Double.NaN;
        try {
            RunningTimeResult first;
            try {
                first = calc.calculate(sc.train, sc.route);
            } finally {
                calcSeconds = (System.nanoTime() - startNanos) * 1e-9;
            }
            RunningTimeResult second = calc.withTrajectory(false).calculate(sc.train, sc.route);
            inv.check(first);
            violations.addAll(inv.violations());
            String diff = RunInvariants.sameResult(first, second, false);
            if (diff != null) {
                violations.add(diff);
            }
            samples = first.trajectory().size();
            outcome = "ok";
        } catch (RunningTimeException e) {
            outcome = "refused " + e.reason();
            inv.checkRefusal(e);
            violations.addAll(inv.violations());
            String again = refusal(calc.withTrajectory(false), sc);
            if (!e.getMessage().equals(again)) {
                violations.add("not deterministic: refused with '" + e.getMessage() + "', then '" + again + "'");
            }
        } catch (RuntimeException | StackOverflowError e) {
            outcome = "error";
            StackTraceElement[] st = e.getStackTrace();
            violations.add(e + (st.length > 0 ? " at " + st[0] : ""));
        }
        double seconds = (System.nanoTime() - startNanos) * 1e-9;
        if (calcSeconds > SLOW_CASE_S) {
            violations.add(String.format(Locale.ROOT, "took %.1f s", calcSeconds));
        }
        String settings = sc.integrator + " " + sc.massModel + " " + sc.stepS + " s";
        return new Report(sc.seed, outcome, settings, violations, seconds, samples,
                inv.worstShareOfTolerance, inv.worstPositionM, inv.worstSpeedMps);
    }

    private static String refusal(RunningTimeCalculator calc, RandomScenario sc) {
        try {
            calc.calculate(sc.train, sc.route);
            return "no refusal";
        } catch (RunningTimeException e) {
            return e.getMessage();
        }
    }

    /**
     * Runs many cases and prints what they gave.
     *
     * @param args number of cases (default 1,000,000), first seed (default 1), threads (default all processors),
     *             a time budget in minutes after which no case is begun (default none); progress every minute, the
     *             summary at the end, exit status 1 if any case had a violation
     * @throws InterruptedException if interrupted while waiting for the threads
     */
    public static void main(String[] args) throws InterruptedException {
        long cases = args.length > 0 ? Long.parseLong(args[0]) : 1_000_000L;
        long first = args.length > 1 ? Long.parseLong(args[1]) : 1L;
        int threads = args.length > 2 ? Integer.parseInt(args[2]) : Runtime.getRuntime().availableProcessors();
        // A time budget: no new case is begun after it, and the summary says how many were run.
        double budgetMinutes = args.length > 3 ? Double.parseDouble(args[3]) : Double.POSITIVE_INFINITY;
        long deadline = Double.isInfinite(budgetMinutes) ? Long.MAX_VALUE
                : System.nanoTime() + (long) (budgetMinutes * 60e9);
        AtomicLong next = new AtomicLong(first);
        long end = first + cases;
        Map<String, Long> outcomes = new TreeMap<>();
        List<Report> failures = new ArrayList<>();
        double[] worst = new double[5]; // slowest s, its seed, worst position m, worst speed m/s, share of tolerance
        long[] totals = new long[2]; // cases done, samples
        long t0 = System.nanoTime();
        long[] lastReport = {t0};
        Thread[] pool = new Thread[threads];
        for (int k = 0; k < threads; k++) {
            pool[k] = new Thread(() -> {
                for (long seed = next.getAndIncrement(); seed < end && System.nanoTime() < deadline;
                        seed = next.getAndIncrement()) {
                    Report r = runCase(seed);
                    synchronized (outcomes) {
                        outcomes.merge(r.outcome, 1L, Long::sum);
                        totals[0]++;
                        totals[1] += r.samples;
                        if (r.seconds > worst[0]) {
                            worst[0] = r.seconds;
                            worst[1] = r.seed;
                        }
                        worst[2] = Math.max(worst[2], r.worstPositionM);
                        worst[3] = Math.max(worst[3], r.worstSpeedMps);
                        worst[4] = Math.max(worst[4], r.worstShareOfTolerance);
                        if (!r.violations.isEmpty()) {
                            failures.add(r);
                            System.out.println("seed " + r.seed + " [" + r.settings + "]: " + String.join("; ", r.violations));
                        }
                        long now = System.nanoTime();
                        if (now - lastReport[0] >= PROGRESS_NANOS || totals[0] == cases) {
                            lastReport[0] = now;
                            System.out.printf(Locale.ROOT, "%d of %d cases, %d with violations, %.0f cases/s, %s%n",
                                    totals[0], cases, failures.size(), totals[0] / ((now - t0) * 1e-9), outcomes);
                        }
                    }
                }
            }, "random-runs-" + k);
            pool[k].start();
        }
        for (Thread t : pool) {
            t.join();
        }
        double seconds = (System.nanoTime() - t0) * 1e-9;
        System.out.printf(Locale.ROOT, "seeds %d..%d on %d threads: %d cases in %.1f s, %.0f cases/s (each computed"
                + " twice and checked)%s%n", first, first + totals[0] - 1, threads, totals[0], seconds, totals[0] / seconds,
                totals[0] < cases ? String.format(Locale.ROOT, "; stopped by the time budget of %s min before %d cases",
                        budgetMinutes, cases) : "");
        System.out.println("outcomes: " + outcomes);
        System.out.printf(Locale.ROOT, "samples: %.1f per case; slowest case: seed %d, %.3f s%n",
                (double) totals[1] / Math.max(1, totals[0]), (long) worst[1], worst[0]);
        System.out.printf(Locale.ROOT, "steps against one step of their own method: at most %.3g of the tolerance;"
                + " RK4 and Dormand-Prince steps against 8 RK4 sub-steps: %.3g m, %.3g m/s (the Euler scheme's"
                + " first-order error not measured)%n", worst[4], worst[2], worst[3]);
        System.out.println("cases with violations: " + failures.size());
        for (int i = 0; i < Math.min(5, failures.size()); i++) {
            System.out.println(RandomScenario.generate(failures.get(i).seed).describe());
        }
        if (!failures.isEmpty()) {
            System.exit(1);
        }
    }
}
