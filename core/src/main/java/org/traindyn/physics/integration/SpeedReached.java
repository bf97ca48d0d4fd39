package org.traindyn.physics.integration;

/**
 * The speed reaches a fixed value, from above or below (the halt at 0 m/s, or a target given to the propagator):
 * g = v − target, its rate the acceleration. Immutable.
 */
final class SpeedReached extends MotionEvent {

    private final double targetMps;

    /**
     * @param name a name for messages ("halt" for {@link MotionEvent#HALT})
     * @param targetMps the speed, m/s, not negative
     */
    SpeedReached(String name, double targetMps) {
        super(name, true, new ReachThreshold(MotionIntegrator.SPEED, targetMps));
        this.targetMps = targetMps;
    }

    @Override
    protected double g(double positionM, double speedMps) {
        return speedMps - targetMps;
    }

    @Override
    protected double dgdt(double positionM, double speedMps, double accelerationMps2) {
        return accelerationMps2;
    }

    @Override
    public String toString() {
        return this == HALT ? super.toString() : super.toString() + " " + targetMps + " m/s";
    }

    @Override
    protected double speedThresholdMps() {
        return targetMps;
    }
}
