package org.traindyn;

import org.traindyn.physics.motion.MotionChain;
import org.traindyn.physics.motion.MotionPiece;

/**
 * One closed-form piece of a train's motion: from time {@code t0} at route distance {@code s0} and
 * speed {@code v0}, constant acceleration {@code a} until the speed {@code vEnd}, then that speed
 * held; or a piece of the equation of motion in closed form ({@link MotionPiece}), or a chain of them
 * ({@link MotionChain}), run for a time, then its end speed held. Speeds are never negative, so a piece ending at
 * 0 m/s stands still from then on. Mutable only through {@link #set}, {@link #setExact} and {@link #setChain}, by the
 * one train that owns the object.
 */
final class Motion {

    double t0;
    double s0;
    double v0;
    double a;
    double vEnd;
    /** Time from t0 to reaching vEnd, s (0 if the speed is set at once). */
    double reachS;
    /** Absolute time vEnd is reached, s: compared as such so that an event scheduled there sees it reached. */
    double endS;
    /** The closed-form piece run from t0 to endS, or null for a constant acceleration or a chain. */
    private MotionPiece exact;
    /** The chain of closed-form pieces run from t0 to endS, or null. */
    private MotionChain chain;
    /** The distance the closed-form piece runs by endS, m. */
    private double exactEndM;
    /**
     * The last time asked of a closed-form piece's position and the answer: the occupancy, the releases and the
     * authority each ask where the head is at the same instant, and each answer costs an exponential or a logarithm.
     */
    private double askedS = Double.NaN;
    private double askedPositionM;
    /** The speed then, m/s: found with the position for the cost of one, and asked by the calculation. */
    private double askedSpeedMps;
    /** Scratch for the time at a place on a closed-form piece (no allocation per question). */
    private final double[] scratch = new double[2];

    Motion(double t0, double s0, double v0, double a, double vEnd) {
        set(t0, s0, v0, a, vEnd);
    }

    /**
     * Makes this piece another one (a train's commands reuse one object, so that steady state does
     * not allocate); nobody else may hold it.
     *
     * @return this
     */
    Motion set(double t0, double s0, double v0, double a, double vEnd) {
        this.exact = null;
        this.chain = null;
        this.askedS = Double.NaN;
        double target = Math.max(0.0, vEnd);
        double reach = a == 0.0 ? 0.0 : (target - v0) / a;
        this.t0 = t0;
        this.s0 = s0;
        this.vEnd = target;
        if (!(reach > 0.0)) {
            // No acceleration, or one pointing away from the set speed: the speed is set at once.
            this.v0 = target;
            this.a = 0.0;
            this.reachS = 0.0;
        } else {
            this.v0 = Math.max(0.0, v0);
            this.a = a;
            this.reachS = reach;
        }
        this.endS = t0 + reachS;
        return this;
    }

    /**
     * Makes this piece a closed-form one: the piece run for a time from t0 and s0, then its end speed held.
     *
     * @param t0 when it starts, s
     * @param s0 where the head is then, m
     * @param piece the motion from the speed then
     * @param durationS how long it is run, s, not negative
     * @return this
     */
    Motion setExact(double t0, double s0, MotionPiece piece, double durationS) {
        return setClosedForm(t0, s0, piece, null, piece.initialSpeedMps(), durationS, piece.distanceAtM(durationS),
                piece.speedAtMps(durationS));
    }

    /**
     * Makes this piece a chain of closed-form pieces from t0 and s0, run to its end, then its end speed held.
     *
     * @param t0 when it starts, s
     * @param s0 where the head is then, m
     * @param motion the chain from the speed then
     * @return this
     */
    Motion setChain(double t0, double s0, MotionChain motion) {
        return setClosedForm(t0, s0, null, motion, motion.initialSpeedMps(), motion.durationS(), motion.lengthM(),
                motion.endSpeedMps());
    }

    /** A closed-form piece or chain (the other null) run for a time from t0 and s0 to its end, then its end speed. */
    private Motion setClosedForm(double t0, double s0, MotionPiece piece, MotionChain motion, double v0,
                                 double durationS, double endM, double endSpeedMps) {
        this.t0 = t0;
        this.s0 = s0;
        this.exact = piece;
        this.chain = motion;
        this.askedS = Double.NaN;
        this.v0 = v0;
        this.a = Double.NaN;
        this.reachS = durationS;
        this.endS = t0 + durationS;
        this.exactEndM = endM;
        this.vEnd = endSpeedMps;
        return this;
    }

    /**
     * Whether the speed never falls between two times (each closed-form part's acceleration keeps one sign or crosses
     * zero once, so it is read at the ends of the stretch of each).
     *
     * @param t1 a model time, s
     * @param t2 a later one, s
     * @return true if the acceleration is at least zero throughout
     */
    boolean speedsUpOrHoldsBetween(double t1, double t2) {
        if (t1 >= endS) {
            return true;
        }
        double from = Math.max(0.0, t1 - t0);
        if (chain != null) {
            return chain.speedsUpOrHoldsBetween(from, t2 - t0);
        }
        if (exact != null) {
            double to = Math.min(reachS, t2 - t0);
            return exact.accelerationAtMps2(from) >= 0.0 && exact.accelerationAtMps2(Math.max(from, to)) >= 0.0;
        }
        return a >= 0.0;
    }

    /**
     * The speed the motion holds from a time on, for ever, if it only cruises from then (a constant-speed piece, or
     * its end speed held).
     *
     * @param t a model time, s
     * @return the speed, m/s; NaN if the motion changes its speed after that time, or may
     */
    double cruiseSpeedFrom(double t) {
        if (t >= endS) {
            return vEnd;
        }
        if (chain != null) {
            return Double.NaN;
        }
        if (exact != null) {
            return exact.accelerationAtMps2(Math.max(0.0, t - t0)) == 0.0
                    && exact.accelerationAtMps2(reachS) == 0.0 && exact.speedAtMps(Math.max(0.0, t - t0)) == vEnd
                    ? vEnd : Double.NaN;
        }
        return a == 0.0 ? vEnd : Double.NaN;
    }

    static Motion standing(double t, double s) {
        return new Motion(t, s, 0.0, 0.0, 0.0);
    }

    double positionAt(double t) {
        double dt = t - t0;
        if (exact != null || chain != null) {
            if (t == askedS) {
                return askedPositionM;
            }
            double s;
            if (t >= endS) {
                s = s0 + exactEndM + vEnd * (dt - reachS);
                scratch[0] = vEnd;
            } else {
                s = s0 + (exact != null ? exact.distanceAtM(Math.max(0.0, dt), scratch)
                        : chain.distanceAtM(Math.max(0.0, dt), scratch));
            }
            askedS = t;
            askedPositionM = s;
            askedSpeedMps = scratch[0];
            return s;
        }
        if (t < endS) {
            return s0 + v0 * dt + 0.5 * a * dt * dt;
        }
        return s0 + v0 * reachS + 0.5 * a * reachS * reachS + vEnd * (dt - reachS);
    }

    double speedAt(double t) {
        if (t == askedS) {
            return askedSpeedMps;
        }
        if (exact != null) {
            return t >= endS ? vEnd : exact.speedAtMps(Math.max(0.0, t - t0));
        }
        if (chain != null) {
            return t >= endS ? vEnd : chain.speedAtMps(Math.max(0.0, t - t0));
        }
        return t >= endS ? vEnd : Math.max(0.0, v0 + a * (t - t0));
    }

    double accelerationAt(double t) {
        if (exact != null) {
            return t < endS ? exact.accelerationAtMps2(Math.max(0.0, t - t0)) : 0.0;
        }
        if (chain != null) {
            return t < endS ? chain.accelerationAtMps2(Math.max(0.0, t - t0)) : 0.0;
        }
        return t < endS ? a : 0.0;
    }

    /** @return the same motion on a route whose distances are shifted by {@code -shiftM} */
    Motion shifted(double shiftM) {
        if (exact != null) {
            return new Motion(t0, s0, v0, 0.0, v0).setExact(t0, s0 - shiftM, exact, reachS);
        }
        if (chain != null) {
            return new Motion(t0, s0, v0, 0.0, v0).setChain(t0, s0 - shiftM, chain);
        }
        return new Motion(t0, s0 - shiftM, v0, a, vEnd);
    }

    /** @return true if the piece follows the equation of motion in closed form (not a constant acceleration) */
    boolean isExact() {
        return exact != null || chain != null;
    }

    /**
     * The time at which the head reaches a route distance.
     *
     * @param s route distance, m
     * @return absolute time, s, or +∞ if never
     */
    double timeAtPosition(double s) {
        double ds = s - s0;
        if (ds <= 0.0) {
            return t0;
        }
        if (exact != null || chain != null) {
            if (ds <= exactEndM) {
                return t0 + Math.min(reachS, exact != null ? exact.timeToDistanceS(ds, scratch)
                        : chain.timeToDistanceS(ds, scratch));
            }
            return vEnd > 0.0 ? t0 + reachS + (ds - exactEndM) / vEnd : Double.POSITIVE_INFINITY;
        }
        double sReach = v0 * reachS + 0.5 * a * reachS * reachS;
        if (ds <= sReach) {
            // v0·τ + a·τ²/2 = ds; the stable root form avoids cancellation when a is small.
            double disc = Math.max(0.0, v0 * v0 + 2.0 * a * ds);
            return t0 + 2.0 * ds / (v0 + Math.sqrt(disc));
        }
        return vEnd > 0.0 ? t0 + reachS + (ds - sReach) / vEnd : Double.POSITIVE_INFINITY;
    }
}
