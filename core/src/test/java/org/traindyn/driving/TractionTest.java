package org.traindyn.driving;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.MassModel;
import org.traindyn.runtime.RandomRuns;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.runtime.RunningTimeException;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.TimedPoint;
import org.traindyn.testing.RegressionSeeds;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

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

    /**
     * Issue 26, found by fuzzing the running-time calculation with stops at changes of gradient (about 1 in 10^4
     * cases): a stop a fraction of a millimetre before the end of a climb (a chainage's rounding) was refused as a
     * stall, "its full tractive effort cannot move it on", although beyond the change full effort accelerates the
     * train at 0.34 m/s². A 400 t train with 150 kN runs up a 40 permille climb on its momentum (full power there
     * leaves -0.02 m/s²), stops 0.5 mm before its end and starts again over the change
     * ({@link DrivingTolerances#START_OVER_CHANGE_M}); 5 cm before it, it stalls, as before.
     */
    @Test
    void aTrainStoppedAHairBeforeTheEndOfAClimbStartsOverTheChange() {
        TrainCharacteristics train = TestTrains.constantEffort(150e3, new DavisResistance(2000.0, 0.0, 0.0), 0.8);
        for (MassModel model : new MassModel[] {MassModel.POINT_MASS}) {
            for (double before : new double[] {5e-4, 1e-7, 1e-12}) {
                double stop = 1000.0 - before;
                RunningTimeResult r = RunningTimeCalculator.withDefaults().withMassModel(model)
                        .calculate(train, climbTo1000(stop));
                TimedPoint at = r.points().stream().filter(p -> p.name().equals("S")).findFirst().orElseThrow();
                assertEquals(stop, at.positionM(), "stopped at the stop");
                assertEquals(3000.0, r.distanceM(), 0.0);
                assertTrue(r.runningTimeS() > at.departureS(), "left the stop " + before + " m before the change");
            }
        }
        RunningTimeException e = assertThrows(RunningTimeException.class,
                () -> RunningTimeCalculator.withDefaults().calculate(train, climbTo1000(1000.0 - 0.05)));
        assertEquals(RunningTimeException.Reason.STALL, e.reason());
        assertEquals(1000.0 - 0.05, e.positionM(), 1e-9);
    }

    /** Level to 600 m, a 40 permille climb to 1,000 m, level to 3,000 m; a stop. */
    private static Route climbTo1000(double stopM) {
        return Route.builder("climb")
                .section(Route.Section.of(0.0, 600.0, Speed.ofKmh(100), 0.0))
                .section(Route.Section.of(600.0, 1000.0, Speed.ofKmh(100), 40.0))
                .section(Route.Section.of(1000.0, 3000.0, Speed.ofKmh(100), 0.0))
                .stop("S", stopM, 30.0)
                .build();
    }
}
