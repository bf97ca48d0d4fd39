package org.traindyn.driving;

import org.traindyn.physics.TrackResistance;

/**
 * The track resistance seen during one step that ends at or before a breakpoint: positions at or
 * beyond the breakpoint read the value just before it. A Runge–Kutta stage that overshoots the
 * breakpoint would otherwise sample the next gradient and cost an error of order one per
 * breakpoint, making the method first order on lines with many gradient changes.
 */
final class OneSidedTrack implements TrackResistance {

    private final TrackResistance track;
    private double limitM = Double.POSITIVE_INFINITY;

    OneSidedTrack(TrackResistance track) {
        this.track = track;
    }

    /** @param breakpointM the breakpoint the coming step ends at or before, m (+∞: no limit) */
    void limitTo(double breakpointM) {
        this.limitM = Double.isInfinite(breakpointM) ? breakpointM
                : breakpointM - Course.rounding(breakpointM);
    }

    @Override
    public double specificResistance(double headPositionM) {
        return track.specificResistance(Math.min(headPositionM, limitM));
    }

    @Override
    public void components(double headPositionM, double[] permille) {
        track.components(Math.min(headPositionM, limitM), permille);
    }

    /**
     * {@inheritDoc} Up to the breakpoint the underlying track is linear in position (constant for the point mass,
     * the strip's average while a change lies under it), and beyond it this view reads the value just before it:
     * the same value there as here means the same everywhere ahead.
     */
    @Override
    public double constantUntilM(double headPositionM) {
        if (Double.isInfinite(limitM)) {
            return track.constantUntilM(headPositionM);
        }
        return track.specificResistance(Math.min(headPositionM, limitM)) == track.specificResistance(limitM)
                ? Double.POSITIVE_INFINITY : headPositionM;
    }
}
