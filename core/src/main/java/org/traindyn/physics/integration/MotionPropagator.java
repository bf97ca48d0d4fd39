package org.traindyn.physics.integration;

import java.util.Arrays;
import org.apache.commons.math3.analysis.UnivariateFunction;
import org.apache.commons.math3.analysis.solvers.BrentSolver;
import org.traindyn.physics.Checks;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;

/**
 * Advances a train's state by one step of an integrator and handles the events inside the step in
 * the order they happen: each crossing is located by root finding on the length of a partial step
 * (Newton where the switching function's rate is known, Brent otherwise), the state is replayed to
 * it, and the event's handler says whether the step goes on ({@link MotionEvent.Action#CONTINUE}) or
 * ends there.
 *
 * <p>The halt ({@link MotionEvent#HALT}) is always watched: whatever the mode, speed never goes
 * negative, and a train that comes to rest is left at exactly 0 m/s. Not thread-safe;
 * allocation-free.
 */
public final class MotionPropagator {

    private static final double TIME_ACCURACY_S = 1e-10;
    private static final int MAX_EVALUATIONS = 200;
    private static final int MAX_EVENTS = 16;

    private final MotionIntegrator integrator;
    private final BrentSolver solver = new BrentSolver(TIME_ACCURACY_S);
    private final PartialStep partial = new PartialStep();
    private final double[] start = new double[MotionIntegrator.STATE_SIZE];
    private final double[] crossingS = new double[MAX_EVENTS + 1];
    private final MotionEvent[] crossed = new MotionEvent[MAX_EVENTS + 1];
    private MotionEvent lastEvent;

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
     * @param stepS step length, s, &gt; 0
     * @param events events to watch besides the halt (at most 16)
     * @return the time advanced, s: {@code stepS}, or less if an event ended the step
     */
    public double advance(MotionEquation equation, DrivingMode mode, double[] y, double stepS, MotionEvent... events) {
        lastEvent = null;
        if (mode == DrivingMode.STOPPED) {
            y[MotionIntegrator.SPEED] = 0.0;
            return stepS;
        }
        if (events.length > MAX_EVENTS) {
            throw new IllegalArgumentException("at most " + MAX_EVENTS + " events, got " + events.length);
        }
        System.arraycopy(y, 0, start, 0, MotionIntegrator.STATE_SIZE);
        integrator.step(equation, mode, y, stepS);
        int n = 0;
        for (MotionEvent e : events) {
            double t = crossing(equation, mode, e, stepS, y);
            if (t <= stepS) {
                crossingS[n] = t;
                crossed[n++] = e;
            }
        }
        if (y[MotionIntegrator.SPEED] < 0.0) {
            crossingS[n] = locate(equation, mode, MotionEvent.HALT, stepS);
            crossed[n++] = MotionEvent.HALT;
        } else if (y[MotionIntegrator.SPEED] == 0.0 && start[MotionIntegrator.SPEED] > 0.0) {
            // A step can end at exactly 0 m/s (constant deceleration, v0/b a multiple of h): a halt
            // too, reported now rather than on the next call as a step of 0 s.
            crossingS[n] = stepS;
            crossed[n++] = MotionEvent.HALT;
        }
        if (n == 0) {
            return stepS;
        }
        sortByTime(n);
        for (int i = 0; i < n; i++) {
            replay(equation, mode, y, crossingS[i]);
            MotionEvent e = crossed[i];
            MotionEvent.Action action = e.handler().eventOccurred(e, y);
            if (e == MotionEvent.HALT) {
                y[MotionIntegrator.SPEED] = 0.0;
            }
            if (y[MotionIntegrator.SPEED] < 0.0) {
                y[MotionIntegrator.SPEED] = 0.0;
            }
            if (action != MotionEvent.Action.CONTINUE || e == MotionEvent.HALT) {
                lastEvent = e;
                Arrays.fill(crossed, 0, n, null);
                return crossingS[i];
            }
        }
        Arrays.fill(crossed, 0, n, null);
        replay(equation, mode, y, stepS);
        return stepS;
    }

    /** @return the event that ended the last step ({@link MotionEvent#HALT} for a halt), or null if none did */
    public MotionEvent lastEvent() {
        return lastEvent;
    }

    /** Insertion sort of the few crossings, earliest first; ties keep the order the events were given in. */
    private void sortByTime(int n) {
        for (int i = 1; i < n; i++) {
            double t = crossingS[i];
            MotionEvent e = crossed[i];
            int j = i - 1;
            while (j >= 0 && crossingS[j] > t) {
                crossingS[j + 1] = crossingS[j];
                crossed[j + 1] = crossed[j];
                j--;
            }
            crossingS[j + 1] = t;
            crossed[j + 1] = e;
        }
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
