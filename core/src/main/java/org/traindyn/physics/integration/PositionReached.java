package org.traindyn.physics.integration;

/** The head reaches a fixed position: g = s − position, its rate the speed. Immutable. */
final class PositionReached extends MotionEvent {

    private final double positionM;

    /** @param positionM the position, m, finite */
    PositionReached(double positionM) {
        super("position", true, new ReachThreshold(MotionIntegrator.POSITION, positionM));
        this.positionM = positionM;
    }

    @Override
    protected double g(double headPositionM, double speedMps) {
        return headPositionM - positionM;
    }

    @Override
    protected double dgdt(double headPositionM, double speedMps, double accelerationMps2) {
        return speedMps;
    }

    @Override
    public String toString() {
        return super.toString() + " " + positionM + " m";
    }

    @Override
    protected double positionThresholdM() {
        return positionM;
    }
}
