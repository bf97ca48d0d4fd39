package org.traindyn.physics;

import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.units.Speed;

/**
 * Trains for the physics tests, chosen so that closed-form solutions exist: a flat tractive-effort
 * table gives a constant force, and a Davis formula with a single non-zero coefficient gives a
 * constant, linear or quadratic resistance.
 */
public final class TestTrains {

    /** Mass of the test trains, kg. */
    public static final double MASS_KG = 400_000.0;
    /** Rotating-mass coefficient of the test trains. */
    public static final double RHO = 1.1;
    /** m·ρ of the test trains, kg. */
    public static final double EQUIVALENT_MASS_KG = MASS_KG * RHO;
    /** Length of the test trains, m. */
    public static final double LENGTH_M = 200.0;

    private TestTrains() {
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
