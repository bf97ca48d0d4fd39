package org.traindyn.physics.integration;

import org.traindyn.physics.Checks;

/**
 * An event detector in the manner of Hipparchus and Orekit: a switching function of the state that
 * changes sign at the event (reaching a target speed, a position such as a braking point or a change
 * of gradient, a halt), and a handler that the propagator calls once the crossing has been located
 * by root finding within the step. The handler may adjust the state (snap a speed reached to its
 * exact value) and says what the propagation does next. Immutable, though a switching function may
 * read thresholds that its owner changes between steps.
 */
public final class MotionEvent {

    /** What the propagation does once an event has happened (Hipparchus' {@code Action}). */
    public enum Action {
        /** Ignore the event: the step goes on past it. */
        CONTINUE,
        /** End the step at the event with the state as located. */
        STOP,
        /** End the step at the event with the state as the handler has changed it. */
        RESET_STATE
    }

    /** Called when the event happens. */
    @FunctionalInterface
    public interface Handler {
        /**
         * @param event the event that happened
         * @param y the state at the event {s (m), v (m/s), W (J)}, which the handler may change
         * @return what the propagation does next
         */
        Action eventOccurred(MotionEvent event, double[] y);
    }

    /** What the event watches. */
    public enum Kind {
        /** The speed reaches a value. */
        SPEED,
        /** The head reaches a position. */
        POSITION,
        /** A function of position and speed given by the caller crosses zero. */
        CUSTOM
    }

    /** A switching function of the state, zero at the event. */
    @FunctionalInterface
    public interface SwitchingFunction {
        /**
         * @param positionM head position, m
         * @param speedMps speed, m/s
         * @return a value that changes sign at the event
         */
        double g(double positionM, double speedMps);
    }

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

    /** Snaps a speed or position event to its exact value; a custom event ends the step as located. */
    public static final Handler SNAP = (event, y) -> {
        if (event.kind == Kind.SPEED) {
            y[MotionIntegrator.SPEED] = event.value;
            return Action.RESET_STATE;
        }
        if (event.kind == Kind.POSITION) {
            y[MotionIntegrator.POSITION] = event.value;
            return Action.RESET_STATE;
        }
        return Action.STOP;
    };

    /** The halt: speed reaches 0 m/s, after which the train stands at exactly 0 m/s. Always watched. */
    public static final MotionEvent HALT = new MotionEvent(Kind.SPEED, 0.0, "halt", null, (s, v, a) -> a, SNAP);

    private final Kind kind;
    private final double value;
    private final String name;
    private final SwitchingFunction function;
    private final Rate rate;
    private final Rate locatingRate;
    private final Handler handler;

    private MotionEvent(Kind kind, double value, String name, SwitchingFunction function, Rate rate,
                        Handler handler) {
        this(kind, value, name, function, rate, null, handler);
    }

    private MotionEvent(Kind kind, double value, String name, SwitchingFunction function, Rate rate,
                        Rate locatingRate, Handler handler) {
        this.kind = kind;
        this.value = value;
        this.name = name;
        this.function = function;
        this.rate = rate;
        this.locatingRate = locatingRate;
        this.handler = Checks.notNull("event handler", handler);
    }

    /**
     * An event where a function of the state crosses zero, with its time derivative so that the
     * crossing is found in two or three Newton iterations instead of a dozen Brent evaluations.
     *
     * @param name a name for messages
     * @param function the switching function
     * @param rate its derivative with respect to time, or null if unknown (Brent's method then)
     * @param handler what happens at the event
     * @return the event
     */
    public static MotionEvent when(String name, SwitchingFunction function, Rate rate, Handler handler) {
        return new MotionEvent(Kind.CUSTOM, Double.NaN, name, Checks.notNull("switching function", function), rate,
                handler);
    }

    /**
     * An event where a function of the state crosses zero; the step ends there, the state as located.
     *
     * @param name a name for messages
     * @param function the switching function
     * @param rate its derivative with respect to time
     * @return the event
     */
    public static MotionEvent when(String name, SwitchingFunction function, Rate rate) {
        return when(name, function, Checks.notNull("rate", rate), SNAP);
    }

    /**
     * An event where a function of the state crosses zero (located by Brent's method); the step
     * ends there, the state as located.
     *
     * @param name a name for messages
     * @param function the switching function
     * @return the event
     */
    public static MotionEvent when(String name, SwitchingFunction function) {
        return when(name, function, null, SNAP);
    }

    /**
     * The speed reaches a value, from above or below; the step ends with exactly that speed.
     *
     * @param targetMps target speed, m/s, not negative
     * @return the event
     */
    public static MotionEvent speedReaches(double targetMps) {
        return new MotionEvent(Kind.SPEED, Checks.notNegative("target speed (m/s)", targetMps), "speed", null,
                (s, v, a) -> a, SNAP);
    }

    /**
     * The head reaches a position; the step ends with the head exactly there.
     *
     * @param positionM position, m
     * @return the event
     */
    public static MotionEvent positionReaches(double positionM) {
        return new MotionEvent(Kind.POSITION, Checks.finite("event position (m)", positionM), "position", null,
                (s, v, a) -> v, SNAP);
    }

    /**
     * The same detector with another handler.
     *
     * @param newHandler what happens at the event
     * @return the event
     */
    public MotionEvent withHandler(Handler newHandler) {
        return new MotionEvent(kind, value, name, function, rate, locatingRate, newHandler);
    }

    /**
     * The same detector, its crossing located by Newton's method with an approximate rate (a finite
     * difference, say) where it has no exact one. Unlike {@link #rate()}, this rate only speeds up the
     * root finding once a change of sign has been seen; it is not used to look for crossings hidden by a
     * turn of the switching function, so the events found are those of the detector without it.
     *
     * @param approximateRate dg/dt, good enough for Newton's iteration (a bracket keeps it safe)
     * @return the event
     */
    public MotionEvent locatedWith(Rate approximateRate) {
        return new MotionEvent(kind, value, name, function, rate, Checks.notNull("rate", approximateRate), handler);
    }

    /** @return the rate used only to locate a crossing (see {@link #locatedWith}), or null */
    public Rate locatingRate() {
        return locatingRate;
    }

    /** @return what the event watches */
    public Kind kind() {
        return kind;
    }

    /** @return the target speed (m/s) or position (m); NaN for a custom event */
    public double value() {
        return value;
    }

    /** @return the derivative of the switching function, or null if unknown */
    public Rate rate() {
        return rate;
    }

    /** @return what happens at the event */
    public Handler handler() {
        return handler;
    }

    /**
     * The switching function: zero at the event.
     *
     * @param y state {s, v, W}
     * @return g, in m/s or m
     */
    public double g(double[] y) {
        return g(y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED]);
    }

    /**
     * The switching function at a position and speed.
     *
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @return g, in m/s or m
     */
    double g(double positionM, double speedMps) {
        switch (kind) {
            case SPEED:
                return speedMps - value;
            case POSITION:
                return positionM - value;
            default:
                return function.g(positionM, speedMps);
        }
    }

    @Override
    public String toString() {
        if (kind == Kind.CUSTOM || this == HALT) {
            return name;
        }
        return name + (kind == Kind.SPEED ? " " + value + " m/s" : " " + value + " m");
    }
}
