package org.traindyn.physics.motion;

/**
 * The time at which a {@link MotionPiece} has covered a distance, where no closed form exists: Halley's
 * iteration on the closed-form s(t), F(t) = s(t) − s with F' = v and F'' = f(v) from the same evaluation,
 * started from the Taylor polynomial of s to third order, inside a bracket [lo, hi] with F(lo) &lt; 0 &lt; F(hi)
 * kept throughout (the halt, or a time doubled until the train has got that far); a step that leaves the
 * bracket is replaced by bisection. It stops after a step below 1e-9 of the time, or after a step whose error
 * left, by Halley's cubic convergence (e' ≈ K·e³, |K| ≤ a²/(4v²) + |a·f'(v)|/(6v)), is far below an ulp of the
 * time: the time is as exact as the closed form allows. The speed there comes from the last evaluation's Taylor
 * polynomial over the last step where that is exact to rounding, else from the closed form.
 */
final class TimeAtDistance {

    /** The iteration stops after a step below this share of the time. */
    private static final double CONVERGED = 1e-9;
    /** ... or when its bracket is this many ulps of the time wide. */
    private static final double TIME_ULPS = 2.0;
    private static final int MAX_ITERATIONS = 60;
    /**
     * A step is the last when 8 times its estimated error left is below this share of the time (a quarter of
     * 2^-52, below half an ulp; the factor 8 covers the estimate's neglected higher orders).
     */
    private static final double NEGLIGIBLE = 0x1p-54;

    private TimeAtDistance() {
    }

    /**
     * @param piece the motion
     * @param distanceM the distance, m, finite, not negative
     * @param iterations if not null, receives the number of evaluations of s(t) in element 0
     * @param speed if not null, receives the speed at the time found in element 0, m/s (element 1 is scratch)
     * @return the time, s (+∞ if never)
     */
    static double solve(MotionPiece piece, double distanceM, int[] iterations, double[] speed) {
        if (!(distanceM >= 0.0) || Double.isInfinite(distanceM)) {
            throw new IllegalArgumentException("distance must be a finite number >= 0 m, was " + distanceM);
        }
        if (iterations != null) {
            iterations[0] = 0;
        }
        if (distanceM == 0.0) {
            return withSpeed(speed, piece.v0, 0.0);
        }
        if (distanceM >= piece.haltDistanceM()) {
            return distanceM == piece.haltDistanceM() ? withSpeed(speed, 0.0, piece.haltTimeS())
                    : withSpeed(speed, 0.0, Double.POSITIVE_INFINITY);
        }
        double closed = piece.closedFormTimeToDistance(distanceM);
        if (!Double.isNaN(closed)) {
            return withSpeed(speed, piece.speedAtMps(closed), closed);
        }
        if (piece.limitSpeedMps() == 0.0 && !(distanceM < piece.distanceToReach(0.0))) {
            // Slowing towards a root at rest, the train runs a finite distance in infinite time.
            return withSpeed(speed, 0.0, Double.POSITIVE_INFINITY);
        }
        double lo = 0.0;
        double hi = piece.haltTimeS();
        double t = firstGuess(piece, distanceM, hi);
        double[] va = speed != null ? speed : new double[2];
        double v = Double.NaN;
        double a = Double.NaN;
        double lastStep = Double.NaN;
        int count = 0;
        while (count < MAX_ITERATIONS) {
            double step = piece.halleyStepTo(t, distanceM, va);
            v = va[0];
            a = va[1];
            count++;
            if (step == 0.0) {
                lastStep = 0.0;
                break;
            }
            // The step has the sign of −F: the train is short of the distance at t when it steps forward.
            if (step > 0.0) {
                lo = t;
            } else {
                hi = t;
            }
            double next = t + step;
            if (next >= lo && next <= hi
                    && (Math.abs(step) <= CONVERGED * t || errorLeftIsNegligible(piece, v, a, step, next))) {
                // Halley converges cubically: after a step this small, or one whose error left is far below an
                // ulp, further steps would only stir the rounding of s(t) itself.
                t = next;
                lastStep = step;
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
        if (count == MAX_ITERATIONS && Double.isInfinite(hi)) {
            return withSpeed(speed, 0.0, Double.POSITIVE_INFINITY);
        }
        if (speed != null) {
            speed[0] = Double.isNaN(lastStep) ? piece.speedAtMps(t) : speedAfter(piece, v, a, lastStep, t);
        }
        return t;
    }

    /**
     * A first guess: the root of the Taylor polynomial s = v0·t + f0·t²/2, moved by one Newton step on the
     * polynomial of third order (+ f0·f'(v0)·t³/6) where that step is small.
     */
    private static double firstGuess(MotionPiece piece, double distanceM, double haltS) {
        double v0 = piece.v0;
        double f0 = piece.f0;
        double disc = v0 * v0 + 2.0 * f0 * distanceM;
        double t = disc > 0.0 ? 2.0 * distanceM / (v0 + Math.sqrt(disc)) : 0.5 * haltS;
        if (!(t > 0.0) || t >= haltS) {
            return Double.isInfinite(haltS) ? distanceM / Math.max(v0, 1e-3) : 0.5 * haltS;
        }
        // The third derivative of s at the start is f'(v0)·f0 = 2·g0·f0; at the quadratic's root the cubic's
        // residual is its third-order term alone.
        double third = piece.g0 * f0 * t * t * t / 3.0;
        double slope = v0 + f0 * t + piece.g0 * f0 * t * t;
        double corrected = slope > 0.0 ? t - third / slope : t;
        return corrected > 0.5 * t && corrected < 1.5 * t && corrected < haltS ? corrected : t;
    }

    /** Whether a Halley step leaves an error far below an ulp of the time it leads to (see the class comment). */
    private static boolean errorLeftIsNegligible(MotionPiece piece, double v, double a, double step, double next) {
        if (!(v > 0.0)) {
            return false;
        }
        double k = a * a / (4.0 * v * v) + Math.abs(a * 2.0 * piece.law.halfSlopePerS(v)) / (6.0 * v);
        double e = Math.abs(step);
        return 8.0 * k * e * e * e <= NEGLIGIBLE * next;
    }

    /**
     * The speed after the last step from the speed and acceleration at its start: v + a·δ + a·f'(v)·δ²/2 where the
     * next term, a·(f'(v)² + 2γa)·δ³/6, is below a quarter of an ulp of the speed; else the closed form's.
     */
    private static double speedAfter(MotionPiece piece, double v, double a, double step, double t) {
        if (step == 0.0) {
            return v;
        }
        double slope = 2.0 * piece.law.halfSlopePerS(v);
        double third = Math.abs(a * (slope * slope + 2.0 * piece.law.gammaPerM() * a) * step * step * step) / 6.0;
        if (v > 0.0 && third <= 0.25 * Math.ulp(v)) {
            return Math.max(0.0, v + step * (a + 0.5 * a * slope * step));
        }
        return piece.speedAtMps(t);
    }

    /** Puts the speed into element 0 of the array, if there is one, and gives back the time. */
    private static double withSpeed(double[] speed, double speedMps, double timeS) {
        if (speed != null) {
            speed[0] = speedMps;
        }
        return timeS;
    }
}
