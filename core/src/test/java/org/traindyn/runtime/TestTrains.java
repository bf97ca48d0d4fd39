package org.traindyn.runtime;

import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.units.Speed;

/** Trains for the running-time tests, with the source of their figures. */
public final class TestTrains {

    private TestTrains() {
    }

    /**
     * OSRD's test train {@code SimpleRollingStock.STANDARD_TRAIN} (restated in
     * shared/reference/osrd/standard_train.json): 850 t, ρ 1.05, 400 m, Davis 5525 / 244.8 / 13.2192,
     * effort 450 kN at rest falling linearly to 180 kN at 83.33 m/s, constant braking 0.5 m/s².
     *
     * @return the train
     */
    public static TrainCharacteristics osrdStandard() {
        double vmax = 83.33333333333333;
        return TrainCharacteristics.builder("OSRD standard train")
                .vehicle(Vehicle.tractionUnit("standard").massKg(850_000).rotatingMassFactor(1.05).lengthM(400)
                        .maxSpeed(Speed.ofMps(vmax)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(new double[] {0, vmax},
                        new double[] {450_000, 180_000}))
                .resistance(new DavisResistance(5525.0, 244.8, 13.2192))
                .brakingDecelerationMps2(0.5)
                .build();
    }

    /** @return the same train braking with a constant force (0.5 m/s² × its equivalent mass) instead */
    public static TrainCharacteristics osrdStandardForceBraking() {
        TrainCharacteristics t = osrdStandard();
        return t.withBraking(BrakingModel.constantForce(0.5 * t.equivalentMassKg()));
    }
}
