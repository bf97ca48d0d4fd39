package org.traindyn.physics;

/**
 * The equation of motion of a point-mass train (paper eq. 16): {@code m·ρ·dv/dt = F − B − O}, with
 * traction F, braking B and resistances O (vehicle and track), for a given driving mode.
 *
 * <p>Equivalently {@code dv/dt = g·(f − b − o_v − o_t)/(1000·ρ)} with specific forces in N/kN.
 * Instances are not thread-safe (the track view remembers the last interval); make one per train.
 */
public final class MotionEquation {

    private final TrainModel train;
    private final TrackResistance track;
    private final double massKg;
    private final double equivalentMassKg;
    private final double trackNewtonsPerPermille;
    private final TractiveEffort traction;
    private final VehicleResistance resistance;
    private final BrakingModel braking;
    private double lastTractionN;

    /**
     * @param train the train's masses and force models
     * @param track the track resistance under the train along its way
     */
    public MotionEquation(TrainModel train, TrackResistance track) {
        this.train = Checks.notNull("train", train);
        this.track = Checks.notNull("track", track);
        this.massKg = train.massKg();
        this.equivalentMassKg = train.equivalentMassKg();
        this.trackNewtonsPerPermille = massKg * PhysicalConstants.STANDARD_GRAVITY / PhysicalConstants.PERMILLE;
        this.traction = train.tractiveEffort();
        this.resistance = train.vehicleResistance();
        this.braking = train.braking();
    }

    /** @return the train */
    public TrainModel train() {
        return train;
    }

    /** @return the track resistance the train feels */
    public TrackResistance track() {
        return track;
    }

    /**
     * All resistances together (vehicle and track) at a state.
     *
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @return resisting force, N (negative where a downhill pulls the train more than it resists)
     */
    public double resistanceN(double positionM, double speedMps) {
        return resistance.forceN(speedMps) + track.specificResistance(positionM) * trackNewtonsPerPermille;
    }

    /**
     * The acceleration in a driving mode.
     *
     * @param mode what the driver does
     * @param positionM head position, m
     * @param speedMps speed, m/s, not negative
     * @return dv/dt, m/s²
     */
    public double acceleration(DrivingMode mode, double positionM, double speedMps) {
        lastTractionN = 0.0;
        switch (mode) {
            case ACCELERATING:
                lastTractionN = traction.maxForceN(speedMps);
                return (lastTractionN - resistanceN(positionM, speedMps)) / equivalentMassKg;
            case COASTING:
                return -resistanceN(positionM, speedMps) / equivalentMassKg;
            case BRAKING:
                return braking.brakingAcceleration(-resistanceN(positionM, speedMps), equivalentMassKg);
            case CRUISING:
                return cruisingAcceleration(positionM, speedMps);
            case STOPPED:
            default:
                return 0.0;
        }
    }

    /**
     * The tractive effort used by the last {@link #acceleration} call, so that integrators can
     * account for traction work without evaluating the characteristic a second time.
     *
     * @return traction force, N
     */
    public double lastTractionN() {
        return lastTractionN;
    }

    private double cruisingAcceleration(double positionM, double speedMps) {
        double r = resistanceN(positionM, speedMps);
        if (r >= 0.0) {
            double f = traction.maxForceN(speedMps);
            lastTractionN = Math.min(r, f);
            return r <= f ? 0.0 : (f - r) / equivalentMassKg;
        }
        double fullBrake = braking.brakingForceN(-r, equivalentMassKg);
        return fullBrake >= -r ? 0.0 : (-r - fullBrake) / equivalentMassKg;
    }

    /**
     * The tractive effort used in a driving mode (for the energy balance).
     *
     * @param mode what the driver does
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @return traction force, N, not negative
     */
    public double tractionN(DrivingMode mode, double positionM, double speedMps) {
        if (mode == DrivingMode.ACCELERATING) {
            return traction.maxForceN(speedMps);
        }
        if (mode == DrivingMode.CRUISING) {
            double r = resistanceN(positionM, speedMps);
            return r <= 0.0 ? 0.0 : Math.min(r, traction.maxForceN(speedMps));
        }
        return 0.0;
    }

    /**
     * The braking force used in a driving mode.
     *
     * @param mode what the driver does
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @return braking force, N, not negative
     */
    public double brakingN(DrivingMode mode, double positionM, double speedMps) {
        double r = resistanceN(positionM, speedMps);
        if (mode == DrivingMode.BRAKING) {
            return Math.max(0.0, braking.brakingForceN(-r, equivalentMassKg));
        }
        if (mode == DrivingMode.CRUISING && r < 0.0) {
            return Math.min(-r, Math.max(0.0, braking.brakingForceN(-r, equivalentMassKg)));
        }
        if (mode == DrivingMode.STOPPED) {
            return Math.max(0.0, -r);
        }
        return 0.0;
    }

    /**
     * Every force at a state, for display and logging.
     *
     * @param mode what the driver does
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @return the breakdown
     */
    public ForceBreakdown breakdown(DrivingMode mode, double positionM, double speedMps) {
        double[] parts = new double[3];
        track.components(positionM, parts);
        return new ForceBreakdown(tractionN(mode, positionM, speedMps), resistance.forceN(speedMps),
                parts[0] * trackNewtonsPerPermille, parts[1] * trackNewtonsPerPermille,
                parts[2] * trackNewtonsPerPermille, brakingN(mode, positionM, speedMps),
                acceleration(mode, positionM, speedMps));
    }
}
