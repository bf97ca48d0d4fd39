package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.ROOT_ACCURACY_M;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.BrentRootFinder;
import org.traindyn.physics.integration.MotionEvent;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;

/**
 * What every regime of the driver drives with: the course of the piece under way and its next breakpoint, the piece
 * being written, the events it watches, and the integration step that advances the train in one mode. One per
 * {@link Driver}; its drive sets the course at the start of each piece ({@link #begin}). Not thread-safe.
 */
final class Cab {

    final MotionPropagator propagator;
    /** Braking points and positions on a braking curve, m. */
    final BrentRootFinder solver = new BrentRootFinder(ROOT_ACCURACY_M);
    final Piece piece = new Piece();

    final BreakpointDetector breakpoint = new BreakpointDetector(new ReachBreakpoint(piece));
    final TargetSpeedDetector limitReached = new TargetSpeedDetector("limit reached",
            new ReachTargetSpeed(piece, Piece.Ending.LIMIT_REACHED));
    // The tractive effort is linear between the points of its table: its slope jumps at each, and a Runge–Kutta step
    // across one loses its order (an error of h³ times the jump, up to centimetres a step). Steps under traction end
    // at the table's speeds, as they end at changes of the track.
    final TargetSpeedDetector cornerBelow;
    final TargetSpeedDetector cornerAbove;
    final BrakingPointDetector brakingPoint;
    final LeadBrakingPointDetector leadBrakingPoint;

    /** Full traction: the limit, the braking curves, the corners of the tractive effort, and a lead's braking point. */
    final MotionEvent[] toLimit;
    /** Braking to a speed (a lower limit, a curve's target speed, where the landing begins). */
    final MotionEvent[] brakingToLimit;
    /** Holding the speed by integration: the braking curves. */
    final MotionEvent[] watchCurves;
    /** Braking to a halt. */
    final MotionEvent[] onlyBreakpoints;

    /**
     * Braking in closed form where the forces have one, for a driver that follows the closed forms
     * ({@link Driver#followingClosedForms}); null otherwise: the regimes then integrate, step by step.
     */
    final ClosedFormBraking exactBraking;

    /** The course of the piece under way. */
    Course course;
    /** The next breakpoint of the course ahead of where the piece began, m: every step ends there at the latest. */
    double nextM;
    /** Whether the last advance (a step, or a piece in closed form) ended at a halt. */
    private boolean halted;

    /**
     * @param integrator the numerical method for the speeds
     * @param closedForms whether the regimes follow the closed forms where the forces have them
     */
    Cab(MotionIntegrator integrator, boolean closedForms) {
        this.propagator = new MotionPropagator(integrator);
        this.exactBraking = closedForms ? new ClosedFormBraking(this) : null;
        ReachTargetSpeed reachCorner = new ReachTargetSpeed(piece, Piece.Ending.EFFORT_CORNER);
        this.cornerBelow = new TargetSpeedDetector("tractive-effort corner below", reachCorner);
        this.cornerAbove = new TargetSpeedDetector("tractive-effort corner above", reachCorner);
        ReachBrakingPoint reachBrakingPoint = new ReachBrakingPoint(piece);
        this.brakingPoint = new BrakingPointDetector(reachBrakingPoint);
        this.leadBrakingPoint = new LeadBrakingPointDetector(reachBrakingPoint);
        this.toLimit = new MotionEvent[] {breakpoint, limitReached, brakingPoint, cornerBelow, cornerAbove,
            leadBrakingPoint};
        this.brakingToLimit = new MotionEvent[] {breakpoint, limitReached};
        this.watchCurves = new MotionEvent[] {breakpoint, brakingPoint};
        this.onlyBreakpoints = new MotionEvent[] {breakpoint};
    }

    /**
     * Sets the course and the next breakpoint of a piece about to be driven, and re-arms the detectors that read them.
     *
     * @param c the train's course
     * @param nextBreakpointM the next breakpoint ahead, m
     */
    void begin(Course c, double nextBreakpointM) {
        this.course = c;
        this.nextM = nextBreakpointM;
        breakpoint.rearm(nextBreakpointM);
        brakingPoint.rearm(c);
        leadBrakingPoint.rearm(c);
    }

    /** @return whether the last step (or piece in closed form) ended at a halt */
    boolean halted() {
        return halted;
    }

    /** Records whether a piece followed in closed form ended at a halt. */
    void haltedInClosedForm(boolean atRest) {
        halted = atRest;
    }

    /** @return whether the regimes follow the closed forms themselves where the forces have them */
    boolean exact() {
        return exactBraking != null;
    }

    /**
     * Full service braking until the speed reaches a target (from above), the next breakpoint, a halt or the time
     * allowed: in closed form where it has one ({@link ClosedFormBraking}), else one integration step with the
     * events given (the limit-reached detector re-armed with the target).
     *
     * @param y state, advanced in place
     * @param targetMps the speed to brake to, m/s (NaN: none; +∞ never reached)
     * @param maxDurationS the longest the piece may last, s
     * @param h the integration step, s
     * @param events what the integration watches (the breakpoint, and the limit reached if a target is given)
     * @param curve the braking curve the train brakes along, or null: along a curve integrated in distance (the
     *              braking model's own shape) a piece in closed form lasts one step at most, so that putting the
     *              train back on the curve ({@link Braking#keepOnCurve}) moves it by the curve's own error over one
     *              step, as after an integration step
     * @return the time advanced, s
     */
    double brake(double[] y, double targetMps, double maxDurationS, double h, MotionEvent[] events,
                 BrakingCurve curve) {
        if (exactBraking != null) {
            boolean numeric = curve != null && !(curve instanceof BrakingCurve.Analytic);
            double dt = exactBraking.brake(y, targetMps, numeric ? Math.min(maxDurationS, h) : maxDurationS, h);
            if (!Double.isNaN(dt)) {
                return dt;
            }
        }
        if (!Double.isNaN(targetMps)) {
            limitReached.rearm(targetMps);
        }
        return integrate(DrivingMode.BRAKING, y, h, events);
    }

    /**
     * One integration step in a mode, the events watched. The step is no longer than the time constant of
     * the speed, 1/|∂a/∂v| (for trains tens of seconds; for a light vehicle with a steep tractive effort or
     * a large Davis C perhaps milliseconds): beyond it every explicit method is inaccurate and, from about
     * twice it, unstable (Euler at 2, RK4 at 2.8), and a train crawling up a climb at its balancing speed,
     * or braking against a large resistance, would oscillate until it seemed to stall or to halt. Nor does
     * it change the speed by more than half of itself or 5 cm/s: a long step from rest, or of a train
     * crawling up a climb at walking pace, would evaluate the forces at speeds the train never reaches
     * (below zero, or on the far side of several points of a tractive-effort table).
     */
    double integrate(DrivingMode mode, double[] y, double h, MotionEvent[] events) {
        return integrateFrom(mode, y, h, events, Double.NaN, Double.NaN, Double.NaN);
    }

    /**
     * As {@link #integrate(DrivingMode, double[], double, MotionEvent[])}, the forces at the state known if the
     * caller has just found them (NaN if not: found here): its acceleration, the tractive effort with it and ∂a/∂v
     * ({@link StepCap#speedRate}). They cap the step and start it, so that each is evaluated once.
     */
    double integrateFrom(DrivingMode mode, double[] y, double h, MotionEvent[] events, double a, double traction,
                         double rate) {
        course.limitTrackTo(nextM);
        try {
            MotionEquation eq = course.equation();
            double s = y[MotionIntegrator.POSITION];
            double v = y[MotionIntegrator.SPEED];
            if (Double.isNaN(a)) {
                a = eq.acceleration(mode, s, v);
                traction = eq.lastTractionN();
                rate = StepCap.speedRate(eq, mode, s, v, a);
            }
            double capped = Math.min(h, StepCap.stepCapS(propagator.integrator(), eq, mode, s, v,
                    course.forcesChangeAlongPieces() ? nextM : Double.NaN, a, rate));
            double dt = propagator.advance(eq, mode, y, capped, a, traction, events);
            halted = propagator.lastEvent() == MotionEvent.HALT;
            return dt;
        } finally {
            course.limitTrackTo(Double.POSITIVE_INFINITY);
        }
    }

    /** Writes the piece that ends at a state. */
    Piece finish(double[] y, DrivingMode mode, double durationS, Piece.Ending ending) {
        // A piece that ends within rounding of a breakpoint (an event at the target speed a nanometre short of
        // a lower limit) ends at it: where the next piece begins, and on the side of it the train runs on.
        y[MotionIntegrator.POSITION] = course.snapToBreakpoint(y[MotionIntegrator.POSITION]);
        piece.mode = mode;
        piece.durationS = durationS;
        piece.ending = ending;
        piece.endPositionM = y[MotionIntegrator.POSITION];
        piece.endSpeedMps = y[MotionIntegrator.SPEED];
        return piece;
    }
}
