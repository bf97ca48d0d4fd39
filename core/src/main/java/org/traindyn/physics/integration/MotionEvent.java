package org.traindyn.physics.integration;

import org.traindyn.physics.Checks;

/**
 * An event detector in the manner of Hipparchus and Orekit, which serves the engine (model authors use
 * {@code TrainDynamics} or {@code RunningTimeCalculator}): a switching function of the state, {@link #g}, that changes
 * sign at the event (a speed or a position reached, a braking point met, a halt), its rate where it is known, and the
 * {@link Handler} that the {@link MotionPropagator} calls once the crossing has been located by root finding within
 * the step. The handler may put the state exactly on the event (a speed reached is that speed) and says what the
 * propagation does next.
 *
 * <p>A detector's threshold is fixed while the propagator advances a step. The detectors made here are immutable; a
 * detector whose threshold changes from step to step (the next breakpoint of a course, the limit being driven to)
 * says so by a method that re-arms it, which its owner calls between steps.
 */
public abstract class MotionEvent {

    /** What the propagation does once an event has happened (Hipparchus' {@code Action}), for the engine. */
    public enum Action {
        /** Ignore the event: the step goes on past it. */
        CONTINUE,
        /** End the step at the event with the state as located. */
        STOP,
        /** End the step at the event with the state as the handler has changed it. */
        RESET_STATE
    }

    /** What happens at an event, for the engine: decides what the propagation does and may change the state. */
    @FunctionalInterface
    public interface Handler {
        /**
         * Called once, at the located crossing of the event, for the engine.
         *
         * @param event the event that happened
         * @param y the state at the event {s (m), v (m/s), W (J)}, which the handler may change
         * @return what the propagation does next
         */
        Action eventOccurred(MotionEvent event, double[] y);
    }

    /**
     * The halt, for the engine: the speed reaches 0 m/s, after which the train stands at exactly 0 m/s. The
     * propagator always watches it.
     */
    public static final MotionEvent HALT = new SpeedReached("halt", 0.0);

    private final String name;
    private final boolean hasRate;
    private final Handler handler;

    /**
     * A detector, for the engine's own detectors.
     *
     * @param name a name for messages
     * @param hasRate whether {@link #dgdt} gives the switching function's time derivative, so that the crossing is
     *                found in two or three Newton iterations (and one hidden by a turn of the function is found); if
     *                not, the crossing is located on a guess from the step's ends and Brent's method
     * @param handler what happens at the event
     */
    protected MotionEvent(String name, boolean hasRate, Handler handler) {
        this.name = Checks.notNull("event name", name);
        this.hasRate = hasRate;
        this.handler = Checks.notNull("event handler", handler);
    }

    /**
     * The speed reaches a value, from above or below; the step ends with exactly that speed. For the engine and its
     * tests.
     *
     * @param targetMps target speed, m/s, not negative
     * @return the event
     */
    public static MotionEvent speedReaches(double targetMps) {
        return new SpeedReached("speed", Checks.notNegative("target speed (m/s)", targetMps));
    }

    /**
     * The head reaches a position; the step ends with the head exactly there. For the engine and its tests.
     *
     * @param positionM position, m
     * @return the event
     */
    public static MotionEvent positionReaches(double positionM) {
        return new PositionReached(Checks.finite("event position (m)", positionM));
    }

    /**
     * The switching function at a position and speed, for the propagator.
     *
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @return a value that changes sign at the event, in m/s or m
     */
    protected abstract double g(double positionM, double speedMps);

    /**
     * The time derivative of the switching function, for the propagator; called only if the detector says it has
     * one.
     *
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @param accelerationMps2 acceleration, m/s²
     * @return dg/dt at the state, in the unit of g per second
     */
    protected double dgdt(double positionM, double speedMps, double accelerationMps2) {
        throw new UnsupportedOperationException(name + " has no rate");
    }

    /** @return whether {@link #dgdt} is the switching function's time derivative */
    final boolean hasRate() {
        return hasRate;
    }

    /** @return what happens at the event */
    final Handler handler() {
        return handler;
    }

    /**
     * The switching function of a state.
     *
     * @param y state {s, v, W}
     * @return g, in m/s or m
     */
    final double g(double[] y) {
        return g(y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED]);
    }

    /**
     * The speed at which this event happens if it is the speed's reaching a threshold (its switching function
     * {@code v − threshold}), so that a method that knows its step in closed form locates it there directly.
     *
     * @return the threshold, m/s, or NaN if the event is not of that kind
     */
    protected double speedThresholdMps() {
        return Double.NaN;
    }

    /**
     * The position at which this event happens if it is the head's reaching a point (its switching function
     * {@code s − point}).
     *
     * @return the point, m, or NaN if the event is not of that kind
     */
    protected double positionThresholdM() {
        return Double.NaN;
    }

    @Override
    public String toString() {
        return name;
    }
}
