package org.traindyn.blocks;

import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.units.Speed;

/** Trains for the block tests. */
final class TestTrains {

    private TestTrains() {
    }

    /** OSRD's standard train (DESIGN.md §8), 400 m. */
    static TrainCharacteristics standard() {
        return of("standard", 850_000, 450_000, 0.5, 400);
    }

    static TrainCharacteristics of(String name, double massKg, double startForceN, double brakingMps2, double lengthM) {
        double vmax = 83.33333333333333;
        return TrainCharacteristics.builder(name)
                .vehicle(Vehicle.tractionUnit(name).massKg(massKg).rotatingMassFactor(1.05).lengthM(lengthM)
                        .maxSpeed(Speed.ofMps(vmax)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(new double[] {0, vmax},
                        new double[] {startForceN, startForceN * 0.4}))
                .resistance(new DavisResistance(5525.0 * massKg / 850_000, 244.8, 13.2192))
                .brakingDecelerationMps2(brakingMps2)
                .build();
    }
}
