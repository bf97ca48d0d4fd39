package org.traindyn.physics.integration;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;

/**
 * One step of a numerical method for the equation of motion. The state is {@code y = {s, v, W}}:
 * head position (m), speed (m/s) and traction work done so far (J); it is advanced in place.
 *
 * <p>Integrators keep scratch space and are not thread-safe: use one per thread.
 */
public interface MotionIntegrator {

    /** Index of the head position, m, in the state array. */
    int POSITION = 0;
    /** Index of the speed, m/s, in the state array. */
    int SPEED = 1;
    /** Index of the traction work, J, in the state array. */
    int WORK = 2;
    /** Length of the state array. */
    int STATE_SIZE = 3;

    /**
     * Advances the state over one step with the mode held fixed. Does not clamp the speed: the
     * propagator locates a halt and sets the speed to zero.
     *
     * @param equation the forces
     * @param mode what the driver does during the step
     * @param y state {s (m), v (m/s), W (J)}, advanced in place
     * @param stepS step length, s, > 0
     */
    void step(MotionEquation equation, DrivingMode mode, double[] y, double stepS);

    /**
     * Advances the state over one step, given the acceleration and the tractive effort at the start state,
     * which the caller already knows (several steps of different lengths from one state, as in locating an
     * event): the same result as {@link #step}, to the bit, with one evaluation of the forces fewer for a
     * method that needs them there. The default ignores them.
     *
     * @param equation the forces
     * @param mode what the driver does during the step
     * @param y state {s (m), v (m/s), W (J)}, advanced in place
     * @param stepS step length, s, &gt; 0
     * @param startAccelerationMps2 {@code equation.acceleration(mode, s, v)} at the start state
     * @param startTractionN {@code equation.lastTractionN()} right after that evaluation
     */
    default void stepFrom(MotionEquation equation, DrivingMode mode, double[] y, double stepS,
                          double startAccelerationMps2, double startTractionN) {
        step(equation, mode, y, stepS);
    }

    /**
     * The longest step this method should take from a state, given how fast the speed responds there. A
     * method that evaluates the forces at intermediate states (Runge–Kutta) needs them near the path: no
     * longer than the time constant and than the time in which the speed would change a lot. The default.
     *
     * @param timeConstantS the speed's time constant there, 1/|∂a/∂v|, s (+∞ if the forces do not depend on it)
     * @param speedChangeS the time in which the speed would change by half of itself (or 5 cm/s), s
     * @return the longest step, s
     */
    default double stepCapS(double timeConstantS, double speedChangeS) {
        return Math.min(timeConstantS, speedChangeS);
    }

    /**
     * The longest step this method should take from a given state (a method exact where the forces have a
     * closed form needs no cap there). By default the state does not matter: {@link #stepCapS(double, double)}.
     *
     * @param equation the forces
     * @param mode what the driver does
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @param timeConstantS the speed's time constant there, s
     * @param speedChangeS the time in which the speed would change by half of itself (or 5 cm/s), s
     * @return the longest step, s
     */
    default double stepCapS(MotionEquation equation, DrivingMode mode, double positionM, double speedMps,
                            double timeConstantS, double speedChangeS) {
        return stepCapS(timeConstantS, speedChangeS);
    }

    /**
     * For a method that knows a step in closed form: the time after the start of a step from a state at which the
     * speed reaches a value, if it does so on the step's first piece of one law. The propagator then locates such
     * an event there rather than by root finding. By default unknown.
     *
     * @param equation the forces
     * @param mode what the driver does
     * @param start the state the step starts from
     * @param speedMps the speed, m/s
     * @return the time, s, or NaN if not known
     */
    default double timeToSpeedS(MotionEquation equation, DrivingMode mode, double[] start, double speedMps) {
        return Double.NaN;
    }

    /**
     * As {@link #timeToSpeedS} for the head's reaching a position.
     *
     * @param equation the forces
     * @param mode what the driver does
     * @param start the state the step starts from
     * @param positionM the position, m
     * @return the time, s, or NaN if not known
     */
    default double timeToPositionS(MotionEquation equation, DrivingMode mode, double[] start, double positionM) {
        return Double.NaN;
    }

    /** @return the method's order of convergence on smooth problems */
    int order();

    /** @return a short name, e.g. {@code "RK4"} */
    String name();
}
