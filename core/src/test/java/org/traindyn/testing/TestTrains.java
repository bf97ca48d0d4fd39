package org.traindyn.testing;

import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.TractiveEffort;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.VehicleResistance;
import org.traindyn.units.Speed;

/**
 * The trains of the tests, each with the source of its figures: OSRD's standard train and trains shaped like it, and
 * trains chosen so that closed-form solutions exist (a flat tractive-effort table gives a constant force, a Davis
 * formula with one non-zero coefficient a constant, linear or quadratic resistance).
 */
public final class TestTrains {

    /** Mass of the closed-form test trains, kg. */
    public static final double MASS_KG = 400_000.0;
    /** Rotating-mass coefficient of the closed-form test trains. */
    public static final double RHO = 1.1;
    /** m·ρ of the closed-form test trains, kg. */
    public static final double EQUIVALENT_MASS_KG = MASS_KG * RHO;
    /** Length of the closed-form test trains, m. */
    public static final double LENGTH_M = 200.0;
    /** OSRD's standard train's maximum speed, m/s (300 km/h). */
    private static final double OSRD_MAX_SPEED_MPS = 83.33333333333333;

    private TestTrains() {
    }

    /**
     * OSRD's test train {@code SimpleRollingStock.STANDARD_TRAIN} (restated in
     * shared/reference/osrd/standard_train.json, DESIGN.md §8): 850 t, ρ 1.05, 400 m, Davis 5525 / 244.8 / 13.2192,
     * effort 450 kN at rest falling linearly to 180 kN at 83.33 m/s, constant braking 0.5 m/s².
     *
     * @return the train
     */
    public static TrainCharacteristics osrdStandard() {
        return TrainCharacteristics.builder("OSRD standard train")
                .vehicle(Vehicle.tractionUnit("standard").massKg(850_000).rotatingMassFactor(1.05).lengthM(400)
                        .maxSpeed(Speed.ofMps(OSRD_MAX_SPEED_MPS)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(new double[] {0, OSRD_MAX_SPEED_MPS},
                        new double[] {450_000, 180_000}))
                .resistance(new DavisResistance(5525.0, 244.8, 13.2192))
                .brakingDecelerationMps2(0.5)
                .build();
    }

    /** @return OSRD's standard train braking with a constant force (0.5 m/s² × its equivalent mass) instead */
    public static TrainCharacteristics osrdStandardForceBraking() {
        TrainCharacteristics t = osrdStandard();
        return t.withBraking(BrakingModel.constantForce(0.5 * t.equivalentMassKg()));
    }

    /**
     * A train shaped like OSRD's standard train: its effort falls linearly from the force at rest to 40 % of it at
     * 300 km/h, its Davis A scales with the mass (B and C as OSRD's), ρ 1.05.
     *
     * @param name its name
     * @param massKg its mass, kg
     * @param startForceN its tractive effort at rest, N
     * @param brakingMps2 its constant braking deceleration, m/s²
     * @param lengthM its length, m
     * @return the train
     */
    public static TrainCharacteristics osrdStandardLike(String name, double massKg, double startForceN,
                                                         double brakingMps2, double lengthM) {
        return TrainCharacteristics.builder(name)
                .vehicle(Vehicle.tractionUnit(name).massKg(massKg).rotatingMassFactor(1.05).lengthM(lengthM)
                        .maxSpeed(Speed.ofMps(OSRD_MAX_SPEED_MPS)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(new double[] {0, OSRD_MAX_SPEED_MPS},
                        new double[] {startForceN, startForceN * 0.4}))
                .resistance(new DavisResistance(5525.0 * massKg / 850_000, 244.8, 13.2192))
                .brakingDecelerationMps2(brakingMps2)
                .build();
    }

    /**
     * The one unit of the braking-point case found in review of the running-time calculation (figures as given
     * there; examples' {@code runtime-limits/braking-point-train.json} holds the same): 506,717 kg, 117.556 m,
     * ρ 1.06325, 155 km/h; an eleven-point tractive-effort table from 314.8 kN at rest; Davis 8583.68 N,
     * 3247.92 N·s/m, 12.2189 N·s²/m²; constant braking 1.09639 m/s².
     *
     * @return the train
     */
    public static TrainCharacteristics brakingPointUnit() {
        return TrainCharacteristics.builder("braking point unit")
                .vehicle(Vehicle.tractionUnit("unit").massKg(506_717).rotatingMassFactor(1.06325).lengthM(117.556)
                        .maxSpeed(Speed.ofKmh(155)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofKmhNewtons(
                        new double[] {0, 8.96239, 24.8851, 48.2195, 68.7717, 85.5867, 88.3671, 101.335, 115.287,
                            119.194, 129.289},
                        new double[] {314836, 314836, 195771, 101033, 70839.8, 56922.1, 55131.1, 48076.1, 42257.9,
                            40872.6, 37681.3}))
                .resistance(new DavisResistance(8583.68, 3247.92, 12.2189))
                .brakingDecelerationMps2(1.09639)
                .build();
    }

    /**
     * A 400 t, ρ 1.1, 200 m train with a constant tractive effort.
     *
     * @param tractiveEffortN the tractive effort at every speed, N
     * @param resistance the train's running resistance
     * @param brakingMps2 constant braking deceleration, m/s²
     * @return the train
     */
    public static TrainCharacteristics constantEffort(double tractiveEffortN, VehicleResistance resistance,
            double brakingMps2) {
        return train(TabulatedTractiveEffort.ofMpsNewtons(new double[] {0.0, 100.0},
                new double[] {tractiveEffortN, tractiveEffortN}), resistance, brakingMps2);
    }

    /**
     * A 400 t, ρ 1.1, 200 m train.
     *
     * @param effort its tractive-effort characteristic
     * @param resistance its running resistance
     * @param brakingMps2 constant braking deceleration, m/s²
     * @return the train
     */
    public static TrainCharacteristics train(TractiveEffort effort, VehicleResistance resistance, double brakingMps2) {
        return TrainCharacteristics.builder("test train")
                .vehicle(Vehicle.tractionUnit("loco").massKg(MASS_KG).rotatingMassFactor(RHO).lengthM(LENGTH_M)
                        .maxSpeed(Speed.ofKmh(360)).build())
                .tractiveEffort(effort)
                .resistance(resistance)
                .brakingDecelerationMps2(brakingMps2)
                .build();
    }

    /**
     * The equation of motion of a train on level, straight, open track.
     *
     * @param train the train
     * @return the equation
     */
    public static MotionEquation onLevelTrack(TrainModel train) {
        return new MotionEquation(train, TrackResistance.LEVEL);
    }
}
