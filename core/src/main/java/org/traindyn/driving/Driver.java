package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.SPEED_EPS_MPS;
import static org.traindyn.driving.DrivingTolerances.TARGET_MARGIN_M;

import org.traindyn.physics.Checks;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.ClosedFormIntegrator;
import org.traindyn.physics.integration.MotionIntegrator;

/**
 * The driving strategy of a fastest run, written once: full traction up to the allowed speed, hold
 * it (at full power on a climb where it cannot be held, braking on a fall that would exceed it),
 * brake at the last moment along the braking curve of every lower limit and of the stop point, and
 * stand exactly at the stop point. The running-time calculation and {@code TrainDynamics} both
 * drive with it, piece by piece: each {@link #drive} chooses the mode at the present state and
 * advances in it until the next event (a breakpoint, the limit reached, a braking curve met, the
 * stop point) or the time allowed.
 *
 * <p>This class is the choice of the mode; each regime is a class of its own (package-private): {@code Traction}
 * and {@code Cruise}, {@code BalancedCreep}, {@code BrakingCommitment}, {@code Braking}, {@code SettledBraking} and
 * {@code Landing}, {@code MovingBlockFollowing}. Events are named detectors with handlers (see {@code Cab}), located
 * by root finding within the step. Braking always follows the train's braking model; only the last piece to a fixed
 * stop point and the braking for a moving one are driven at a constant deceleration, so that the halt is exact, and
 * then never harder than the brakes allow. One driver serves many trains in turn; not thread-safe; allocation-free.
 *
 * <p>It serves the engine: model authors use {@code TrainDynamics} or {@code RunningTimeCalculator}.
 */
public final class Driver {

    /**
     * The slowest a train runs under full traction, m/s (1 cm/s): a train below it that full power cannot bring to it
     * within {@link #CRAWL_TIME_S} has stalled. For the engine's refusals and their checks.
     */
    public static final double CRAWL_MPS = DrivingTolerances.CRAWL_MPS;
    /** The time full traction is given to reach {@link #CRAWL_MPS} from where the train is, s (an hour). */
    public static final double CRAWL_TIME_S = DrivingTolerances.CRAWL_TIME_S;
    /**
     * A train that full traction cannot start where it stands, within this of a change of the track beyond which it
     * can (and before the next stop), starts over the change, m (1 cm; issue 26).
     */
    public static final double START_OVER_CHANGE_M = DrivingTolerances.START_OVER_CHANGE_M;

    private final Cab cab;
    private final Traction traction;
    private final BrakingCommitment commitment;
    private final Braking braking;
    private final Landing landing;

    /**
     * A driver that integrates every piece step by step, for the engine.
     *
     * @param integrator the numerical method for the speeds
     */
    public Driver(MotionIntegrator integrator) {
        this(integrator, false);
    }

    private Driver(MotionIntegrator integrator, boolean closedForms) {
        this.cab = new Cab(Checks.notNull("integrator", integrator), closedForms);
        this.braking = new Braking(cab);
        this.landing = new Landing(cab, braking, new SettledBraking(cab));
        this.commitment = new BrakingCommitment(cab, braking, landing);
        this.traction = new Traction(cab, new Cruise(cab, commitment), new BalancedCreep(cab));
    }

    /**
     * A driver that follows the motion's closed forms wherever the forces have them (a tabulated tractive effort, a
     * quadratic resistance, a constant deceleration or braking force, the track the same along each stretch), for
     * the engine: the same strategy, each piece driven to its next event at once rather than step by step, every
     * event at its closed-form time (the limit, t(v); a breakpoint, t(s); the braking envelope met; a stall), run
     * through the tractive-effort table's points and through changes of gradient alone; the {@link Piece} says what
     * it followed ({@link Piece#closedFormParts}). Where the forces have no closed form it integrates with the
     * method given, as {@link #Driver(MotionIntegrator)} does ({@link ClosedFormIntegrator} is exact wherever it can
     * be, RK4 elsewhere).
     *
     * @param integrator the numerical method where the motion has no closed form
     * @return the driver
     */
    public static Driver followingClosedForms(MotionIntegrator integrator) {
        return new Driver(integrator, true);
    }

    /**
     * Drives one piece from a state, for the engine.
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
        double s = c.snapToBreakpoint(y[MotionIntegrator.POSITION]);
        y[MotionIntegrator.POSITION] = s;
        double v = Math.max(0.0, y[MotionIntegrator.SPEED]);
        y[MotionIntegrator.SPEED] = v;
        Piece piece = cab.piece;
        piece.begin(s, v);
        c.locate(s);
        cab.begin(c, c.nextBreakpointAfter(s));
        double limit = Math.min(c.limitAt(s), speedCapMps);
        double h = Math.min(stepS, maxDurationS);
        double stop = c.stopM();
        if (stop - s <= Course.rounding(stop)) {
            c.release();
            return v == 0.0 ? stand(y, maxDurationS) : braking.brakeToHalt(y, maxDurationS, h);
        }
        if (c.isLanding() && v > 0.0) {
            // The last piece to the stop goes on at the deceleration it began with (the same v²/(2·d)).
            return landing.land(y, Landing.landingOnFrom(c, s, v, stop), maxDurationS);
        }
        if (c.committedTo() == Course.BRAKING_FOR_STOP) {
            if (v > 0.0 && commitment.stillBrakingForStop(s, v)) {
                return landing.brakeForStop(y, maxDurationS, h);
            }
            c.release();
        } else if (c.committedTo() == Course.BRAKING_FOR_LIMIT) {
            BrakingCurve curve = c.committedLimit();
            if (s < curve.targetM() - TARGET_MARGIN_M && v > 0.0
                    && BrakingCommitment.onOrAbove(curve, s, v, -c.brakingAccelerationMps2(s, v))) {
                return braking.brakeForLimit(y, curve, maxDurationS, h);
            }
            c.release();
        }
        // The envelope is read a rounding of positions ahead as well: near a stop it falls by a/v per metre, and where
        // chainages are thousands of kilometres a braking point is located only to the resolution of positions, so
        // that the train may stand that much before it, a hair short of the curve, and accelerate for no distance
        // again and again before it met the curve.
        if (v > 0.0 && v < limit - SPEED_EPS_MPS && MovingBlockFollowing.onLeadCurve(c, s, v)
                && v < Math.min(c.envelopeAt(s), c.envelopeAt(s + Course.rounding(s))) - SPEED_EPS_MPS) {
            return traction.hold(y, v, maxDurationS, h);
        }
        if (v > 0.0 && (v >= Math.min(c.envelopeAt(s), c.envelopeAt(s + Course.rounding(s))) - SPEED_EPS_MPS
                || MovingBlockFollowing.nearBrakingPoint(c, s, v))) {
            if (MovingBlockFollowing.nearBrakingPoint(c, s, v)) {
                c.commitToStop();
                return landing.brakeForStop(y, maxDurationS, h);
            }
            return commitment.startBraking(y, maxDurationS, h);
        }
        if (v > limit + SPEED_EPS_MPS) {
            return braking.brakeTo(y, limit, maxDurationS, h);
        }
        if (v >= limit - SPEED_EPS_MPS) {
            if (limit <= 0.0) {
                y[MotionIntegrator.SPEED] = 0.0;
                return stand(y, maxDurationS);
            }
            y[MotionIntegrator.SPEED] = limit;
            piece.startSpeedMps = limit;
            return traction.hold(y, limit, maxDurationS, h);
        }
        return traction.accelerate(y, limit, maxDurationS, h);
    }

    private Piece stand(double[] y, double maxDurationS) {
        y[MotionIntegrator.SPEED] = 0.0;
        return cab.finish(y, DrivingMode.STOPPED, maxDurationS, Piece.Ending.STANDING);
    }

    /**
     * Whether a plan from a state would begin with a cruise at its speed that lasts for a run, for the engine: a
     * follower whose lead is set on the course, uncommitted, below its braking curves, with no breakpoint of the
     * course within the run at that speed, and either below its limit on the curve of its lead (see
     * {@code MovingBlockFollowing.onLeadCurve}) or at its limit with its braking point more than the lead's run ahead.
     *
     * @param c the train's course, its stop point and lead set
     * @param positionM head position on the course, m
     * @param speedMps speed, m/s
     * @param speedCapMps the speed the driver is told not to exceed, m/s
     * @param runS how long the cruise must last, s
     * @return true if {@link #drive} would hold that speed for the run
     */
    public boolean holdsOnMovingLeadCurve(Course c, double positionM, double speedMps, double speedCapMps,
                                          double runS) {
        return MovingBlockFollowing.holdsOnLeadCurve(c, positionM, speedMps, speedCapMps, runS);
    }

    /**
     * Whether a train at full traction below {@link #CRAWL_MPS} has stalled, for the engine and its checks: at that
     * speed it slows where it is, or its acceleration (the larger of its present one and the one at that speed)
     * would not bring it there within {@link #CRAWL_TIME_S}.
     *
     * @param eq the forces, the track read on the side the train runs on
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @param accelerationMps2 the acceleration at full traction at that speed, m/s²
     * @return whether it crawls slower than any railway runs
     */
    public static boolean crawls(MotionEquation eq, double positionM, double speedMps, double accelerationMps2) {
        return Traction.crawls(eq, positionM, speedMps, accelerationMps2);
    }

    /**
     * The longest integration step a state allows, for the engine and its checks: as the method asks for it
     * ({@link MotionIntegrator#stepCapS}) from the time constants of the motion (the speed's, 1/|∂a/∂v|; the
     * position's, 1/√|∂a/∂s|, where the forces change along the track within a piece) and the time to change the
     * speed by the larger of 5 cm/s and half of itself.
     *
     * @param integrator the method
     * @param eq the forces, the track read on the step's side of the next breakpoint
     * @param mode what the driver does
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @param nextBreakpointM the next change of the track ahead, m (the step ends there at the latest); NaN
     *                        where the forces do not change between changes of the track (the point mass)
     * @return the cap, s (+∞ if nothing binds)
     */
    public static double stepCapS(MotionIntegrator integrator, MotionEquation eq, DrivingMode mode, double positionM,
                                  double speedMps, double nextBreakpointM) {
        double a = eq.acceleration(mode, positionM, speedMps);
        return StepCap.stepCapS(integrator, eq, mode, positionM, speedMps, nextBreakpointM, a,
                StepCap.speedRate(eq, mode, positionM, speedMps, a));
    }
}
