package org.traindyn.driving;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.LIMIT_MPS;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.integration.DormandPrinceIntegrator;
import org.traindyn.physics.integration.PaperEulerIntegrator;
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
 * The driver brakes in time for a lower limit ahead: its braking point is found and not passed, whatever the step,
 * the mass model and the integrator, and a train on the point is not stood short of it. Every run also keeps all of
 * {@link RunInvariants} (limits inside steps included).
 */
class BrakingPointTest {

    private static final RunningTimeCalculator CALC = RunningTimeCalculator.withDefaults();

    /** A 2 m restriction to 95 km/h at 1879 m after a fall of −36.2 ‰, as the review of the calculation gave it. */
    private static Route brakingPointRoute() {
        return Route.builder("braking point before a restriction")
                .section(0, 708, Speed.ofKmh(105), 18.7)
                .section(708, 1800, Speed.ofKmh(180), -36.2)
                .section(1800, 1879, Speed.ofKmh(175), 27.1)
                .section(1879, 1881, Speed.ofKmh(95), 0)
                .section(1881, 3240, Speed.ofKmh(145), 0)
                .build();
    }

    /** The highest speed of the trajectory with the head in [fromM, toM], m/s. */
    private static double maxSpeedBetween(Trajectory tr, double fromM, double toM) {
        double max = 0.0;
        for (int i = 0; i < tr.size(); i++) {
            if (tr.positionM(i) >= fromM && tr.positionM(i) <= toM) {
                max = Math.max(max, tr.speedMps(i));
            }
        }
        return max;
    }

    /**
     * Found in review of the running-time calculation (fixed in 6b38c11): 26.767 m/s at 1879.0 m where the limit is
     * 26.389 m/s (95 km/h), on default settings; with the strip at 60 s steps 27.403 m/s (the crossing Brent's
     * method had located beyond the step's earlier end was kept). The limit must hold there and over the whole 2 m
     * restriction plus the train's length (rear clearing), to 1e-6 m/s.
     */
    @Test
    void theBrakingPointBeforeTheRestrictionAt1879mIsNotMissed() {
        TrainCharacteristics train = TestTrains.brakingPointUnit();
        Route route = brakingPointRoute();
        double limit = 95 / 3.6;
        for (MassModel model : MassModel.values()) {
            for (double step : new double[] {2, 0.5, 5, 10, 60}) {
                RunningTimeCalculator calc = CALC.withMassModel(model).withStepS(step);
                RunningTimeResult r = calc.calculate(train, route);
                double v = maxSpeedBetween(r.trajectory(), 1879, 1881 + train.lengthM());
                assertTrue(v <= limit + LIMIT_MPS, model + ", step " + step + " s: " + v + " m/s in the restriction");
                RunInvariants.assertHolds(train, route, calc, "rk4", r);
            }
        }
        RunningTimeResult r = CALC.calculate(train, route);
        // The train comes down the fall at full power and brakes onto the restriction: at 1879 m it is at the
        // limit to LIMIT_MPS (not below it by more than the braking curve's accuracy).
        assertEquals(limit, maxSpeedBetween(r.trajectory(), 1879, 1879), LIMIT_MPS);
    }

    /** The same case with the paper's Euler and with Dormand-Prince keeps every invariant too. */
    @Test
    void otherIntegratorsMeetTheBrakingPointToo() {
        TrainCharacteristics train = TestTrains.brakingPointUnit();
        Route route = brakingPointRoute();
        RunningTimeCalculator euler = CALC.withIntegrator(PaperEulerIntegrator::new);
        RunningTimeCalculator dp = CALC.withIntegrator(DormandPrinceIntegrator::new);
        RunInvariants.assertHolds(train, route, euler, "euler", euler.calculate(train, route));
        RunInvariants.assertHolds(train, route, dp, "dp", dp.calculate(train, route));
    }

    /**
     * Found by a long run of the random suite (fixed in 2fc5a16): at 3006.9 km a braking point
     * located to the resolution of positions left a train 5.9e-5 m before a stop, 2.3e-8 m/s short of its curve,
     * for 1117 steps of no distance (seed 29482). The driver reads the braking envelope a rounding of positions
     * ahead too.
     */
    @Test
    void aBrakingPointLocatedToTheResolutionOfPositionsIsNotStoodShortOf(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }
}
