package org.traindyn.driving;

import org.traindyn.physics.integration.MotionEvent;

/**
 * The head reaches the next breakpoint of the course ahead (a change of gradient, of limit, a point of interest):
 * g = s − breakpoint, its rate the speed. Steps end there so that each begins where the forces are smooth.
 *
 * <p>The breakpoint is the one ahead of where the piece begins, so it changes from piece to piece: the driver
 * re-arms the detector with it ({@link #rearm}) at the start of every drive, before any step.
 */
final class BreakpointDetector extends MotionEvent {

    private double breakpointM = Double.NaN;

    /** @param handler what happens when the head gets there */
    BreakpointDetector(MotionEvent.Handler handler) {
        super("breakpoint", true, handler);
    }

    /** @param nextBreakpointM the breakpoint this piece runs to, m (+∞ if none is ahead) */
    void rearm(double nextBreakpointM) {
        this.breakpointM = nextBreakpointM;
    }

    /** @return the breakpoint watched, m */
    double breakpointM() {
        return breakpointM;
    }

    @Override
    protected double g(double positionM, double speedMps) {
        return positionM - breakpointM;
    }

    @Override
    protected double dgdt(double positionM, double speedMps, double accelerationMps2) {
        return speedMps;
    }

    @Override
    protected double positionThresholdM() {
        return breakpointM;
    }
}
