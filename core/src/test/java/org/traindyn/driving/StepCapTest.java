package org.traindyn.driving;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.LIMIT_MPS;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.traindyn.TrainCharacteristics;
import org.traindyn.runtime.RandomRuns;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunInvariants;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.Trajectory;
import org.traindyn.testing.RegressionSeeds;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

/**
 * How far one step of the driver may reach: never past a limit or the end of the route, no further than the
 * position's time constant, no further than half as far again as the next corner of the tractive effort, and a step
 * whose end contradicts the forces is taken again shorter. The seeded cases are the random suite's
 * ({@link RandomRuns}), from the seeds file ({@link RegressionSeeds}).
 */
class StepCapTest {

    private static final RunningTimeCalculator CALC = RunningTimeCalculator.withDefaults();

    /**
     * Found in review of the running-time calculation (a test since 6b38c11): "--step 5 on a 3186 m, +22.7 ‰ line
     * lets a train that starts at its limit run 32.46 m/s for the whole route (26.39 at --step 2); a stop overshoot
     * to 1739.83 m on a 1709 m route is silently snapped back". The review gave neither train; the braking-point
     * unit at 95 km/h (26.389 m/s) stands in, at every step.
     */
    @Test
    void aLongStepOnAClimbNeitherExceedsTheLimitNorOvershootsTheEnd() {
        TrainCharacteristics train = TestTrains.brakingPointUnit();
        double limit = 95 / 3.6;
        for (double lengthM : new double[] {3186, 1709}) {
            Route route = Route.builder("climb " + lengthM).section(0, lengthM, Speed.ofKmh(95), 22.7).build();
            for (double step : new double[] {2, 5, 10, 60}) {
                RunningTimeCalculator calc = CALC.withStepS(step);
                RunningTimeResult r = calc.calculate(train, route);
                assertTrue(r.maxSpeedMps() <= limit + LIMIT_MPS, lengthM + " m, step " + step + ": " + r.maxSpeedMps());
                Trajectory tr = r.trajectory();
                for (int i = 0; i < tr.size(); i++) {
                    assertTrue(tr.positionM(i) <= lengthM,
                            "step " + step + ": " + tr.positionM(i) + " m beyond the end");
                }
                assertEquals(lengthM, tr.positionM(tr.size() - 1));
                assertEquals(0.0, tr.speedMps(tr.size() - 1));
                RunInvariants.assertHolds(train, route, calc, "rk4", r);
            }
        }
    }

    /**
     * Found by the random suite's run of seeds 200,001-220,000 (fixed in c1a5582): a train at its limit slowing at
     * full power ended a 10 s step at 2.449 m/s against 1.870 (seed 213797) and a 60 s step at 1.404 against 0.278
     * (208779), its tractive effort growing steeply as the speed fell. A step under traction that ends against the
     * forces at its end is taken again shorter.
     */
    @Test
    void aStepUnderTractionWhoseEndContradictsTheForcesIsTakenAgainShorter(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the long run of seeds 1-402,084 at commit 1f0bd91 (fixed in 4b8eead and 5e2cf11): more steps
     * shortened than events explain (bounded work): 45427, 78584, 106814, 109726, 153775, 184609, 285878, 376919: a
     * train at its limit slowing at full power, a step whose stages read the tractive effort beyond its next corner
     * came back above the limit and was snapped to it, a quarter of a million times; 111499 (strip, 60 s): the same,
     * 1.5 m/s above the limit inside the step. Steps now reach at most 1.5 times as far as the corner, and (point
     * mass) a step that turns against its starting acceleration is taken again shorter (78584: a table of 200 points
     * up to 2 km/h, a train at its limit of 1 km/h, 250,000 times; 106814: back at the limit 25,000 times).
     */
    @Test
    void aStepReachesNoFurtherThanOneAndAHalfTimesTheNextCornerOfTheTractiveEffort(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the long run of seeds 1-402,084 at commit 1f0bd91 (fixed in 79a9059): a train whose brakes barely
     * held it on a fall, running onto a level, took one 40 s step from 4.2 m/s to a halt 28 m short of a
     * restriction (seed 225378, strip, 60 s). Steps are no longer than the time constant of the position,
     * 1/sqrt|da/ds|.
     */
    @Test
    void aStepIsNoLongerThanTheTimeConstantOfThePosition(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }
}
