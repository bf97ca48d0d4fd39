package org.traindyn.driving;

import org.traindyn.physics.integration.MotionEvent;

/**
 * The speed reaches a target, from above or below: g = v − target, its rate the acceleration. The driver watches
 * three: the limit being driven to, and the corners of the tractive-effort table on either side of the speed.
 *
 * <p>The target is the one of the mode the piece is driven in (the limit at full traction, the target speed of a
 * braking curve, the speed where the landing begins; the corners around the present speed), so it changes from piece
 * to piece: the regime that integrates re-arms the detector with it ({@link #rearm}) before the step.
 */
final class TargetSpeedDetector extends MotionEvent {

    private double targetMps = Double.NaN;

    /**
     * @param name a name for messages
     * @param handler what happens when the speed gets there
     */
    TargetSpeedDetector(String name, MotionEvent.Handler handler) {
        super(name, true, handler);
    }

    /** @param speedMps the target of the next step, m/s (+∞: never reached from below) */
    void rearm(double speedMps) {
        this.targetMps = speedMps;
    }

    /** @return the target watched, m/s */
    double targetMps() {
        return targetMps;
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
    protected double speedThresholdMps() {
        return targetMps;
    }
}
