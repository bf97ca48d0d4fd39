package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;

/**
 * The random-scenario suite in {@code mvn test}: the first {@value #CASES} seeds of
 * {@link RandomScenario}, each computed with its trajectory and again without, checked by
 * {@link RunInvariants}. No case may break an invariant, fail with anything but a
 * {@link RunningTimeException}, give a refusal that is not physically justified (checked by
 * {@link RunInvariants#checkRefusal}), differ between its two calculations, or take longer than
 * {@link RandomRuns#SLOW_CASE_S}. The long run is {@code tools/random-runs.sh}.
 */
class RandomRunsTest {

    /** Seeds 1 to this: 8 s on one core of the development machine, about 30 s when the other core is busy too. */
    static final int CASES = 2000;

    @Test
    void randomCasesBreakNoInvariantAndRefuseOnlyWhatIsPhysicallyImpossible() {
        runAll("RandomRunsTest", null);
    }

    /**
     * The same cases in closed form (the default calculation): the driver follows the motion's closed forms wherever
     * the forces have them, its pieces and their parts sampled at the case's step, checked against one closed-form
     * step of the same length from each sample, and no invariant may break there either.
     */
    @Test
    void theSameCasesInClosedFormBreakNoInvariantEither() {
        runAll("RandomRunsTest, closed form", "exact");
    }

    private static void runAll(String title, String integrator) {
        Map<String, Integer> outcomes = new TreeMap<>();
        List<String> failures = new ArrayList<>();
        double slowest = 0.0;
        long slowestSeed = 0;
        int mostSamples = 0;
        double worstShare = 0.0;
        double worstPositionM = 0.0;
        double worstSpeedMps = 0.0;
        long t0 = System.nanoTime();
        for (long seed = 1; seed <= CASES; seed++) {
            RandomRuns.Report r = integrator == null ? RandomRuns.runCase(seed)
                    : RandomRuns.runCase(RandomScenario.generate(seed).withIntegrator(integrator), System.nanoTime());
            outcomes.merge(r.outcome, 1, Integer::sum);
            if (!r.violations.isEmpty()) {
                failures.add("seed " + seed + " [" + r.settings + "] " + r.outcome + ": "
                        + String.join("; ", r.violations));
            }
            if (r.seconds > slowest) {
                slowest = r.seconds;
                slowestSeed = seed;
            }
            mostSamples = Math.max(mostSamples, r.samples);
            worstShare = Math.max(worstShare, r.worstShareOfTolerance);
            worstPositionM = Math.max(worstPositionM, r.worstPositionM);
            worstSpeedMps = Math.max(worstSpeedMps, r.worstSpeedMps);
        }
        double seconds = (System.nanoTime() - t0) * 1e-9;
        System.out.printf(Locale.ROOT, "%s: %d cases in %.1f s, outcomes %s, %d with violations; slowest"
                        + " seed %d (%.3f s), most samples %d, steps against their own method within %.2g of the"
                        + " tolerance, the higher-order steps against 8 RK4 sub-steps %.3g m, %.3g m/s%n", title, CASES,
                seconds, outcomes, failures.size(), slowestSeed, slowest, mostSamples, worstShare, worstPositionM,
                worstSpeedMps);
        assertTrue(failures.isEmpty(), failures.size() + " cases with violations, the first: "
                + String.join("\n", failures.subList(0, Math.min(5, failures.size()))));
        assertEquals(null, outcomes.get("error"), "cases failing with an exception other than a refusal");
        assertEquals(null, outcomes.get("generator"), "cases the generator drew out of range");
        // The suite exercises the refusals too, not only the runs that succeed.
        int ok = outcomes.getOrDefault("ok", 0);
        assertTrue(ok > CASES * 8 / 10, "only " + ok + " runs computed");
        assertTrue(outcomes.getOrDefault("refused STALL", 0) > 0, "no stall among " + CASES + " cases");
        assertTrue(outcomes.getOrDefault("refused BRAKES_TOO_WEAK", 0) > 0, "no weak brakes among " + CASES + " cases");
    }

    /**
     * Issue 26: the suite printed "largest step difference against 8 RK4 sub-steps 108 m, 5.74 m/s" while calling
     * itself clean. Neither a discontinuity nor a wrong step: seed 1505 runs the paper's Euler scheme at 60 s steps,
     * and one step from 5.6 to 34.5 m/s ends where the scheme puts it, 108 m beyond where RK4 would. The figure
     * measures the fourth- and fifth-order methods only, and the steps against their own method are reported as a
     * share of the tolerance the check allows.
     */
    @Test
    void anEulerCaseIsMeasuredAgainstItsOwnMethodNotAgainstRk4() {
        RandomRuns.Report r = RandomRuns.runCase(1505);
        assertTrue(r.settings.startsWith("euler"), r.settings);
        assertTrue(r.violations.isEmpty(), String.join("; ", r.violations));
        assertEquals(0.0, r.worstPositionM, "an Euler case measured against RK4");
        assertTrue(r.worstShareOfTolerance > 0.0 && r.worstShareOfTolerance <= 1.0, "" + r.worstShareOfTolerance);
    }

    /**
     * Runs that never finished (found in review of the running-time calculation: its own generator's seeds 1546,
     * 1618, 7135): here every case is timed and one over {@link RandomRuns#SLOW_CASE_S} is a violation; the
     * calculation itself caps its pieces per leg.
     */
    @Test
    void theSlowCaseGuardCoversRunsThatNeverFinish() {
        RandomScenario sc = RandomScenario.generate(866);
        RandomRuns.Report r = RandomRuns.runCase(sc, System.nanoTime() - (long) ((RandomRuns.SLOW_CASE_S + 1) * 1e9));
        assertTrue(r.violations.stream().anyMatch(v -> v.startsWith("took ")), r.violations.toString());
        assertTrue(RandomRuns.SLOW_CASE_S <= 30.0);
    }
}
