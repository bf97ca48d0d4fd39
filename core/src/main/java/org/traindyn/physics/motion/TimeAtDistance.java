package org.traindyn.physics.motion;

/**
 * The time at which a {@link MotionPiece} has covered a distance, where no closed form exists: Halley's
 * iteration on the closed-form s(t), F(t) = s(t) − s with F' = v and F'' = f(v) from the same evaluation,
 * started from the Taylor polynomial s ≈ v0·t + f0·t²/2, inside a bracket [lo, hi] with F(lo) &lt; 0 &lt; F(hi)
 * kept throughout (the halt, or a time doubled until the train has got that far); a step that leaves the
 * bracket is replaced by bisection. It stops after a step below 1e-9 of the time: Halley's cubic convergence
 * leaves an error far below the rounding of s(t) itself, so the time is as exact as the closed form allows.
 */
final class TimeAtDistance {

    /** The iteration stops after a step below this share of the time. */
    private static final double CONVERGED = 1e-9;
    /** ... or when its bracket is this many ulps of the time wide. */
    private static final double TIME_ULPS = 2.0;
    private static final int MAX_ITERATIONS = 60;

    private TimeAtDistance() {
    }

    /**
     * @param piece the motion
     * @param distanceM the distance, m, finite, not negative
     * @param iterations if not null, receives the number of evaluations of s(t) in element 0
     * @return the time, s (+∞ if never)
     */
    static double solve(MotionPiece piece, double distanceM, int[] iterations) {
        if (!(distanceM >= 0.0) || Double.isInfinite(distanceM)) {
            throw new IllegalArgumentException("distance must be a finite number >= 0 m, was " + distanceM);
        }
        if (iterations != null) {
            iterations[0] = 0;
        }
        if (distanceM == 0.0) {
            return 0.0;
        }
        if (distanceM >= piece.haltDistanceM()) {
            return distanceM == piece.haltDistanceM() ? piece.haltTimeS() : Double.POSITIVE_INFINITY;
        }
        double closed = piece.closedFormTimeToDistance(distanceM);
        if (!Double.isNaN(closed)) {
            return closed;
        }
        if (piece.limitSpeedMps() == 0.0 && !(distanceM < piece.distanceToReach(0.0))) {
            // Slowing towards a root at rest, the train runs a finite distance in infinite time.
            return Double.POSITIVE_INFINITY;
        }
        // A first guess from the start's Taylor polynomial s = v0·t + f0·t²/2.
        double v0 = piece.v0;
        double disc = v0 * v0 + 2.0 * piece.f0 * distanceM;
        double lo = 0.0;
        double hi = piece.haltTimeS();
        double t = disc > 0.0 ? 2.0 * distanceM / (v0 + Math.sqrt(disc)) : 0.5 * hi;
        if (!(t > 0.0) || t >= hi) {
            t = Double.isInfinite(hi) ? distanceM / Math.max(v0, 1e-3) : 0.5 * hi;
        }
        int count = 0;
        while (count < MAX_ITERATIONS) {
            double step = piece.halleyStepTo(t, distanceM);
            count++;
            if (step == 0.0) {
                break;
            }
            // The step has the sign of −F: the train is short of the distance at t when it steps forward.
            if (step > 0.0) {
                lo = t;
            } else {
                hi = t;
            }
            double next = t + step;
            if (Math.abs(step) <= CONVERGED * t && next >= lo && next <= hi) {
                // Halley converges cubically: after a step this small the error left is far below the
                // rounding of s(t) itself, which further steps would only stir.
                t = next;
                break;
            }
            boolean inBracket = next > lo && next < hi;
            if (Double.isInfinite(hi) && !(inBracket && next < 2.0 * t)) {
                // No upper bound yet: at least double the time until the train has got that far (a root at 0
                // can stop it short of an unreachable distance, where this ends).
                next = 2.0 * t;
            } else if (!inBracket) {
                next = 0.5 * (lo + hi);
            }
            t = next;
            if (hi - lo <= TIME_ULPS * Math.ulp(lo)) {
                break;
            }
        }
        if (iterations != null) {
            iterations[0] = count;
        }
        // Still no upper bound after doubling the time at every iteration: the train never gets there.
        return count == MAX_ITERATIONS && Double.isInfinite(hi) ? Double.POSITIVE_INFINITY : t;
    }
}
