package org.traindyn.driving;

import org.traindyn.physics.motion.MotionPiece;

/**
 * Where a piece in closed form meets the braking envelope of its course, g(t) = v(t) − envelope(s(t)), given that
 * it does by the end of the piece (g ≥ 0 there, g &lt; 0 at its start). Along one piece of full power or of
 * holding the speed, g only grows: the train decelerates less than the brakes would, and the envelope falls along the
 * line; so the meeting is unique. Where every curve of the envelope is one of the same constant deceleration b it is
 * the root of the smooth {@code H(t) = s(t) + v(t)²/(2b) − reach} ({@link Course#brakingReachM}), H' = v·(1 + a/b),
 * by Newton's method in its bracket (three or four evaluations); elsewhere the Illinois method on g itself.
 */
final class ClosedFormEvents {

    /** The iteration stops after a step below this share of the time. */
    private static final double CONVERGED = 1e-14;
    private static final int MAX_ITERATIONS = 100;

    private ClosedFormEvents() {
    }

    /**
     * @param course the course, its envelope located at the piece's start
     * @param m the motion
     * @param startM where it starts, m
     * @param endS when it ends, s (g ≥ 0 there)
     * @return when it meets the envelope, s from its start: on or just past the braking point, within rounding
     */
    static double brakingPointS(Course course, MotionPiece m, double startM, double endS) {
        double reach = course.brakingReachM();
        if (!Double.isNaN(reach)) {
            return onReach(m, startM, endS, reach, course.constantDecelerationMps2());
        }
        return onEnvelope(course, m, startM, endS);
    }

    private static double onReach(MotionPiece m, double startM, double endS, double reach, double b) {
        double lo = 0.0;
        double hi = endS;
        double hLo = startM + m.initialSpeedMps() * m.initialSpeedMps() / (2.0 * b) - reach;
        if (hLo >= 0.0) {
            return 0.0;
        }
        double vHi = m.speedAtMps(hi);
        double hHi = startM + m.distanceAtM(hi) + vHi * vHi / (2.0 * b) - reach;
        double t = hHi > hLo ? hi * (-hLo / (hHi - hLo)) : 0.5 * hi;
        for (int k = 0; k < MAX_ITERATIONS; k++) {
            if (!(t > lo && t < hi)) {
                t = 0.5 * (lo + hi);
            }
            double v = m.speedAtMps(t);
            double h = startM + m.distanceAtM(t) + v * v / (2.0 * b) - reach;
            if (h == 0.0) {
                return t;
            }
            if (h > 0.0) {
                hi = t;
            } else {
                lo = t;
            }
            double rate = v * (1.0 + m.law().accelerationMps2(v) / b);
            double next = rate > 0.0 ? t - h / rate : Double.NaN;
            if (Math.abs(next - t) <= CONVERGED * t && next >= lo && next <= hi) {
                return next;
            }
            if (hi - lo <= 2.0 * Math.ulp(hi)) {
                return hi;
            }
            t = next;
        }
        return hi;
    }

    private static double onEnvelope(Course course, MotionPiece m, double startM, double endS) {
        double lo = 0.0;
        double gLo = m.initialSpeedMps() - course.envelopeAt(startM);
        if (gLo >= 0.0) {
            return 0.0;
        }
        double hi = endS;
        double gHi = m.speedAtMps(hi) - course.envelopeAt(startM + m.distanceAtM(hi));
        int side = 0;
        for (int k = 0; k < MAX_ITERATIONS && hi - lo > 2.0 * Math.ulp(hi); k++) {
            double t = gHi > gLo && Double.isFinite(gHi) ? (lo * gHi - hi * gLo) / (gHi - gLo) : 0.5 * (lo + hi);
            if (!(t > lo && t < hi)) {
                t = 0.5 * (lo + hi);
            }
            double v = m.speedAtMps(t);
            double g = v - course.envelopeAt(startM + m.distanceAtM(t));
            if (g >= 0.0) {
                hi = t;
                gHi = g;
                if (side == 1) {
                    gLo *= 0.5;
                }
                side = 1;
                if (g <= DrivingTolerances.ROUNDING_SHARE * v) {
                    break;
                }
            } else {
                lo = t;
                gLo = g;
                if (side == -1) {
                    gHi *= 0.5;
                }
                side = -1;
            }
        }
        return hi;
    }
}
