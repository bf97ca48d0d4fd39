package org.traindyn.physics.motion;

import org.traindyn.physics.Checks;

/**
 * Events located on closed-form motion. A target speed, a table corner, a position or a segment end are a
 * piece's own {@link MotionPiece#timeToSpeedS}, {@link MotionPiece#timeToLeaveBandS} and
 * {@link MotionPiece#timeToDistanceS}; this class finds the meeting of a piece with a braking curve, where the
 * train must begin to brake: the root of {@code g(t) = x0 + s(t) + d(v(t)) − x_target}, d the curve's braking
 * distance, by Newton's method with {@code g' = v·(1 + f(v)/b(v))} (b the braking deceleration), bracketed and
 * safeguarded by bisection. g increases wherever the piece decelerates less than the brakes would, so the
 * meeting is unique.
 */
public final class MotionEvents {

    /** The iteration stops after a step below this share of the time, or below this many ulps of it. */
    private static final double CONVERGED = 1e-12;
    private static final int MAX_ITERATIONS = 100;

    private MotionEvents() {
    }

    /**
     * When a piece meets a braking curve: the first time at which the distance left to the curve's target equals
     * the braking distance from the piece's speed.
     *
     * @param piece the motion (accelerating, holding its speed, coasting)
     * @param startPositionM where the piece starts, m
     * @param curve the braking curve
     * @param horizonS the longest time to look, s, &gt; 0 and finite (the piece's end, e.g. when it leaves its
     *                 speed band or its segment)
     * @return time from the piece's start, s: 0 if the piece starts on or past the braking point, +∞ if it does
     *         not reach it within the horizon
     */
    public static double brakingPointTimeS(MotionPiece piece, double startPositionM, ClosedFormBrakingCurve curve,
            double horizonS) {
        return brakingPointTimeS(piece, startPositionM, curve, horizonS, null);
    }

    /** As {@link #brakingPointTimeS}; if {@code iterations} is not null, its element 0 receives the evaluations of g. */
    static double brakingPointTimeS(MotionPiece piece, double startPositionM, ClosedFormBrakingCurve curve,
            double horizonS, int[] iterations) {
        Checks.notNull("piece", piece);
        Checks.notNull("braking curve", curve);
        Checks.finite("start position (m)", startPositionM);
        Checks.positive("horizon (s)", horizonS);
        double left = curve.targetPositionM() - startPositionM;
        double gLo = curve.distanceToTargetM(piece.initialSpeedMps()) - left;
        int count = 1;
        double result;
        if (gLo >= 0.0) {
            result = 0.0;
        } else {
            double lo = 0.0;
            double hi = Math.min(horizonS, piece.haltTimeS());
            double gHi = gap(piece, curve, left, hi);
            count++;
            if (gHi < 0.0) {
                result = Double.POSITIVE_INFINITY;
            } else {
                // Regula falsi for the first guess, then Newton inside the bracket.
                double t = lo + (hi - lo) * (-gLo / (gHi - gLo));
                result = hi;
                while (count < MAX_ITERATIONS) {
                    if (!(t > lo && t < hi)) {
                        t = 0.5 * (lo + hi);
                    }
                    double v = piece.speedAtMps(t);
                    double g = piece.distanceAtM(t) + curve.distanceToTargetM(v) - left;
                    count++;
                    if (g == 0.0) {
                        result = t;
                        break;
                    }
                    if (g < 0.0) {
                        lo = t;
                    } else {
                        hi = t;
                    }
                    double rate = v * (1.0 + piece.law().accelerationMps2(v) / curve.decelerationMps2(v));
                    double next = t - g / rate;
                    double step = next - t;
                    if (Math.abs(step) <= CONVERGED * t && next >= lo && next <= hi) {
                        result = next;
                        break;
                    }
                    t = next;
                    if (hi - lo <= 2.0 * Math.ulp(hi)) {
                        result = hi;
                        break;
                    }
                }
            }
        }
        if (iterations != null) {
            iterations[0] = count;
        }
        return result;
    }

    /** g(t) = s(t) + d(v(t)) − (x_target − x0), m. */
    private static double gap(MotionPiece piece, ClosedFormBrakingCurve curve, double left, double timeS) {
        return piece.distanceAtM(timeS) + curve.distanceToTargetM(piece.speedAtMps(timeS)) - left;
    }
}
