package org.traindyn.runtime;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.traindyn.testing.RegressionSeeds;

/**
 * The random suite's checker ({@link RunInvariants}) judges what the calculation did, not the rounding of its own
 * figures: a refusal where the train is, an event's location as located, and the accuracy the calculation achieves.
 * The cases are the random suite's, from the seeds file ({@link RegressionSeeds}): each once broke the checker, not
 * the calculation.
 */
class RunInvariantsTest {

    /**
     * Found by the random suite in {@code mvn test} (a test since 6b38c11): seed 1911, a stall at chainage
     * −6067106.7 m; the check of the refusal looked 6 m on (1e-6 relative), in the next section's fall, where
     * traction would have moved the train.
     */
    @Test
    void aStallAtAHugeChainageIsJudgedWhereTheTrainIs(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the long run of seeds 1-402,084 at commit 1f0bd91 (fixed in 5e2cf11): an event's location taken for a
     * mismatch by the checker (seeds 83396, 83941, 371642, 389615). It allows an event's location (1e-10 s times the
     * acceleration), the driver's 1e-9 m/s at the limit, and Dormand-Prince's jumps twice as large.
     */
    @Test
    void anEventsLocationIsNotTakenForAMismatch(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the random suite's long runs: Dormand-Prince's own tolerance at located events (seed 102464, of seeds
     * 200,001-220,000; fixed in c1a5582), and a point of interest 1.002e-9 m short (28850; fixed in 8e16fc2: the
     * point is looked for by the calculation's own test, rounding of its sum included).
     */
    @Test
    void theCheckersToleranceAllowsWhatTheCalculationAchieves(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }
}
