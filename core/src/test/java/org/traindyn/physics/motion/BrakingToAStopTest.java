package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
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
 * Braking in closed form: a constant deceleration and a constant braking force added to the resistances, each to
 * a standstill at an exact position (the braking point from the curve, the halt from the piece), against v²/(2b)
 * and against the project's RK4 with its exactly located halt.
 */
class BrakingToAStopTest {

    @Test
    void aConstantDecelerationStopsExactlyWhereItsCurveSays() {
        // 40 m/s at 0.5 m/s²: v²/(2b) = 1,600 m and 80 s; braking from 8,400 m stops at 10,000 m.
        ClosedFormBrakingCurve curve = ClosedFormBrakingCurve.constantDeceleration(10_000.0, 0.0, 0.5);
        assertEquals(8_400.0, curve.brakingPointM(40.0), 0.0);
        MotionPiece brake = MotionLaw.constantAcceleration(-0.5).from(40.0);
        assertEquals(80.0, brake.haltTimeS(), 0.0);
        assertEquals(10_000.0, curve.brakingPointM(40.0) + brake.haltDistanceM(), 0.0);
        assertEquals(Math.sqrt(2 * 0.5 * 100.0), curve.speedAtMps(9_900.0), 1e-15, "v = √(2b·d)");
        assertEquals(0.0, curve.speedAtMps(10_050.0), "past the target the curve is at rest");
        // To a lower limit: 20 m/s at 5,000 m, (40² − 20²)/(2·0.5) = 1,200 m before.
        ClosedFormBrakingCurve toLimit = ClosedFormBrakingCurve.constantDeceleration(5_000.0, 20.0, 0.5);
        assertEquals(3_800.0, toLimit.brakingPointM(40.0), 0.0);
        assertEquals(-300.0, toLimit.distanceToTargetM(10.0), 0.0, "below the target speed: a negative distance");
    }

    @Test
    void aConstantBrakingForceStopsWhereItsCurveSaysAndWhereRk4Stops() {
        TrainCharacteristics train = TrainMotionLawsTest.osrdStandardTrain(BrakingModel.constantForce(400_000.0));
        double worstCurve = 0.0;
        double worstRk4 = 0.0;
        for (double permille : new double[] {-12.0, 0.0, 8.0}) {
            MotionLaw law = TrainMotionLaws.of(train).braking(permille);
            ClosedFormBrakingCurve curve = ClosedFormBrakingCurve.of(10_000.0, 0.0, law);
            MotionEquation eq = new MotionEquation(train, TrackProfile.builder().gradient(-1e6, 1e6, permille).build()
                    .resistance(MassModel.POINT_MASS, train.lengthM()));
            MotionPropagator rk4 = new MotionPropagator(new RungeKutta4Integrator());
            for (double v0 : new double[] {5.0, 22.2, 41.7, 83.3}) {
                double start = curve.brakingPointM(v0);
                MotionPiece brake = law.from(v0);
                // The curve (the law run backwards from the stop) and the piece (run forwards) agree.
                worstCurve = Math.max(worstCurve, Math.abs(start + brake.haltDistanceM() - 10_000.0));
                assertEquals(v0, curve.speedAtMps(start), 1e-13 * v0, "the curve's speed at its braking point");
                // RK4 at 0.01 s, its halt located by the propagator.
                double[] y = {start, v0, 0.0};
                double t = 0.0;
                while (y[MotionIntegrator.SPEED] > 0.0) {
                    t += rk4.advance(eq, DrivingMode.BRAKING, y, 0.01);
                }
                worstRk4 = Math.max(worstRk4, Math.abs(y[MotionIntegrator.POSITION] - 10_000.0));
                assertEquals(brake.haltTimeS(), t, 1e-8, "halt time against RK4");
            }
        }
        System.out.printf(Locale.ROOT, "constant-force braking to a stop at 10,000 m: curve vs piece %.2g m, vs RK4"
                + " %.2g m%n", worstCurve, worstRk4);
        assertTrue(worstCurve <= 1e-11, "the curve and the piece meet at the stop to rounding: " + worstCurve);
        assertTrue(worstRk4 <= 1e-9, "RK4 stops within a nanometre: " + worstRk4);
    }

    @Test
    void aBrakingLawThatDoesNotBrakeIsRefused() {
        // A law that accelerates at the target speed (a fall steeper than the brakes can hold) has no curve.
        MotionLaw weak = MotionLaw.of(0.3, -0.001, -1e-5);
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ClosedFormBrakingCurve.of(0, 0, weak))
                .getMessage().contains("decelerate"));
    }
}
