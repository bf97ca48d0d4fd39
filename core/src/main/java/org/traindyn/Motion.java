package org.traindyn;

/**
 * One closed-form piece of a train's motion: from time {@code t0} at route distance {@code s0} and
 * speed {@code v0}, constant acceleration {@code a} until the speed {@code vEnd}, then that speed
 * held. Speeds are never negative, so a piece ending at 0 m/s stands still from then on. Mutable only
 * through {@link #set}, by the one train that owns the object.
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

    static Motion standing(double t, double s) {
        return new Motion(t, s, 0.0, 0.0, 0.0);
    }

    double positionAt(double t) {
        double dt = t - t0;
        if (t < endS) {
            return s0 + v0 * dt + 0.5 * a * dt * dt;
        }
        return s0 + v0 * reachS + 0.5 * a * reachS * reachS + vEnd * (dt - reachS);
    }

    double speedAt(double t) {
        return t >= endS ? vEnd : Math.max(0.0, v0 + a * (t - t0));
    }

    double accelerationAt(double t) {
        return t < endS ? a : 0.0;
    }

    /** @return the same motion on a route whose distances are shifted by {@code -shiftM} */
    Motion shifted(double shiftM) {
        return new Motion(t0, s0 - shiftM, v0, a, vEnd);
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
        double sReach = v0 * reachS + 0.5 * a * reachS * reachS;
        if (ds <= sReach) {
            // v0·τ + a·τ²/2 = ds; the stable root form avoids cancellation when a is small.
            double disc = Math.max(0.0, v0 * v0 + 2.0 * a * ds);
            return t0 + 2.0 * ds / (v0 + Math.sqrt(disc));
        }
        return vEnd > 0.0 ? t0 + reachS + (ds - sReach) / vEnd : Double.POSITIVE_INFINITY;
    }
}
