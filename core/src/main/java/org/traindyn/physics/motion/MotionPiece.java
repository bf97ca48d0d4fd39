package org.traindyn.physics.motion;

/**
 * The motion of a train under one {@link MotionLaw} from a speed v0, at time 0 and distance 0: its speed and
 * distance at any time, the time and distance to reach any speed, the time to cover any distance, all in
 * closed form (the time at a distance by a safeguarded Halley iteration on the closed-form distance where
 * no closed form exists). Immutable; no evaluation allocates.
 *
 * <p>The speed never goes negative: a piece that decelerates to a standstill halts there ({@link #haltTimeS})
 * and stays, distance and speed frozen. A speed approached only asymptotically (a balancing speed, a root of
 * the law) takes +∞ s to reach, and so does one the motion never reaches. Times and distances count from the
 * piece's start; the law's speed band is not enforced ({@link #timeToLeaveBandS} says when it is left).
 *
 * <p>With {@code f0 = f(v0)} and {@code g0 = f'(v0)/2}, every form is a Möbius map of one function of time:
 * {@code v(t) = v0 + f0/(ψ(t) − κ)}; the subclasses hold ψ and κ for the two kinds of law.
 */
public abstract class MotionPiece {

    final MotionLaw law;
    /** v0, m/s. */
    final double v0;
    /** f(v0), m/s². */
    final double f0;
    /** f'(v0)/2, 1/s. */
    final double g0;

    MotionPiece(MotionLaw law, double initialSpeedMps) {
        this.law = law;
        this.v0 = initialSpeedMps;
        this.f0 = law.accelerationMps2(initialSpeedMps);
        this.g0 = law.halfSlopePerS(initialSpeedMps);
    }

    /** The halt time for a subclass's constructor to keep, once its own constants are set. */
    final double findHaltTime() {
        if (!(f0 < 0.0)) {
            return Double.POSITIVE_INFINITY;
        }
        return v0 == 0.0 ? 0.0 : timeToReach(0.0);
    }

    /** The halt distance for the halt time found, for a subclass's constructor to keep. */
    final double findHaltDistance(double haltTimeS) {
        if (haltTimeS == Double.POSITIVE_INFINITY) {
            return Double.POSITIVE_INFINITY;
        }
        return v0 == 0.0 ? 0.0 : distanceToReach(0.0);
    }

    /** @return the law */
    public final MotionLaw law() {
        return law;
    }

    /** @return the speed at the start, m/s */
    public final double initialSpeedMps() {
        return v0;
    }

    /** @return the acceleration at the start, m/s² */
    public final double initialAccelerationMps2() {
        return f0;
    }

    /** @return when the train comes to a standstill, s from the start (+∞ if it never does) */
    public abstract double haltTimeS();

    /** @return how far the train runs to its standstill, m (+∞ if it never stops) */
    public abstract double haltDistanceM();

    /**
     * The speed at a time.
     *
     * @param timeS time from the start, s, not negative
     * @return speed, m/s, not negative (+∞ past the finite time in which a law with γ &gt; 0 would run away)
     */
    public final double speedAtMps(double timeS) {
        if (timeS >= haltTimeS()) {
            return 0.0;
        }
        if (!(timeS > 0.0)) {
            return requireTime(timeS) == 0.0 ? v0 : Double.NaN;
        }
        return Math.max(0.0, speed(timeS));
    }

    /**
     * The distance run by a time.
     *
     * @param timeS time from the start, s, not negative
     * @return distance, m
     */
    public final double distanceAtM(double timeS) {
        if (timeS >= haltTimeS()) {
            return haltDistanceM();
        }
        if (!(timeS > 0.0)) {
            return requireTime(timeS) == 0.0 ? 0.0 : Double.NaN;
        }
        return distance(timeS);
    }

    /**
     * The distance run by a time and the speed then, each exactly what {@link #distanceAtM(double)} and
     * {@link #speedAtMps(double)} give, for the cost of about one: a train's supervision and its calculation ask both
     * at the same instant.
     *
     * @param timeS time from the start, s, not negative
     * @param speed an array of at least one element: the speed then, m/s, in its first
     * @return distance, m
     */
    public final double distanceAtM(double timeS, double[] speed) {
        if (timeS >= haltTimeS()) {
            speed[0] = 0.0;
            return haltDistanceM();
        }
        if (!(timeS > 0.0)) {
            double z = requireTime(timeS);
            speed[0] = z == 0.0 ? v0 : Double.NaN;
            return z == 0.0 ? 0.0 : Double.NaN;
        }
        return distanceAndSpeed(timeS, speed);
    }

    /**
     * The acceleration at a time (0 once halted).
     *
     * @param timeS time from the start, s, not negative
     * @return dv/dt, m/s²
     */
    public final double accelerationAtMps2(double timeS) {
        return timeS >= haltTimeS() ? 0.0 : law.accelerationMps2(speedAtMps(timeS));
    }

    /**
     * The time to reach a speed.
     *
     * @param speedMps the speed, m/s, not negative
     * @return time from the start, s: 0 for the initial speed, +∞ for a speed approached only asymptotically
     *         or never reached
     */
    public final double timeToSpeedS(double speedMps) {
        if (speedMps == v0) {
            return 0.0;
        }
        return requireSpeed(speedMps) == 0.0 ? haltTimeS() : timeToReach(speedMps);
    }

    /**
     * The distance run until a speed is reached.
     *
     * @param speedMps the speed, m/s, not negative
     * @return distance from the start, m: +∞ for a speed never reached, or reached only asymptotically
     *         (unless the speed is a root at 0 approached over a finite distance)
     */
    public final double distanceToSpeedM(double speedMps) {
        if (speedMps == v0) {
            return 0.0;
        }
        return requireSpeed(speedMps) == 0.0 && haltTimeS() < Double.POSITIVE_INFINITY ? haltDistanceM()
                : distanceToReach(speedMps);
    }

    /**
     * The distance and the time to reach a speed at once, as {@link #distanceToSpeedM} and {@link #timeToSpeedS}
     * give them (the same numbers): the two share their logarithm or angle, which one call evaluates once.
     *
     * @param speedMps the speed, m/s, not negative
     * @param timeS receives the time from the start in element 0, s (+∞ as {@link #timeToSpeedS})
     * @return distance from the start, m (+∞ as {@link #distanceToSpeedM})
     */
    public final double distanceToSpeedM(double speedMps, double[] timeS) {
        if (speedMps == v0) {
            timeS[0] = 0.0;
            return 0.0;
        }
        if (requireSpeed(speedMps) == 0.0) {
            double halt = haltTimeS();
            timeS[0] = halt;
            return halt < Double.POSITIVE_INFINITY ? haltDistanceM() : distanceToReach(0.0);
        }
        return distanceToReach(speedMps, timeS);
    }

    /**
     * The time to cover a distance: in closed form where there is one (a constant acceleration, a constant
     * speed), else Halley's iteration on the closed-form distance, bracketed and safeguarded by bisection
     * ({@link TimeAtDistance}): as exact as the closed-form distance allows, to a few ulps, in two to five
     * evaluations of it.
     *
     * @param distanceM the distance from the start, m, not negative
     * @return time from the start, s (+∞ if the train never gets that far)
     */
    public final double timeToDistanceS(double distanceM) {
        return TimeAtDistance.solve(this, distanceM, null, null);
    }

    /**
     * The time to cover a distance, as {@link #timeToDistanceS}, and the speed there: from the iteration's last
     * evaluation where that is exact to rounding (one evaluation of the closed form fewer), else as
     * {@link #speedAtMps} gives it.
     *
     * @param distanceM the distance from the start, m, not negative
     * @param speed an array of at least two elements: element 0 receives the speed at that time, m/s (0 where the
     *              train never gets that far); element 1 is overwritten
     * @return time from the start, s (+∞ if the train never gets that far)
     */
    public final double timeToDistanceS(double distanceM, double[] speed) {
        return TimeAtDistance.solve(this, distanceM, null, speed);
    }

    /** As {@link #timeToDistanceS}; if {@code iterations} is not null, its element 0 receives the evaluations. */
    final double solveTimeToDistance(double distanceM, int[] iterations) {
        return TimeAtDistance.solve(this, distanceM, iterations, null);
    }

    /**
     * The time at which the speed leaves the law's band: reaches its top while accelerating, its bottom while
     * decelerating (the halt, when the bottom is 0).
     *
     * @return time from the start, s (+∞ if it never does; 0 if it starts outside the band going out)
     */
    public final double timeToLeaveBandS() {
        if (f0 > 0.0) {
            return v0 >= law.highSpeedMps() ? 0.0 : timeToSpeedS(law.highSpeedMps());
        }
        if (f0 < 0.0) {
            return v0 <= law.lowSpeedMps() ? 0.0 : timeToSpeedS(law.lowSpeedMps());
        }
        return Double.POSITIVE_INFINITY;
    }

    /**
     * The speed approached as time goes on: 0 if the train halts, a balancing speed (a root of the law) if it
     * tends to one, +∞ if it speeds up without bound.
     *
     * @return speed, m/s
     */
    public abstract double limitSpeedMps();

    /** v(t) for 0 &lt; t &lt; the halt, before clamping. */
    abstract double speed(double timeS);

    /** s(t) for 0 &lt; t &lt; the halt. */
    abstract double distance(double timeS);

    /** s(t) for a time within the piece, and v(t) (not below zero) in {@code speed[0]}: as the two apart. */
    double distanceAndSpeed(double timeS, double[] speed) {
        speed[0] = Math.max(0.0, speed(timeS));
        return distance(timeS);
    }

    /** t(v) for v ≠ v0, +∞ where not reached. */
    abstract double timeToReach(double speedMps);

    /** s(v) for v ≠ v0, +∞ where not reached. */
    abstract double distanceToReach(double speedMps);

    /** s(v) for v ≠ v0 and t(v) in element 0 of timeS (each +∞ where not reached), as the two methods give them. */
    abstract double distanceToReach(double speedMps, double[] timeS);

    /** The closed-form t(s) for 0 &lt; s &lt; the halt distance, or NaN where there is none. */
    abstract double closedFormTimeToDistance(double distanceM);

    /**
     * Halley's correction at t towards a distance: with F = s(t) − s, F' = v and F'' = f(v) evaluated together
     * (one exponential or one sine and cosine for both), {@link #halleyStep}; the speed and acceleration at t go
     * to elements 0 and 1 of the array.
     */
    abstract double halleyStepTo(double timeS, double distanceM, double[] speedAndAcceleration);

    /**
     * Halley's correction −(F/F')/(1 − F·F''/(2F'²)) for F, F' = v, F'' = a; Newton's where Halley's denominator
     * degenerates; 0 when F = 0. Its sign is that of −F.
     */
    static double halleyStep(double residual, double speedMps, double accelerationMps2) {
        if (residual == 0.0) {
            return 0.0;
        }
        double newton = -residual / speedMps;
        if (!(speedMps > 0.0)) {
            return newton;
        }
        double denominator = 1.0 + 0.5 * newton * accelerationMps2 / speedMps;
        return denominator > 0.5 ? newton / denominator : newton;
    }

    private static double requireTime(double timeS) {
        if (!(timeS >= 0.0)) {
            throw new IllegalArgumentException("time must be a number >= 0 s, was " + timeS);
        }
        return timeS;
    }

    private static double requireSpeed(double speedMps) {
        if (!(speedMps >= 0.0)) {
            throw new IllegalArgumentException("speed must be a number >= 0 m/s, was " + speedMps);
        }
        return speedMps;
    }
}
