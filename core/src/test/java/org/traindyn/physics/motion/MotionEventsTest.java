package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;
import org.traindyn.physics.integration.RungeKutta4Integrator;

/**
 * The braking point on closed forms: where a cruising or accelerating piece meets the braking curve of a stop,
 * found by {@link MotionEvents#brakingPointTimeS}; checked against the analytic meeting of a constant speed with
 * v² = 2b·d, against the project's RK4 run to that time and braked to a halt, and for its evaluations counted.
 */
class MotionEventsTest {

    @Test
    void aTrainHoldingItsSpeedMeetsTheCurveWhereTheDistanceLeftIsItsBrakingDistance() {
        // 30 m/s from 2,000 m, stop at 10,000 m at 0.5 m/s²: brake 900 m before, after (8,000 − 900)/30 s.
        ClosedFormBrakingCurve curve = ClosedFormBrakingCurve.constantDeceleration(10_000.0, 0.0, 0.5);
        MotionPiece cruise = MotionLaw.holding().from(30.0);
        int[] count = new int[1];
        double t = MotionEvents.brakingPointTimeS(cruise, 2_000.0, curve, 1_000.0, count);
        assertEquals(7_100.0 / 30.0, t, 1e-12);
        assertTrue(count[0] <= 4, "a linear gap is found at once: " + count[0]);
        assertEquals(0.0, MotionEvents.brakingPointTimeS(cruise, 9_500.0, curve, 1_000.0), "already past it");
        assertEquals(Double.POSITIVE_INFINITY, MotionEvents.brakingPointTimeS(cruise, 2_000.0, curve, 100.0),
                "not within the horizon");
    }

    @Test
    void anAcceleratingTrainBrakesAtTheMeetingAndStopsAtTheTargetAsRk4Says() {
        TrainCharacteristics train = TrainMotionLawsTest.osrdStandardTrain(BrakingModel.constantForce(400_000.0));
        TrainMotionLaws laws = TrainMotionLaws.of(train);
        double permille = 3.0;
        MotionEquation eq = new MotionEquation(train, TrackProfile.builder().gradient(-1e6, 1e6, permille).build()
                .resistance(MassModel.POINT_MASS, train.lengthM()));
        MotionLaw brakingLaw = laws.braking(permille);
        double worstGap = 0.0;
        double worstRk4 = 0.0;
        int worstCount = 0;
        int meetings = 0;
        for (double v0 : new double[] {0.0, 10.0, 30.0, 55.0}) {
            MotionLaw full = laws.fullPower(permille, v0);
            MotionPiece piece = full.from(v0);
            double horizon = piece.timeToLeaveBandS();
            double x0 = 1_000.0;
            // Stops placed so that the meeting falls inside this piece's segment.
            for (double share : new double[] {0.1, 0.5, 0.9}) {
                double tMeet = share * horizon;
                double vMeet = piece.speedAtMps(tMeet);
                for (boolean constant : new boolean[] {true, false}) {
                    ClosedFormBrakingCurve atZero = constant ? ClosedFormBrakingCurve.constantDeceleration(0.0, 0.0, 0.5)
                            : ClosedFormBrakingCurve.of(0.0, 0.0, brakingLaw);
                    double stop = x0 + piece.distanceAtM(tMeet) + atZero.distanceToTargetM(vMeet);
                    ClosedFormBrakingCurve placed = constant ? ClosedFormBrakingCurve.constantDeceleration(stop, 0.0, 0.5)
                            : ClosedFormBrakingCurve.of(stop, 0.0, brakingLaw);
                    int[] count = new int[1];
                    double t = MotionEvents.brakingPointTimeS(piece, x0, placed, horizon, count);
                    meetings++;
                    worstCount = Math.max(worstCount, count[0]);
                    double v = piece.speedAtMps(t);
                    worstGap = Math.max(worstGap, Math.abs(x0 + piece.distanceAtM(t) + placed.distanceToTargetM(v)
                            - stop));
                    // RK4 at 0.01 s at full power to the meeting, then braking to its halt.
                    worstRk4 = Math.max(worstRk4, Math.abs(rk4Stop(eq, constant, x0, v0, t) - stop));
                }
            }
        }
        System.out.printf(Locale.ROOT, "braking point on closed forms: %d meetings, at most %d evaluations of the"
                + " gap, gap left %.2g m, RK4's stop from there %.2g m off the target%n", meetings, worstCount,
                worstGap, worstRk4);
        assertTrue(worstGap <= 1e-9, "the distance left equals the braking distance: " + worstGap);
        assertTrue(worstRk4 <= 1e-9, "and RK4 stops at the target: " + worstRk4);
        // Five evaluations from a speed (both ends and three Newton steps); up to eleven from rest, where the gap
        // starts flat (g' = 0 at v = 0).
        assertTrue(worstCount <= 12, "evaluations: " + worstCount);
    }

    /** RK4 at full power for the time, then braking (the curve's model) to the halt: where it stops. */
    private static double rk4Stop(MotionEquation eq, boolean constantDeceleration, double x0, double v0, double t) {
        MotionPropagator rk4 = new MotionPropagator(new RungeKutta4Integrator());
        double[] y = {x0, v0, 0.0};
        double done = 0.0;
        while (done < t) {
            done += rk4.advance(eq, DrivingMode.ACCELERATING, y, Math.min(0.01, t - done));
        }
        if (constantDeceleration) {
            // The constant-deceleration curve: v²/(2b) from the state RK4 reached.
            double v = y[MotionIntegrator.SPEED];
            return y[MotionIntegrator.POSITION] + v * v / (2 * 0.5);
        }
        while (y[MotionIntegrator.SPEED] > 0.0) {
            rk4.advance(eq, DrivingMode.BRAKING, y, 0.01);
        }
        return y[MotionIntegrator.POSITION];
    }
}
