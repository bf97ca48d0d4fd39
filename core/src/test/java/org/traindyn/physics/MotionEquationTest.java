package org.traindyn.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.FORCE_ROUNDING_N;

import org.junit.jupiter.api.Test;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.testing.TestTrains;

/** The force balance {@code m·ρ·dv/dt = F − B − O} (paper eq. 16) on gradients and in each mode. */
class MotionEquationTest {

    private static final double G = PhysicalConstants.STANDARD_GRAVITY;
    private static final DavisResistance DAVIS = new DavisResistance(2_000.0, 50.0, 5.0);

    @Test
    void gradientAddsItsPermilleOfTheWeightToTheResistance() {
        TrainModel train = TestTrains.constantEffort(100_000.0, DAVIS, 0.5);
        MotionEquation eq = new MotionEquation(train,
                TrackProfile.builder().gradient(0, 10_000, 10).build().resistance(MassModel.POINT_MASS, 200.0));
        // 10 N/kN of the weight m·g, plus Davis A + B·v + C·v² at 10 m/s.
        double expected = 10.0 * TestTrains.MASS_KG * G / 1000.0 + 2_000.0 + 500.0 + 500.0;
        assertEquals(expected, eq.resistanceN(5_000, 10.0), FORCE_ROUNDING_N);
        assertEquals((100_000.0 - expected) / TestTrains.EQUIVALENT_MASS_KG,
                eq.acceleration(DrivingMode.ACCELERATING, 5_000, 10.0), EXACT);
    }

    @Test
    void coastingDownhillSteeperThanTheResistanceSpeedsUp() {
        TrainModel train = TestTrains.constantEffort(100_000.0, DAVIS, 0.5);
        MotionEquation eq = new MotionEquation(train,
                TrackProfile.builder().gradient(0, 100_000, -10).build().resistance(MassModel.POINT_MASS, 200.0));
        // −10 ‰ pulls with 10/1000·m·g = 39.2 kN; Davis at 10 m/s resists with 3 kN.
        double expected = (10.0 * TestTrains.MASS_KG * G / 1000.0 - 3_000.0) / TestTrains.EQUIVALENT_MASS_KG;
        assertEquals(expected, eq.acceleration(DrivingMode.COASTING, 1_000, 10.0), EXACT);
        assertEquals(0.0, eq.tractionN(DrivingMode.COASTING, 1_000, 10.0), 0.0);

        MotionPropagator propagator = new MotionPropagator(new RungeKutta4Integrator());
        double[] y = {1_000.0, 10.0, 0.0};
        double previous = y[MotionIntegrator.SPEED];
        for (int i = 0; i < 60; i++) {
            propagator.advance(eq, DrivingMode.COASTING, y, 1.0);
            assertTrue(y[MotionIntegrator.SPEED] > previous, "speed rises at step " + i);
            previous = y[MotionIntegrator.SPEED];
        }
        assertTrue(previous > 14.0, "after 60 s at about 0.08 m/s² the train is well above 10 m/s: " + previous);
        assertEquals(0.0, y[MotionIntegrator.WORK], 0.0, "no traction work while coasting");
    }

    @Test
    void coastingOnTheLevelSlowsDown() {
        MotionEquation eq = TestTrains.onLevelTrack(TestTrains.constantEffort(100_000.0, DAVIS, 0.5));
        assertEquals(-3_000.0 / TestTrains.EQUIVALENT_MASS_KG, eq.acceleration(DrivingMode.COASTING, 0, 10.0), 1e-15);
    }

    @Test
    void constantDecelerationBrakingIgnoresTheGradient() {
        TrainModel train = TestTrains.constantEffort(100_000.0, DAVIS, 0.5);
        MotionEquation eq = new MotionEquation(train,
                TrackProfile.builder().gradient(0, 1000, -20).build().resistance(MassModel.POINT_MASS, 200.0));
        assertEquals(-0.5, eq.acceleration(DrivingMode.BRAKING, 500, 20.0), 0.0);
        assertEquals(0.0, eq.acceleration(DrivingMode.STOPPED, 500, 0.0), 0.0);
    }
}
