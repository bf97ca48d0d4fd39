package org.traindyn.physics.integration;

import org.apache.commons.math3.analysis.UnivariateFunction;
import org.apache.commons.math3.analysis.solvers.BrentSolver;
import org.traindyn.physics.Checks;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;

/**
 * Advances a train's state by one step of an integrator and stops exactly at the first event inside
 * the step: the crossing is located with a Brent solver on the length of a partial step, and the
 * watched quantity is then set to its target (a speed reached is that speed, a halt is 0 m/s).
 *
 * <p>A halt is always watched: whatever the mode, speed never goes negative; a train that comes to
 * rest is left at exactly 0 m/s. Not thread-safe; allocation-free on steps without an event.
 */
public final class MotionPropagator {

    /** {@link #lastEvent()} when the step ended without an event. */
    public static final int NO_EVENT = -1;
    /** {@link #lastEvent()} when the train came to a halt. */
    public static final int HALT = -2;

    private static final double TIME_ACCURACY_S = 1e-10;
    private static final int MAX_EVALUATIONS = 200;

    private final MotionIntegrator integrator;
    private final BrentSolver solver = new BrentSolver(TIME_ACCURACY_S);
    private final PartialStep partial = new PartialStep();
    private final double[] start = new double[MotionIntegrator.STATE_SIZE];
    private int lastEvent = NO_EVENT;

    /**
     * @param integrator the numerical method
     */
    public MotionPropagator(MotionIntegrator integrator) {
        this.integrator = Checks.notNull("integrator", integrator);
    }

    /** @return the numerical method */
    public MotionIntegrator integrator() {
        return integrator;
    }

    /**
     * Advances the state by at most one step.
     *
     * @param equation the forces
     * @param mode what the driver does, held during the step
     * @param y state {s (m), v (m/s), W (J)}, advanced in place
     * @param stepS step length, s, > 0
     * @param events events to stop at (may be empty)
     * @return the time advanced, s: {@code stepS}, or less if an event or a halt happened first
     */
    public double advance(MotionEquation equation, DrivingMode mode, double[] y, double stepS, MotionEvent... events) {
        lastEvent = NO_EVENT;
        if (mode == DrivingMode.STOPPED) {
            y[MotionIntegrator.SPEED] = 0.0;
            return stepS;
        }
        System.arraycopy(y, 0, start, 0, MotionIntegrator.STATE_SIZE);
        integrator.step(equation, mode, y, stepS);
        double earliest = stepS;
        int which = NO_EVENT;
        for (int i = 0; i < events.length; i++) {
            double t = crossing(equation, mode, events[i], stepS, y);
            if (t <= earliest && (which == NO_EVENT || t < earliest)) {
                earliest = t;
                which = i;
            }
        }
        boolean negative = y[MotionIntegrator.SPEED] < 0.0;
        // A step can end at exactly 0 m/s (constant deceleration, v0/b a multiple of h): that is a halt
        // too, reported now rather than on the next call as a zero-length step.
        boolean haltAtEnd = y[MotionIntegrator.SPEED] == 0.0 && start[MotionIntegrator.SPEED] > 0.0;
        if (negative || haltAtEnd || which != NO_EVENT) {
            double tHalt = negative ? locate(equation, mode, MotionEvent.halt(), stepS)
                    : haltAtEnd ? stepS : Double.POSITIVE_INFINITY;
            if (tHalt <= earliest) {
                earliest = tHalt;
                which = HALT;
            }
            replay(equation, mode, y, earliest);
            if (which == HALT) {
                y[MotionIntegrator.SPEED] = 0.0;
            } else {
                snap(events[which], y);
            }
        }
        lastEvent = which;
        return earliest;
    }

    /** @return the index of the event that ended the last step, {@link #HALT} or {@link #NO_EVENT} */
    public int lastEvent() {
        return lastEvent;
    }

    private boolean crossed(MotionEvent event, double[] end) {
        double g0 = event.g(start);
        double g1 = event.g(end);
        return g0 != 0.0 && (g1 == 0.0 || (g0 < 0.0) != (g1 < 0.0));
    }

    /** Time of the event's crossing within the step, or +∞ if it does not cross. */
    private double crossing(MotionEquation equation, DrivingMode mode, MotionEvent event, double stepS, double[] end) {
        if (!crossed(event, end)) {
            return Double.POSITIVE_INFINITY;
        }
        if (event.g(end) == 0.0) {
            return stepS;
        }
        return locate(equation, mode, event, stepS);
    }

    private double locate(MotionEquation equation, DrivingMode mode, MotionEvent event, double stepS) {
        partial.set(equation, mode, event);
        if (event.rate() != null) {
            double t = newton(equation, mode, event, stepS);
            if (!Double.isNaN(t)) {
                return t;
            }
        }
        return solver.solve(MAX_EVALUATIONS, partial, 0.0, stepS);
    }

    /**
     * Newton's method on the partial-step length, kept inside the bracket [0, h] where g changes
     * sign; NaN if it does not converge quickly, and Brent takes over.
     */
    private double newton(MotionEquation equation, DrivingMode mode, MotionEvent event, double stepS) {
        double lo = 0.0;
        double hi = stepS;
        double gLo = event.g(start);
        double[] p = partial.probe;
        // First guess from the start state's own rate: exact for a linear switching function.
        double rate0 = event.rate().dgdt(start[MotionIntegrator.POSITION], start[MotionIntegrator.SPEED],
                equation.acceleration(mode, start[MotionIntegrator.POSITION], start[MotionIntegrator.SPEED]));
        double t = rate0 != 0.0 ? -gLo / rate0 : 0.5 * stepS;
        for (int k = 0; k < 8; k++) {
            if (!(t > lo && t < hi)) {
                t = 0.5 * (lo + hi);
            }
            double g = partial.value(t);
            if (g == 0.0) {
                return t;
            }
            if ((g < 0.0) == (gLo < 0.0)) {
                lo = t;
            } else {
                hi = t;
            }
            double r = event.rate().dgdt(p[MotionIntegrator.POSITION], p[MotionIntegrator.SPEED],
                    equation.acceleration(mode, p[MotionIntegrator.POSITION], p[MotionIntegrator.SPEED]));
            double next = r != 0.0 ? t - g / r : Double.NaN;
            if (Math.abs(next - t) <= TIME_ACCURACY_S || hi - lo <= TIME_ACCURACY_S) {
                return Double.isNaN(next) || next < lo || next > hi ? t : next;
            }
            t = next;
        }
        return Double.NaN;
    }

    private void replay(MotionEquation equation, DrivingMode mode, double[] y, double duration) {
        System.arraycopy(start, 0, y, 0, MotionIntegrator.STATE_SIZE);
        if (duration > 0.0) {
            integrator.step(equation, mode, y, duration);
        }
    }

    private static void snap(MotionEvent event, double[] y) {
        if (event.kind() == MotionEvent.Kind.SPEED) {
            y[MotionIntegrator.SPEED] = event.value();
        } else if (event.kind() == MotionEvent.Kind.POSITION) {
            y[MotionIntegrator.POSITION] = event.value();
        }
        if (y[MotionIntegrator.SPEED] < 0.0) {
            y[MotionIntegrator.SPEED] = 0.0;
        }
    }

    /** The switching function as a function of the length of a partial step from the start state. */
    private final class PartialStep implements UnivariateFunction {
        private final double[] probe = new double[MotionIntegrator.STATE_SIZE];
        private MotionEquation equation;
        private DrivingMode mode;
        private MotionEvent event;

        void set(MotionEquation equation, DrivingMode mode, MotionEvent event) {
            this.equation = equation;
            this.mode = mode;
            this.event = event;
        }

        @Override
        public double value(double tau) {
            System.arraycopy(start, 0, probe, 0, MotionIntegrator.STATE_SIZE);
            if (tau > 0.0) {
                integrator.step(equation, mode, probe, tau);
            }
            return event.g(probe);
        }
    }
}
