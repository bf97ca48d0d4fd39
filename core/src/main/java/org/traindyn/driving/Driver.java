package org.traindyn.driving;

import org.apache.commons.math3.analysis.UnivariateFunction;
import org.apache.commons.math3.analysis.solvers.BrentSolver;
import org.traindyn.physics.Checks;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionEvent;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;

/**
 * The driving strategy of a fastest run, written once: full traction up to the allowed speed, hold
 * it (at full power on a climb where it cannot be held, braking on a fall that would exceed it),
 * brake at the last moment along the braking curve of every lower limit and of the stop point, and
 * stand exactly at the stop point. The running-time calculation and {@code TrainDynamics} both
 * drive with it, piece by piece: each {@link #drive} chooses the mode at the present state and
 * advances in it until the next event (a breakpoint, the limit reached, a braking curve met, the
 * stop point) or the time allowed.
 *
 * <p>Events are detectors with handlers ({@link MotionEvent}), located by root finding within the
 * step. Braking always follows the train's braking model; only the last piece to a fixed stop point
 * and the braking for a moving one are driven at a constant deceleration, so that the halt is exact,
 * and then never harder than the brakes allow. One driver serves many trains in turn; not
 * thread-safe; allocation-free.
 */
public final class Driver {

    private static final double EPS_SPEED = 1e-9;
    /** A train braking for a target goes on while braking now would meet it this close, relative to the distance. */
    private static final double COMMITMENT_BAND = 1e-3;
    /** ... or this close, m. */
    private static final double COMMITMENT_BAND_M = 0.01;
    /** A host that keeps one acceleration per period stops braking for a stop once it needs less than this share. */
    private static final double RELEASE_FRACTION = 0.5;
    /** A train begins braking for a stop point that moves once its braking point is this close, s. */
    private static final double MOVING_LEAD_S = 0.1;
    /** The last piece to a stop begins when the brakes need this long to halt the train, s. */
    private static final double LANDING_S = 1.0;
    /** The last piece to a stop may ask this much more of the brakes than full braking at its start, relative. */
    private static final double LANDING_SLACK = 1e-6;

    private final MotionPropagator propagator;
    private final BrentSolver solver = new BrentSolver(1e-10);
    private final Piece piece = new Piece();
    private final double[] saved = new double[MotionIntegrator.STATE_SIZE];
    private final MotionEvent[] toLimit;
    private final MotionEvent[] brakingToLimit;
    private final MotionEvent[] watchCurves;
    private final MotionEvent[] onlyBreakpoints;
    private final UnivariateFunction envelopeMinusSpeed;

    private Course course;
    private double nextM;
    private double limitMps;
    private double cruiseMps;

    /**
     * @param integrator the numerical method for the speeds
     */
    public Driver(MotionIntegrator integrator) {
        this.propagator = new MotionPropagator(Checks.notNull("integrator", integrator));
        MotionEvent breakpoint = MotionEvent.when("breakpoint", (s, v) -> s - nextM, (s, v, a) -> v, (e, y) -> {
            y[MotionIntegrator.POSITION] = nextM;
            piece.ending = Piece.Ending.BREAKPOINT;
            return MotionEvent.Action.RESET_STATE;
        });
        MotionEvent limit = MotionEvent.when("limit reached", (s, v) -> v - limitMps, (s, v, a) -> a, (e, y) -> {
            y[MotionIntegrator.SPEED] = limitMps;
            piece.ending = Piece.Ending.LIMIT_REACHED;
            return MotionEvent.Action.RESET_STATE;
        });
        MotionEvent brakingPoint = MotionEvent.when("braking point", (s, v) -> v - course.envelopeAt(s), null,
                (e, y) -> {
                    piece.ending = Piece.Ending.BRAKING_POINT;
                    return MotionEvent.Action.STOP;
                });
        this.toLimit = new MotionEvent[] {breakpoint, limit, brakingPoint};
        this.brakingToLimit = new MotionEvent[] {breakpoint, limit};
        this.watchCurves = new MotionEvent[] {breakpoint, brakingPoint};
        this.onlyBreakpoints = new MotionEvent[] {breakpoint};
        this.envelopeMinusSpeed = x -> course.envelopeAt(x) - cruiseMps;
    }

    /**
     * Drives one piece from a state.
     *
     * @param c the train's course (its stop point set)
     * @param y state {s (m), v (m/s), W (J)} on the course, advanced in place
     * @param speedCapMps the speed the driver is told not to exceed, m/s (+∞ for the fastest run;
     *                    0 to brake to a halt now)
     * @param maxDurationS the longest the piece may last, s, &gt; 0 (+∞: until an event; a cruise that
     *                     nothing ends then lasts for ever, its end position +∞)
     * @param stepS the longest integration step, s, &gt; 0
     * @return the piece (the driver's own object, overwritten by the next drive)
     */
    public Piece drive(Course c, double[] y, double speedCapMps, double maxDurationS, double stepS) {
        this.course = c;
        double s = c.snapToBreakpoint(y[MotionIntegrator.POSITION]);
        y[MotionIntegrator.POSITION] = s;
        double v = Math.max(0.0, y[MotionIntegrator.SPEED]);
        y[MotionIntegrator.SPEED] = v;
        piece.begin(s, v);
        c.locate(s);
        nextM = c.nextBreakpointAfter(s);
        double limit = Math.min(c.limitAt(s), speedCapMps);
        double h = Math.min(stepS, maxDurationS);
        double stop = c.stopM();
        if (stop - s <= 1e-9 * Math.max(1.0, Math.abs(s))) {
            c.release();
            return v == 0.0 ? stand(y, maxDurationS) : brakeToHalt(y, h);
        }
        if (c.committedTo() == Course.BRAKING_FOR_STOP) {
            if (v > 0.0 && stillBrakingForStop(s, v)) {
                return brakeForStop(y, maxDurationS, h);
            }
            c.release();
        } else if (c.committedTo() == Course.BRAKING_FOR_LIMIT) {
            BrakingCurve curve = c.committedLimit();
            if (s < curve.targetM() - 1e-9 && v > 0.0 && onOrAbove(curve, s, v, -c.brakingAccelerationMps2(s, v))) {
                return brakeForLimit(y, curve, h);
            }
            c.release();
        }
        if (v > 0.0 && (v >= c.envelopeAt(s) - EPS_SPEED || nearMovingBrakingPoint(s, v))) {
            if (c.stopGoverns(s) || nearMovingBrakingPoint(s, v)) {
                c.commitToStop();
                return brakeForStop(y, maxDurationS, h);
            }
            BrakingCurve curve = c.governingLimitCurve(s);
            c.commitToLimit(curve);
            return brakeForLimit(y, curve, h);
        }
        if (v > limit + EPS_SPEED) {
            return brakeTo(y, limit, h);
        }
        if (v >= limit - EPS_SPEED) {
            if (limit <= 0.0) {
                y[MotionIntegrator.SPEED] = 0.0;
                return stand(y, maxDurationS);
            }
            y[MotionIntegrator.SPEED] = limit;
            piece.startSpeedMps = limit;
            return hold(y, limit, maxDurationS, h);
        }
        return accelerate(y, limit, h);
    }

    /**
     * Whether the braking point for a stop point that moves (the rear of the train ahead) lies less
     * than {@link #MOVING_LEAD_S} ahead. A follower at its braking distance behind a leader at the
     * same speed meets that point again at every plan, a hair further on: it begins braking now
     * (more gently than its brakes guarantee, since it is still below the curve) instead of
     * planning ever shorter cruises.
     */
    private boolean nearMovingBrakingPoint(double s, double v) {
        BrakingCurve curve = course.stopCurve();
        return curve != null && course.stopKind() != Course.StopKind.EXACT && v > 0.0
                && s + v * MOVING_LEAD_S < course.stopM() && v >= curve.speedAt(s + v * MOVING_LEAD_S) - EPS_SPEED;
    }

    /**
     * Whether a train that has begun braking for the stop point goes on: while it is on its braking
     * curve but for the drift of integration and of the host (a train braking for a point that has
     * moved away releases the brakes); a host that keeps one acceleration per period, until the
     * deceleration it needs falls below half of what the brakes guarantee.
     */
    private boolean stillBrakingForStop(double s, double v) {
        BrakingCurve curve = course.stopCurve();
        if (curve == null) {
            return false;
        }
        if (course.stopKind() == Course.StopKind.COARSE) {
            return v * v / (2.0 * (course.stopM() - s)) >= RELEASE_FRACTION * course.stopDecelerationMps2();
        }
        double decel = course.stopKind() == Course.StopKind.EXACT ? -course.brakingAccelerationMps2(s, v)
                : course.stopDecelerationMps2();
        return onOrAbove(curve, s, v, decel);
    }

    /**
     * On or above a braking curve, or so little below it that braking with {@code decelerationMps2}
     * now would meet the target within the commitment band (1 cm, or 0.1 % of the distance).
     */
    private static boolean onOrAbove(BrakingCurve curve, double s, double v, double decelerationMps2) {
        double vc = curve.speedAt(s);
        if (v >= vc) {
            return true;
        }
        double shortM = (vc * vc - v * v) / (2.0 * Math.max(decelerationMps2, 1e-6));
        return shortM <= Math.max(COMMITMENT_BAND_M, COMMITMENT_BAND * (curve.targetM() - s));
    }

    // ---------------------------------------------------------------- the modes

    private Piece stand(double[] y, double maxDurationS) {
        y[MotionIntegrator.SPEED] = 0.0;
        return finish(y, DrivingMode.STOPPED, maxDurationS, Piece.Ending.STANDING);
    }

    private Piece accelerate(double[] y, double limit, double h) {
        MotionEquation eq = course.equation();
        double s = y[MotionIntegrator.POSITION];
        if (y[MotionIntegrator.SPEED] == 0.0 && !(eq.acceleration(DrivingMode.ACCELERATING, s, 0.0) > 0.0)) {
            return finish(y, DrivingMode.ACCELERATING, 0.0, Piece.Ending.STALL);
        }
        limitMps = limit;
        double dt = integrate(DrivingMode.ACCELERATING, y, h, toLimit);
        if (propagator.lastEvent() == MotionEvent.HALT) {
            piece.ending = Piece.Ending.STALL;
        }
        return finish(y, DrivingMode.ACCELERATING, dt, piece.ending);
    }

    /** Holds the limit: exactly where the forces balance over the whole stretch, else by integration. */
    private Piece hold(double[] y, double limit, double maxDurationS, double h) {
        MotionEquation eq = course.equation();
        double s = y[MotionIntegrator.POSITION];
        double a0 = eq.acceleration(DrivingMode.CRUISING, s, limit);
        if (a0 > 0.0) {
            return finish(y, DrivingMode.CRUISING, 0.0, Piece.Ending.LIMIT_NOT_HELD);
        }
        if (a0 < 0.0) {
            // Full power cannot hold the speed on this climb: it falls until the climb eases.
            limitMps = limit;
            double dt = integrate(DrivingMode.ACCELERATING, y, h, toLimit);
            if (propagator.lastEvent() == MotionEvent.HALT) {
                piece.ending = Piece.Ending.STALL;
            }
            return finish(y, DrivingMode.ACCELERATING, dt, piece.ending);
        }
        double end = Math.min(nextM, s + limit * maxDurationS);
        course.limitTrackTo(nextM);
        double endCheck = Double.isInfinite(end) ? s : end;
        boolean balanced = eq.acceleration(DrivingMode.CRUISING, endCheck, limit) == 0.0;
        course.limitTrackTo(Double.POSITIVE_INFINITY);
        if (!balanced) {
            double dt = integrate(DrivingMode.CRUISING, y, h, watchCurves);
            if (y[MotionIntegrator.SPEED] > limit + EPS_SPEED) {
                piece.ending = Piece.Ending.LIMIT_NOT_HELD;
            }
            return finish(y, DrivingMode.CRUISING, dt, piece.ending);
        }
        return cruise(y, limit, end, maxDurationS);
    }

    /**
     * A cruise at constant speed where the forces balance is exact without integration: the train
     * runs to the next breakpoint, its braking point or the end of the time allowed. Traction is
     * linear in position between breakpoints (strip) or constant (point mass), so its mean is exact.
     */
    private Piece cruise(double[] y, double v, double end, double maxDurationS) {
        double s = y[MotionIntegrator.POSITION];
        double to = Math.min(nextM, end);
        Piece.Ending ending = to == nextM ? Piece.Ending.BREAKPOINT : Piece.Ending.TIME;
        double probe = Double.isInfinite(to) ? s + 1e7 : to - 1e-9 * Math.max(1.0, Math.abs(to));
        if (probe > s && course.envelopeAt(probe) < v) {
            cruiseMps = v;
            double sb = solver.solve(200, envelopeMinusSpeed, s, probe);
            if (sb < to) {
                to = sb;
                ending = Piece.Ending.BRAKING_POINT;
            }
        }
        if (Double.isInfinite(to) && Double.isInfinite(maxDurationS)) {
            // Nothing ahead ends the cruise and no time limit was given: it goes on for ever.
            y[MotionIntegrator.POSITION] = Double.POSITIVE_INFINITY;
            piece.constantAcceleration = true;
            return finish(y, DrivingMode.CRUISING, Double.POSITIVE_INFINITY, Piece.Ending.TIME);
        }
        double dt = Math.min((to - s) / v, maxDurationS);
        y[MotionIntegrator.POSITION] = ending == Piece.Ending.TIME ? s + v * dt : to;
        y[MotionIntegrator.WORK] += cruiseWorkJ(s, y[MotionIntegrator.POSITION], v);
        piece.constantAcceleration = true;
        return finish(y, DrivingMode.CRUISING, dt, ending);
    }

    /**
     * Traction work of a balanced cruise from a to b: traction equals the resistance where that is
     * positive, and the resistance is linear in position between breakpoints, so the integral of
     * its positive part is exact.
     */
    private double cruiseWorkJ(double a, double b, double v) {
        MotionEquation eq = course.equation();
        course.limitTrackTo(nextM);
        double ra = eq.resistanceN(a, v);
        double rb = eq.resistanceN(b, v);
        course.limitTrackTo(Double.POSITIVE_INFINITY);
        double length = b - a;
        if (ra >= 0.0 && rb >= 0.0) {
            return 0.5 * (ra + rb) * length;
        }
        if (ra <= 0.0 && rb <= 0.0) {
            return 0.0;
        }
        double p = Math.max(ra, rb);
        return 0.5 * p * p / (p - Math.min(ra, rb)) * length;
    }

    private Piece brakeTo(double[] y, double limit, double h) {
        limitMps = limit;
        double dt = integrate(DrivingMode.BRAKING, y, h, brakingToLimit);
        if (propagator.lastEvent() == MotionEvent.HALT) {
            piece.ending = Piece.Ending.HALT;
        }
        return finish(y, DrivingMode.BRAKING, dt, piece.ending);
    }

    private Piece brakeToHalt(double[] y, double h) {
        double dt = integrate(DrivingMode.BRAKING, y, h, onlyBreakpoints);
        if (propagator.lastEvent() == MotionEvent.HALT) {
            piece.ending = Piece.Ending.HALT;
        }
        return finish(y, DrivingMode.BRAKING, dt, piece.ending);
    }

    private Piece brakeForLimit(double[] y, BrakingCurve curve, double h) {
        double dt = integrate(DrivingMode.BRAKING, y, h, onlyBreakpoints);
        if (propagator.lastEvent() == MotionEvent.HALT) {
            piece.ending = Piece.Ending.HALT;
            course.release();
        } else if (y[MotionIntegrator.POSITION] >= curve.targetM() - 1e-9) {
            piece.ending = Piece.Ending.TARGET_REACHED;
            course.release();
        }
        return finish(y, DrivingMode.BRAKING, dt, piece.ending);
    }

    /**
     * Braking for the stop point with the brakes: when the halt (or the stop point) falls within
     * the next step, that last piece is driven at the constant deceleration that stands the train
     * exactly at the stop point, v²/(2·d), unless that asks more than the brakes give.
     */
    private Piece brakeForStop(double[] y, double maxDurationS, double h) {
        double s = y[MotionIntegrator.POSITION];
        double v = y[MotionIntegrator.SPEED];
        double d = course.stopM() - s;
        double landing = v * v / (2.0 * d);
        double full = -course.brakingAccelerationMps2(s, v);
        if (course.stopKind() != Course.StopKind.EXACT) {
            if (landing <= full * (1.0 + LANDING_SLACK)) {
                return land(y, Math.min(landing, full), maxDurationS);
            }
            return brakeToHalt(y, h);
        }
        // The last piece begins where the brakes would need about LANDING_S more to halt (at their
        // deceleration at rest here): at the same point of the curve whatever the step, so that
        // every user of the driver lands alike.
        double landingSpeed = -course.brakingAccelerationMps2(s, 0.0) * LANDING_S;
        if (v <= landingSpeed * (1.0 + 1e-12)) {
            if (landing <= full * (1.0 + LANDING_SLACK)) {
                return land(y, Math.min(landing, full), maxDurationS);
            }
            return brakeToHalt(y, h);
        }
        System.arraycopy(y, 0, saved, 0, saved.length);
        limitMps = landingSpeed;
        double dt = integrate(DrivingMode.BRAKING, y, h, brakingToLimit);
        boolean halted = propagator.lastEvent() == MotionEvent.HALT;
        boolean atStop = y[MotionIntegrator.POSITION] >= course.stopM() - 1e-9 * Math.max(1.0, Math.abs(s));
        if ((halted || atStop) && landing <= full * (1.0 + LANDING_SLACK)) {
            System.arraycopy(saved, 0, y, 0, saved.length);
            return land(y, Math.min(landing, full), maxDurationS);
        }
        if (halted) {
            piece.ending = Piece.Ending.HALT;
            course.release();
        } else if (piece.ending == Piece.Ending.LIMIT_REACHED) {
            piece.ending = Piece.Ending.TIME;
        }
        return finish(y, DrivingMode.BRAKING, dt, piece.ending);
    }

    /**
     * The last piece to the stop at a constant deceleration. Where standing exactly at the stop
     * would ask a hair more than the brakes give (rounding of positions near the halt, at most the
     * landing slack), the brakes' own deceleration is kept and the train stands that hair beyond.
     */
    private Piece land(double[] y, double decelerationMps2, double maxDurationS) {
        double s = y[MotionIntegrator.POSITION];
        double v = y[MotionIntegrator.SPEED];
        double stop = course.stopM();
        double reach = v * v / (2.0 * decelerationMps2);
        double t = v / decelerationMps2;
        piece.constantAcceleration = true;
        if (t <= maxDurationS) {
            y[MotionIntegrator.POSITION] = Math.max(stop, s + reach);
            y[MotionIntegrator.SPEED] = 0.0;
            course.release();
            return finish(y, DrivingMode.BRAKING, t, Piece.Ending.STOPPED_AT_STOP);
        }
        double v1 = Math.max(0.0, v - decelerationMps2 * maxDurationS);
        y[MotionIntegrator.POSITION] = s + 0.5 * (v + v1) * maxDurationS;
        y[MotionIntegrator.SPEED] = v1;
        return finish(y, DrivingMode.BRAKING, maxDurationS, Piece.Ending.TIME);
    }

    // ---------------------------------------------------------------- helpers

    private double integrate(DrivingMode mode, double[] y, double h, MotionEvent[] events) {
        course.limitTrackTo(nextM);
        try {
            return propagator.advance(course.equation(), mode, y, h, events);
        } finally {
            course.limitTrackTo(Double.POSITIVE_INFINITY);
        }
    }

    private Piece finish(double[] y, DrivingMode mode, double durationS, Piece.Ending ending) {
        piece.mode = mode;
        piece.durationS = durationS;
        piece.ending = ending;
        piece.endPositionM = y[MotionIntegrator.POSITION];
        piece.endSpeedMps = y[MotionIntegrator.SPEED];
        return piece;
    }
}
