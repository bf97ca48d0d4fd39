package org.traindyn.driving;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.traindyn.runtime.RandomRuns;
import org.traindyn.testing.RegressionSeeds;

/**
 * The creep at the balancing speed under the strip: a train at full traction where its forces balance, settling far
 * faster than a step, runs one piece per step's distance (the balancing speed at five points, the time by Simpson's
 * rule on 1/v) instead of one step per time constant, next to corners of its tractive effort too. The cases are the
 * random suite's ({@link RandomRuns}), from the seeds file ({@link RegressionSeeds}).
 */
class BalancedCreepTest {

    /**
     * Found by the long run of seeds 1-402,084 at commit 1f0bd91 (fixed in 3c9f450 and a57ccb1): light vehicles
     * creeping at full traction up long climbs at 2 cm/s (seed 19510, strip, 10 s steps) and 17 cm/s (69008,
     * Euler, 2 s), their time constants 0.04 to 0.1 s: one step per time constant, 2·10^7 steps and a refusal, or
     * over 30 s (43469, of the same run and kind: 213 s, 6 s with the balanced creep). Now a balanced creep. 69008
     * creeps where its tractive effort has a corner: there it balances at some positions and not at others, and is
     * integrated as before (the creep keeps clear of corners); where the acceleration only touches zero (a least of
     * +7e-7 m/s² at 0.17 m/s) the balance is no stable one. 61253 (a later run): a fast train at its balancing speed
     * exactly at a corner, where an event had put it.
     */
    @Test
    void aCreepAtTheBalancingSpeedUnderTheStripIsOnePiecePerStepNotOnePerTimeConstant(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the long run of 10^6 cases (fixed in 513bb19): tables of 180 points up to 2 km/h with dips where the
     * effort falls by 110 kN (seeds 682134, Dormand-Prince; 997342, RK4) or 5 MN (860945, at 1.1 cm/s) to a corner
     * and rises after it. Full traction balanced 2e-6 to 5e-6 m/s below such a corner, time constants of 1.3-1.4 ms;
     * the creep kept 1e-4 of the speed clear of corners and was not taken: 2·10^7 steps and a refusal, or 34-170 s.
     * The balance is now found and checked within the segment of the table (one-sided differences inside it), and
     * the checker's search starts a 1e-7 around the speed. In 860945 the steeper side of ∂a/∂v next to the dip was
     * the other segment's, and its creep of 1 cm/s over 100 km, 10^7 s, would be 360,000 pieces of 2 s: a balanced
     * creep runs up to 64 steps' distance at a time. Each case within 15 s.
     */
    @Test
    void aBalanceJustBelowACornerOfTheTractiveEffortIsACreepToo(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            long t0 = System.nanoTime();
            RandomRuns.assertKept(kept);
            assertTrue(System.nanoTime() - t0 < 15e9, kept + " took " + (System.nanoTime() - t0) * 1e-9 + " s");
        }
    }
}
