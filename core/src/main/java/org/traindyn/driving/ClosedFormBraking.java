package org.traindyn.driving;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.motion.MotionLaw;
import org.traindyn.physics.motion.MotionPiece;

/**
 * Full service braking in closed form, where the brakes have one ({@link org.traindyn.physics.motion.TrainMotionLaws#braking}:
 * a constant deceleration, or a constant force with a quadratic resistance) and the track resistance is the same along
 * each stretch: one {@link MotionPiece} per stretch to the first of the target speed, t(v); a breakpoint where more
 * than the track changes, t(s) (a change of gradient alone is run through: a constant deceleration does not feel it,
 * a braking force goes on with the next stretch's law); the halt; the time allowed. What {@link Cab#integrate} does
 * with the breakpoint and the limit-reached detectors, with the same endings, but exact and as long as the events
 * allow.
 */
final class ClosedFormBraking {

    /** Relative difference up to which a law's acceleration is the equation's: rounding of the forces. */
    private static final double AGREEMENT = 1e-9;
    /** More stretches than any line in range has. */
    private static final int MAX_PARTS = 1_000_000;

    private final Cab cab;
    /** The speed at a breakpoint, found with its time (and a scratch element). */
    private final double[] atBreakpoint = new double[2];

    /** @param drivenWith the driver's cab */
    ClosedFormBraking(Cab drivenWith) {
        this.cab = drivenWith;
    }

    /**
     * Brakes from the state.
     *
     * @param y state, advanced in place
     * @param targetMps the speed to brake to, m/s (NaN: none, +∞: never reached)
     * @param maxDurationS the longest the piece may last, s
     * @param h the integration step, s: the piece's length where nothing ends it
     * @return the time advanced, s, the piece's ending set as the integration's events would (the halt recorded in
     *         the cab); NaN where the brakes have no closed form here (then integrate)
     */
    double brake(double[] y, double targetMps, double maxDurationS, double h) {
        Course course = cab.course;
        ClosedFormLaws laws = course.closedFormLaws();
        double s = y[MotionIntegrator.POSITION];
        double v = y[MotionIntegrator.SPEED];
        if (laws == null || !laws.brakingInClosedForm() || !(v > 0.0)) {
            return Double.NaN;
        }
        boolean anyTrack = laws.brakingIndependentOfTrack();
        double nextM = anyTrack ? course.nextEventAfter(s) : cab.nextM;
        // Braking along a lower limit's curve ends at its target, wherever that lies (the end of a stretch whose limit
        // the brakes cannot hold may lie between breakpoints under the strip).
        double targetM = course.committedTo() == Course.BRAKING_FOR_LIMIT ? course.committedLimit().targetM()
                : Double.POSITIVE_INFINITY;
        if (targetM > s + Course.rounding(s) && targetM < nextM) {
            nextM = targetM;
        }
        double permille = anyTrack ? 0.0 : course.constantPermilleOver(s, nextM);
        if (Double.isNaN(permille)) {
            return Double.NaN;
        }
        MotionLaw law = laws.braking(permille);
        MotionEquation eq = course.equation();
        course.limitTrackTo(cab.nextM);
        double a;
        try {
            a = eq.acceleration(DrivingMode.BRAKING, s, v);
        } finally {
            course.limitTrackTo(Double.POSITIVE_INFINITY);
        }
        if (!(Math.abs(law.accelerationMps2(v) - a) <= AGREEMENT * Math.max(1e-3, Math.abs(a)))) {
            return Double.NaN;
        }
        Piece piece = cab.piece;
        double x = s;
        double u = v;
        double elapsed = 0.0;
        Piece.Ending end = Piece.Ending.TIME;
        boolean halt = false;
        for (int parts = 0; parts < MAX_PARTS; parts++) {
            MotionPiece m = law.from(u);
            double t = Double.POSITIVE_INFINITY;
            double uEnd = Double.NaN;
            end = Piece.Ending.TIME;
            halt = false;
            if (targetMps < u && m.initialAccelerationMps2() < 0.0) {
                t = m.timeToSpeedS(targetMps);
                uEnd = targetMps;
                end = Piece.Ending.LIMIT_REACHED;
            }
            if (m.haltTimeS() < t) {
                t = m.haltTimeS();
                uEnd = 0.0;
                halt = true;
            }
            double d = t < Double.POSITIVE_INFINITY ? m.distanceToSpeedM(uEnd) : Double.POSITIVE_INFINITY;
            double toBreakpoint = nextM - x;
            if (d >= toBreakpoint && toBreakpoint < Double.POSITIVE_INFINITY) {
                double tb = m.timeToDistanceS(toBreakpoint, atBreakpoint);
                if (tb < Double.POSITIVE_INFINITY) {
                    t = tb;
                    d = toBreakpoint;
                    uEnd = atBreakpoint[0];
                    end = Piece.Ending.BREAKPOINT;
                    halt = false;
                }
            }
            double left = maxDurationS - elapsed;
            if (t > left || t == Double.POSITIVE_INFINITY) {
                t = Math.min(left, t == Double.POSITIVE_INFINITY ? Math.max(h - elapsed, 0.0) : t);
                uEnd = m.speedAtMps(t);
                d = m.distanceAtM(t);
                end = Piece.Ending.TIME;
                halt = false;
            }
            if (t > 0.0) {
                piece.addPart(m, elapsed, x, t);
                elapsed += t;
            }
            x = end == Piece.Ending.BREAKPOINT ? nextM : x + d;
            u = uEnd;
            if (end != Piece.Ending.BREAKPOINT || anyTrack || nextM == targetM || !course.passesThrough(nextM)) {
                break;
            }
            double after = course.nextBreakpointAfter(x);
            double p = course.constantPermilleOver(x, after);
            if (Double.isNaN(p)) {
                break;
            }
            course.locate(x);
            nextM = after;
            law = laws.braking(p);
        }
        y[MotionIntegrator.POSITION] = x;
        y[MotionIntegrator.SPEED] = u;
        piece.ending = end;
        cab.haltedInClosedForm(halt);
        return elapsed;
    }
}
