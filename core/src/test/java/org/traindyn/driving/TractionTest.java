package org.traindyn.driving;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.traindyn.runtime.RandomRuns;
import org.traindyn.testing.RegressionSeeds;

/**
 * Full power and holding the speed: a train that full traction starts is never stood mid-leg, a cruise into a climb
 * runs on, and a train that full power cannot bring to the crawl speed is a stall, reported at once instead of
 * crept along for ever. The cases are the random suite's ({@link RandomRuns}), from the seeds file
 * ({@link RegressionSeeds}), each checked against every invariant of the suite.
 */
class TractionTest {

    /**
     * Found by the random suite in {@code mvn test} (fixed in 373b1b4): seed 866 (the paper's Euler, strip, 1 s),
     * where full traction balanced the resistance at 8e-10 m/s; the leg ran its 10^8 steps (173 s) before being
     * refused for its work. A train creeping below 1 cm/s at full power has stalled: refused in under 2 s.
     */
    @Test
    void aTrainCreepingAtABillionthOfAMetrePerSecondIsAStallNotAnEndlessRun(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.Report r = RandomRuns.assertKept(kept);
            assertTrue(r.seconds < 2.0, kept + ": " + r.seconds + " s");
        }
    }

    /**
     * Found by the long run of seeds 1-402,084 at commit 1f0bd91 (fixed in 3c9f450): seed 393553 (strip, 60 s),
     * which full traction balanced at 0.84 mm/s below a corner of its tractive effort and accelerated again above
     * 1.3 mm/s; the crawl rule saw only the acceleration at 1 cm/s and ran 2·10^7 steps of 0.019 s. It is a stall:
     * full power does not accelerate it all the way to the crawl speed.
     */
    @Test
    void aTrainThatFullPowerDoesNotBringToTheCrawlSpeedIsAStall(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the random suite's run of seeds 200,001-220,000 (fixed in c1a5582): a cruise at 1 km/h entering a
     * climb (strip, 60 s) overshot to rest mid-leg (seed 201735). A step under traction is taken again shorter
     * while its end contradicts the forces.
     */
    @Test
    void aCruiseAtWalkingPaceIntoAClimbRunsOnToTheStop(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the random suite's long runs: a halt where full traction at rest still starts the train was refused
     * as a stall (seed 219594, of seeds 200,001-220,000; fixed in c1a5582); the corner at 0 km/h of a
     * tractive-effort table stood a train at rest mid-leg, 14.5 m from the start (26118; fixed in 8e16fc2). A step
     * under traction that ends at rest where full traction starts the train is taken again shorter.
     */
    @Test
    void aTrainThatFullTractionStartsIsNeverStoodMidLeg(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }
}
