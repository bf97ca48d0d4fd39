package org.traindyn.driving;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.traindyn.runtime.RandomRuns;
import org.traindyn.testing.RegressionSeeds;

/**
 * Landing at a stop (the last piece of its braking curve, a constant deceleration, the least the brakes give over
 * it): it keeps below every limit on it, a lower limit between the landing and the stop is braked for first, and a
 * train a rounding above the landing's line far along the line is put on it. The cases are the random suite's
 * ({@link RandomRuns}), from the seeds file ({@link RegressionSeeds}); the landing piece itself:
 * {@link BrakingCurveLandingTest}.
 */
class LandingTest {

    /**
     * Found by the long run of seeds 1-402,084 at commit 1f0bd91 (fixed in 79a9059): the last piece to a stop, at
     * the braking curve's mean deceleration, crossed a 1 cm restriction above it by up to 0.023 m/s (seeds 36848,
     * 192233, 238576). It now brakes at the least the brakes give over it, on the curve.
     */
    @Test
    void theLastPieceToAStopBrakesOnTheCurveOverARestriction(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the first long run of the new landing, seeds 1-200,000 (fixed in e4a6f86): 9592, 26876, 29686, 59770,
     * 117018, 196144: the landing (a constant deceleration, the least of the brakes) crossed the curve of a lower
     * limit between it and the stop, which brakes harder (9592: a 1 cm restriction 9 cm before a stop on a climb).
     * The train now brakes for that limit first.
     */
    @Test
    void aLowerLimitBetweenTheLandingAndTheStopIsBrakedForFirst(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the first long run of the new landing, seeds 1-200,000 (fixed in e4a6f86): 136167, 173328, 182358,
     * 189110: at thousands of kilometres a position is known to 8 ulps, a part in 10^5 of a millimetre to go, and a
     * train that far above the landing's line is put on it. 310899 (the run of 10^6, fixed in 4c3bac2): at 7,406 km
     * a braking point found by Brent's method to 1e-14 of the chainage, 2.3e-7 of the speed 8 cm before a stop,
     * rested 5.8e-8 m past it; the snap onto the landing's line allows a braking point found to Brent's relative
     * accuracy.
     */
    @Test
    void aTrainAboveTheLandingsLineThousandsOfKilometresAlongIsPutOnIt(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }
}
