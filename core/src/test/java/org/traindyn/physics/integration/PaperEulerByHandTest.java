package org.traindyn.physics.integration;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.traindyn.testing.Tolerances.EXACT;

import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.SpecificQuadraticResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TrackProfile;

/** One step of the paper's eqs. 21–22 worked out by hand, not by our own code. */
class PaperEulerByHandTest {

    @Test
    void oneStepOfEquations21And22() {
        // A 400 t train, ρ = 1.08, traction 250 kN at rest falling linearly to 150 kN at 100 km/h,
        // vehicle resistance o_v = 1.5 + 0.01·v + 0.0005·v² N/kN (v in km/h, paper eq. 10), on a 4 ‰ climb.
        TrainCharacteristics train = TrainCharacteristics.builder("by hand")
                .vehicle(Vehicle.tractionUnit("unit").massKg(400_000).rotatingMassFactor(1.08).lengthM(200)
                        .maxSpeed(org.traindyn.units.Speed.ofKmh(100)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofKmhKilonewtons(new double[] {0, 100}, new double[] {250, 150}))
                .resistance(new SpecificQuadraticResistance(400_000, 1.5, 0.01, 0.0005))
                .brakingDecelerationMps2(0.5).build();
        MotionEquation eq = new MotionEquation(train,
                TrackProfile.builder().gradient(0, 10_000, 4.0).build().resistance(MassModel.POINT_MASS, 200));
        double[] y = {100.0, 10.0, 0.0};
        new PaperEulerIntegrator().step(eq, DrivingMode.ACCELERATING, y, 1.0);
        // By hand, V0 = 10 m/s = 36 km/h, h = 1 s, g = 9.80665 m/s²:
        //   F(36 km/h) = 250 − 100·0.36 = 214 kN;  f = 1000·214000/(400000·9.80665) = 54.554817 N/kN
        //   o_v = 1.5 + 0.01·36 + 0.0005·36² = 2.508 N/kN;  o_t = s = 4 N/kN (eq. 14)
        //   φ(V0) = f − o_v − o_t = 48.046817 N/kN;  k = ρ·10³/g = 1080/9.80665 = 110.129351
        //   eq. 21: V1 = V0 + h·φ/k = 10 + 0.436276 = 10.436276 m/s
        //   eq. 22: L1 = L0 + (V0 + V1)/2·h = 100 + 10.218138 = 110.218138 m
        assertEquals(10.436276223888889, y[MotionIntegrator.SPEED], EXACT, "V1, m/s");
        assertEquals(110.218138111944445, y[MotionIntegrator.POSITION], EXACT, "L1, m");
        // Traction work over the step: F(V0) · (L1 − L0) = 214000 · 10.218138 J.
        assertEquals(214_000 * 10.218138111944445, y[MotionIntegrator.WORK], 1e-6, "work, J");
    }
}
