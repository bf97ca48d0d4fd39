package org.traindyn;

import static org.traindyn.testing.Refusals.assertRefused;

import org.junit.jupiter.api.Test;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.units.Speed;

/**
 * Vehicles and trains refuse values outside the documented ranges ({@link PhysicalRange}, README
 * "Ranges of the inputs") with an IllegalArgumentException that names the field, the value and the
 * range, and accept the bounds themselves. A route's ranges: {@code runtime.RouteRangesTest}.
 */
class InputRangesTest {

    private static Vehicle.Builder loco() {
        return Vehicle.tractionUnit("loco").massTonnes(80).lengthM(20).maxSpeed(Speed.ofKmh(140));
    }

    private static TrainCharacteristics.Builder train(Vehicle v) {
        return TrainCharacteristics.builder("t").vehicle(v)
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(new double[] {0}, new double[] {1e5}))
                .resistance(new DavisResistance(1000, 0, 0)).brakingDecelerationMps2(0.5);
    }

    @Test
    void vehicleValuesOutsideTheirRangesAreRefused() {
        assertRefused(() -> loco().massKg(1e30).build(), "vehicle 'loco' mass (kg)", "between 100 kg and 100000000 kg",
                "1.0E30");
        assertRefused(() -> loco().massKg(99).build(), "mass (kg)", "was 99.0");
        assertRefused(() -> loco().loadKg(2e8).build(), "load (kg)", "2.0E8");
        assertRefused(() -> loco().rotatingMassFactor(1e308).build(), "rotating mass factor", "between 1 and 2");
        assertRefused(() -> loco().lengthM(1e300).build(), "length (m)", "between 1 m and 10000 m");
        assertRefused(() -> loco().maxSpeed(Speed.ofKmh(1e-9)).build(), "max speed (km/h)", "between 1 km/h and 600 km/h");
        assertRefused(() -> loco().maxSpeed(Speed.ofKmh(601)).build(), "max speed (km/h)", "601");
        // the bounds themselves are in range
        loco().massKg(100).loadKg(1e8 - 100).rotatingMassFactor(2.0).lengthM(1).maxSpeed(Speed.ofKmh(600)).build();
    }

    @Test
    void trainValuesOutsideTheirRangesAreRefused() {
        Vehicle v = loco().build();
        assertRefused(() -> train(v).brakingDecelerationMps2(1e-300).build(), "train 't': braking deceleration",
                "between 0.01 m/s^2 and 5 m/s^2", "1.0E-300");
        assertRefused(() -> train(v).brakingDecelerationMps2(5.5).build(), "braking deceleration", "5.5");
        // 80 t with the traction unit's default ρ 1.09: 1000 N give 0.0115 m/s², 100 N only 0.00115 m/s²
        train(v).braking(BrakingModel.constantForce(1000)).build();
        assertRefused(() -> train(v).braking(BrakingModel.constantForce(100)).build(), "braking force 100.0 N",
                "deceleration of 0.00115 m/s^2");
        assertRefused(() -> train(v).maxSpeed(Speed.ofKmh(700)).build(), "train 't': max speed (km/h)");
        assertRefused(() -> train(v).lengthM(2e4), "train 't': length (m)");
        assertRefused(() -> train(v).rotatingMassFactor(2.1), "train 't': rotating mass factor");
        TrainCharacteristics.Builder heavy = train(v);
        for (int i = 0; i < 1001; i++) {
            heavy.vehicle(v);
        }
        assertRefused(heavy::build, "1002 vehicles, more than the 1000");
        TrainCharacteristics.Builder tooHeavy = train(loco().massKg(6e7).build()).vehicle(loco().massKg(6e7).build());
        assertRefused(tooHeavy::build, "total mass (kg)", "1.2E8");
    }

    @Test
    void tractiveEffortOutsideItsRangeOrAboveTheWeightIsRefused() {
        Vehicle v = loco().build();
        assertRefused(() -> train(v).tractiveEffort(TabulatedTractiveEffort.ofKmhNewtons(new double[] {0, 700},
                new double[] {1e5, 1e5})).build(), "tractiveEffort[1].speed (km/h)", "between 0 km/h and 600 km/h");
        assertRefused(() -> train(v).tractiveEffort(TabulatedTractiveEffort.ofKmhNewtons(new double[] {0},
                new double[] {2e7})).build(), "tractiveEffort[0].force (N)", "2.0E7");
        // 80 t weigh 784,532 N (g = 9.80665 m/s²)
        assertRefused(() -> train(v).tractiveEffort(TabulatedTractiveEffort.ofKmhNewtons(new double[] {0},
                new double[] {800_000})).build(), "the largest tractive effort, 800000.0 N, exceeds the train's weight 784532 N");
        train(v).tractiveEffort(TabulatedTractiveEffort.ofKmhNewtons(new double[] {0}, new double[] {780_000})).build();
        assertRefused(() -> train(v).tractiveEffort(speed -> 1e6).build(), "tractive effort", "exceeds the train's weight");
    }
}
