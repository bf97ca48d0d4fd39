package org.traindyn.physics.integration;

import org.traindyn.physics.Checks;

/**
 * Something that happens when a function of the state crosses zero: reaching a target speed, a
 * position (a braking point, a change of gradient), or a halt. The propagator locates the crossing
 * by root finding within the step, not at the next sample. Immutable.
 */
public final class MotionEvent {

    /** What the event watches. */
    public enum Kind {
        /** The speed reaches a value. */
        SPEED,
        /** The head reaches a position. */
        POSITION,
        /** A function of position and speed given by the caller crosses zero. */
        CUSTOM
    }

    /** A switching function of the state, zero at the event; it may read state its owner changes between steps. */
    @FunctionalInterface
    public interface SwitchingFunction {
        /**
         * @param positionM head position, m
         * @param speedMps speed, m/s
         * @return a value that changes sign at the event
         */
        double g(double positionM, double speedMps);
    }

    private final Kind kind;
    private final double value;
    private final String name;
    private final SwitchingFunction function;
    private final Rate rate;

    /** The time derivative of a switching function, for locating the event by Newton's method. */
    @FunctionalInterface
    public interface Rate {
        /**
         * @param positionM head position, m
         * @param speedMps speed, m/s
         * @param accelerationMps2 acceleration, m/s²
         * @return dg/dt at the state
         */
        double dgdt(double positionM, double speedMps, double accelerationMps2);
    }

    private MotionEvent(Kind kind, double value, String name) {
        this(kind, value, name, null);
    }

    private MotionEvent(Kind kind, double value, String name, SwitchingFunction function) {
        this(kind, value, name, function, kind == Kind.SPEED ? (s, v, a) -> a
                : kind == Kind.POSITION ? (s, v, a) -> v : null);
    }

    private MotionEvent(Kind kind, double value, String name, SwitchingFunction function, Rate rate) {
        this.kind = kind;
        this.value = value;
        this.name = name;
        this.function = function;
        this.rate = rate;
    }

    /**
     * Like {@link #when(String, SwitchingFunction)}, with the function's time derivative so that the
     * crossing is found in two or three Newton iterations instead of a dozen Brent evaluations.
     *
     * @param name a name for messages
     * @param function the switching function
     * @param rate its derivative with respect to time
     * @return the event
     */
    public static MotionEvent when(String name, SwitchingFunction function, Rate rate) {
        return new MotionEvent(Kind.CUSTOM, Double.NaN, name, Checks.notNull("switching function", function),
                Checks.notNull("rate", rate));
    }

    /** @return the derivative of the switching function, or null if unknown */
    public Rate rate() {
        return rate;
    }

    /**
     * An event where a function of the state crosses zero (e.g. meeting a braking curve). The
     * propagator does not adjust the state after locating it.
     *
     * @param name a name for messages
     * @param function the switching function
     * @return the event
     */
    public static MotionEvent when(String name, SwitchingFunction function) {
        return new MotionEvent(Kind.CUSTOM, Double.NaN, name, Checks.notNull("switching function", function));
    }

    /**
     * The speed reaches a value, from above or below.
     *
     * @param targetMps target speed, m/s, not negative
     * @return the event
     */
    public static MotionEvent speedReaches(double targetMps) {
        return new MotionEvent(Kind.SPEED, Checks.notNegative("target speed (m/s)", targetMps), "speed");
    }

    /**
     * The train comes to a halt (speed reaches zero).
     *
     * @return the event
     */
    public static MotionEvent halt() {
        return new MotionEvent(Kind.SPEED, 0.0, "halt");
    }

    /**
     * The head reaches a position.
     *
     * @param positionM position, m
     * @return the event
     */
    public static MotionEvent positionReaches(double positionM) {
        return new MotionEvent(Kind.POSITION, Checks.finite("event position (m)", positionM), "position");
    }

    /** @return what the event watches */
    public Kind kind() {
        return kind;
    }

    /** @return the target speed (m/s) or position (m) */
    public double value() {
        return value;
    }

    /** @return true for the halt event */
    public boolean isHalt() {
        return kind == Kind.SPEED && value == 0.0;
    }

    /**
     * The switching function: zero at the event.
     *
     * @param y state {s, v, W}
     * @return g, in m/s or m
     */
    public double g(double[] y) {
        switch (kind) {
            case SPEED:
                return y[MotionIntegrator.SPEED] - value;
            case POSITION:
                return y[MotionIntegrator.POSITION] - value;
            default:
                return function.g(y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED]);
        }
    }

    @Override
    public String toString() {
        if (kind == Kind.CUSTOM) {
            return name;
        }
        return name + (kind == Kind.SPEED ? " " + value + " m/s" : " " + value + " m");
    }
}
