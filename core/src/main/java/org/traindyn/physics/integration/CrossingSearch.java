package org.traindyn.physics.integration;

import java.util.Arrays;

/**
 * Finds where an event's switching function first crosses zero within [0, end] of the step under way: by the signs
 * at the ends, by the turning point where a function with a known rate turns inside the step, and by root finding on
 * the length of a partial step (Newton where the rate is known; otherwise a guess along a quartic through the step's
 * ends corrected by exact partial steps, Brent's method where that does not settle). One per
 * {@link MotionPropagator}; not thread-safe.
 */
final class CrossingSearch {

    private static final double TIME_ACCURACY_S = 1e-10;
    /** A guess corrected by less than this is taken: it is then as close to the crossing as Brent would find it. */
    private static final double QUARTIC_ACCURACY_S = TIME_ACCURACY_S;
    private static final int MAX_EVALUATIONS = 200;

    private final StepUnderWay step;
    private final BrentRootFinder solver = new BrentRootFinder(TIME_ACCURACY_S);
    private final PartialStep partial;
    private final Quartic quartic;
    /** Finds the guess on the quartic, where evaluations cost no forces, to well within the step's accuracy. */
    private final BrentRootFinder guessSolver = new BrentRootFinder(1e-2 * TIME_ACCURACY_S);
    /** Each event's switching function and its rate at the step's start, NaN until needed (the start is fixed). */
    private final double[] startG;
    private final double[] startRate;
    /** The index of the event being looked at, into {@link #startG} and {@link #startRate}. */
    private int current;

    /**
     * @param underWay the step searched
     * @param events the most events watched at once, the halt included
     */
    CrossingSearch(StepUnderWay underWay, int events) {
        this.step = underWay;
        this.partial = new PartialStep(underWay);
        this.quartic = new Quartic(underWay);
        this.startG = new double[events];
        this.startRate = new double[events];
    }

    /** Forgets the start values of the first {@code events} events: a new step has begun. */
    void newStep(int events) {
        Arrays.fill(startG, 0, events, Double.NaN);
        Arrays.fill(startRate, 0, events, Double.NaN);
    }

    /**
     * The halt: the speed below zero at the interval's end, or exactly zero there after a start in motion
     * (constant deceleration, v0/b a multiple of h: a halt too, reported now rather than on the next call as
     * a step of 0 s); or a dip below zero inside the interval found by its turning point.
     *
     * @param index the halt's index among the events watched (the last)
     */
    double haltCrossing(int index, double end, double[] y) {
        current = index;
        double[] start = step.start;
        double v = y[MotionIntegrator.SPEED];
        if (v < 0.0) {
            return locate(MotionEvent.HALT, end);
        }
        if (v == 0.0) {
            return start[MotionIntegrator.SPEED] > 0.0 ? end : Double.POSITIVE_INFINITY;
        }
        return start[MotionIntegrator.SPEED] > 0.0 ? crossingAtTurn(MotionEvent.HALT, end, y)
                : Double.POSITIVE_INFINITY;
    }

    /**
     * Time of the event's first crossing within [0, end], or +∞ if it does not cross there.
     *
     * @param event the event
     * @param index its index among the events watched
     * @param end the interval's end, s: the caller's array holds the state there
     * @param y the caller's array
     */
    double crossing(MotionEvent event, int index, double end, double[] y) {
        current = index;
        double g0 = startG(event);
        double g1 = event.g(y);
        if (g0 == 0.0) {
            // At its threshold already: the event happened when the state got there. Unless the function
            // leaves zero one way and is on the other side by the end (a train at its limit that slows at full
            // power where its resistance then falls): it turned back and crossed.
            return crossingAfterLeavingZero(event, end, y, g1);
        }
        if (g1 == 0.0) {
            return end;
        }
        if ((g0 < 0.0) != (g1 < 0.0)) {
            return locate(event, end);
        }
        return crossingAtTurn(event, end, y);
    }

    /**
     * A crossing hidden by a turn of the switching function inside [0, end]: it moves towards zero at the
     * start and away from it at the end. The turn is where its rate vanishes; if the function has reached
     * zero by then, the crossing lies before the turn.
     */
    private double crossingAtTurn(MotionEvent event, double end, double[] y) {
        if (!event.hasRate()) {
            return Double.POSITIVE_INFINITY;
        }
        double g0 = startG(event);
        double r0 = startRate(event);
        if (r0 == 0.0 || (r0 > 0.0) == (g0 > 0.0)) {
            return Double.POSITIVE_INFINITY;
        }
        double r1 = event.dgdt(y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED], step.endAcceleration(y));
        if (r1 == 0.0 || (r1 > 0.0) == (r0 > 0.0)) {
            return Double.POSITIVE_INFINITY;
        }
        partial.set(event, true);
        double turn = solver.solve(MAX_EVALUATIONS, partial, 0.0, end);
        partial.set(event, false);
        double gTurn = partial.value(turn);
        if (gTurn != 0.0 && (gTurn < 0.0) == (g0 < 0.0)) {
            return Double.POSITIVE_INFINITY;
        }
        return gTurn == 0.0 ? turn : locate(event, turn);
    }

    private double crossingAfterLeavingZero(MotionEvent event, double end, double[] y, double g1) {
        if (!event.hasRate() || g1 == 0.0) {
            return Double.POSITIVE_INFINITY;
        }
        double r0 = startRate(event);
        if (r0 == 0.0 || (r0 > 0.0) == (g1 > 0.0)) {
            return Double.POSITIVE_INFINITY;
        }
        double r1 = event.dgdt(y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED], step.endAcceleration(y));
        double turn;
        if (r1 != 0.0 && (r1 > 0.0) != (r0 > 0.0)) {
            partial.set(event, true);
            turn = solver.solve(MAX_EVALUATIONS, partial, 0.0, end);
        } else {
            // Turned twice (back again by the end): the bisection below needs only one point on the far side.
            turn = 0.5 * end;
        }
        partial.set(event, false);
        double gTurn = partial.value(turn);
        if (gTurn == 0.0 || (gTurn > 0.0) == (g1 > 0.0)) {
            return Double.POSITIVE_INFINITY;
        }
        return solver.solve(MAX_EVALUATIONS, partial, turn, end);
    }

    /** The switching function of the event being looked at, at the start of the step (computed once a step). */
    private double startG(MotionEvent event) {
        double g = startG[current];
        if (Double.isNaN(g)) {
            g = event.g(step.start);
            startG[current] = g;
        }
        return g;
    }

    /** The rate of the event being looked at at the start of the step (computed once a step). */
    private double startRate(MotionEvent event) {
        double r = startRate[current];
        if (Double.isNaN(r)) {
            double[] start = step.start;
            r = event.dgdt(start[MotionIntegrator.POSITION], start[MotionIntegrator.SPEED],
                    step.startAccelerationMps2);
            startRate[current] = r;
        }
        return r;
    }

    /** Where the event's function crosses zero in [0, end], its sign differing at the two ends. */
    private double locate(MotionEvent event, double end) {
        double exact = onClosedForm(event, end);
        if (!Double.isNaN(exact)) {
            return exact;
        }
        partial.set(event, false);
        if (event.hasRate()) {
            double t = newton(event, end);
            if (!Double.isNaN(t)) {
                return t;
            }
        }
        double t = fromQuartic(event, end);
        return !Double.isNaN(t) ? t : solver.solve(MAX_EVALUATIONS, partial, 0.0, end);
    }

    /**
     * Where a threshold event (a speed or a position reached) lies on the step's closed form, if the method knows
     * one for the step's first piece and the crossing lies within [0, end]: the time itself, no root finding.
     */
    private double onClosedForm(MotionEvent event, double end) {
        double speed = event.speedThresholdMps();
        double t;
        if (!Double.isNaN(speed)) {
            t = step.integrator.timeToSpeedS(step.equation, step.mode, step.start, speed);
        } else {
            double position = event.positionThresholdM();
            if (Double.isNaN(position)) {
                return Double.NaN;
            }
            t = step.integrator.timeToPositionS(step.equation, step.mode, step.start, position);
        }
        return t >= 0.0 && t <= end ? t : Double.NaN;
    }

    /**
     * A crossing without a rate, from a guess and a few exact partial steps: the guess is where the function
     * crosses zero along a quartic in time through the step's ends (position, speed and acceleration at the
     * start, position and speed at the end: O(h⁵), no forces evaluated), and each exact partial step is corrected
     * by the function's slope along the quartic. One or two partial steps (1.57 a crossing in the SUMO scenario)
     * instead of Brent's half-dozen; NaN if the correction does not settle within three, or leaves the bracket, and
     * Brent takes over.
     */
    private double fromQuartic(MotionEvent event, double end) {
        if (end != step.heldS) {
            return Double.NaN;
        }
        double g0 = startG(event);
        double g1 = event.g(step.held);
        if (g0 == 0.0 || g1 == 0.0 || (g0 < 0.0) == (g1 < 0.0)) {
            return Double.NaN;
        }
        quartic.fit(event, end, g1);
        double t;
        try {
            t = guessSolver.solveBracketed(MAX_EVALUATIONS, quartic, 0.0, end, g0, g1);
        } catch (IllegalArgumentException | IllegalStateException e) {
            return Double.NaN;
        }
        double lo = 0.0;
        double hi = end;
        // The slope at the guess serves every correction: they move the time by far less than it changes over.
        double slope = quartic.slope(t);
        for (int k = 0; k < 3; k++) {
            if (!(t > lo && t < hi)) {
                return Double.NaN;
            }
            double g = partial.value(t);
            if (g == 0.0) {
                return t;
            }
            if ((g < 0.0) == (g0 < 0.0)) {
                lo = t;
            } else {
                hi = t;
            }
            double correction = g / slope;
            if (!(Math.abs(correction) < end)) {
                return Double.NaN;
            }
            if (Math.abs(correction) <= QUARTIC_ACCURACY_S) {
                return t;
            }
            t -= correction;
        }
        return Double.NaN;
    }

    /**
     * Newton's method on the partial-step length, kept inside the bracket [0, end] where g changes
     * sign; NaN if it does not converge quickly, and Brent takes over.
     */
    private double newton(MotionEvent event, double end) {
        double lo = 0.0;
        double hi = end;
        double gLo = startG(event);
        double[] p = step.probe;
        double[] start = step.start;
        // First guess from the start state's own rate: exact for a linear switching function.
        double rate0 = event.dgdt(start[MotionIntegrator.POSITION], start[MotionIntegrator.SPEED],
                step.startAccelerationMps2);
        double t = rate0 != 0.0 ? -gLo / rate0 : 0.5 * end;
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
            double r = event.dgdt(p[MotionIntegrator.POSITION], p[MotionIntegrator.SPEED],
                    step.equation.acceleration(step.mode, p[MotionIntegrator.POSITION], p[MotionIntegrator.SPEED]));
            double next = r != 0.0 ? t - g / r : Double.NaN;
            if (Math.abs(next - t) <= TIME_ACCURACY_S || hi - lo <= TIME_ACCURACY_S) {
                return Double.isNaN(next) || next < lo || next > hi ? t : next;
            }
            t = next;
        }
        return Double.NaN;
    }
}
