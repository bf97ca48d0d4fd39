package org.traindyn.driving;

/**
 * The tolerances of the driving strategy, each with its unit and why it is what it is. A share is relative to the
 * quantity named (dimensionless). They are constants of the strategy, not settings: every figure the tests and the
 * reference runs print depends on them.
 */
final class DrivingTolerances {

    // ---------------------------------------------------------------- speeds and positions compared

    /** Speeds this close are the same, m/s: a limit reached by an event is met to far better than this. */
    static final double SPEED_EPS_MPS = 1e-9;
    /**
     * A braking for a lower limit ends this short of its start, m: a train a nanometre before it has reached it (the
     * position is snapped to the breakpoint at the end of the piece).
     */
    static final double TARGET_MARGIN_M = 1e-9;
    /**
     * A speed this little above a braking curve's, or the landing's, as a share, is on it: the rounding of the
     * curve's own evaluation, so that a train put on it is not found above it again.
     */
    static final double ROUNDING_SHARE = 1e-12;

    // ---------------------------------------------------------------- braking: commitment and release

    /**
     * A train this little above the last piece of a stop's braking curve, as a share of the speed, is on it: a
     * braking point found to 1e-10 s is a few parts in 10^9 of a low speed (see {@link #LOCATION_ROUNDINGS}).
     */
    static final double LOCATION_SLACK = 1e-7;
    /**
     * ... and by as many roundings of its position over the distance to go: a position is known to 8 ulps, and a
     * braking point found by Brent's method to 1e-14 of the chainage, a part in 10^5 of a millimetre to go at
     * thousands of kilometres.
     */
    static final double LOCATION_ROUNDINGS = 16.0;
    /** A train braking for a target goes on while braking now would meet it this close, as a share of the distance. */
    static final double COMMITMENT_BAND = 1e-3;
    /** ... or this close, m. */
    static final double COMMITMENT_BAND_M = 0.01;
    /**
     * ... and no further below the curve's speed than this share of it: where the brakes barely beat a fall the
     * distance band is met at half the curve's speed, and braking on would halt the train short of its target.
     */
    static final double COMMITMENT_SPEED_BAND = 0.01;
    /**
     * The least deceleration a commitment is judged with, m/s²: where the brakes barely beat the fall the distance
     * braking needs is finite all the same.
     */
    static final double COMMITMENT_DECELERATION_MPS2 = 1e-6;
    /**
     * A host that keeps one acceleration per period stops braking for a stop once it needs less than this share of
     * what the brakes guarantee: it is then too far below the curve to follow it.
     */
    static final double RELEASE_FRACTION = 0.5;
    /**
     * A landing under way may ask the brakes for more than they give by this many roundings of the stop's position
     * over the distance left, and brakes at what they give instead: a millimetre to go at 6.5 km is known to a part
     * in 10^9 (an ulp of position was 1.2e-9 m/s² too much at 2 cm/s).
     */
    static final double LANDING_ROUNDINGS = 4.0;
    /**
     * Full braking along a settled braking curve: the curve flat to this share of the speed, and the brakes balancing
     * the fall to it; a piece so flat runs at constant speed in one piece.
     */
    static final double SETTLED = 1e-9;

    // ---------------------------------------------------------------- following on moving block

    /**
     * A train begins braking for a stop point that moves once its braking point is this close, s: a follower on
     * moving block ({@link Course.StopKind#MOVING}) whose lead is not set ({@link Course#setMovingLeadS}; the
     * dynamics sets it to the time to the next calculation once the period is known), half a second.
     */
    static final double MOVING_LEAD_S = 0.5;
    /** See {@link #MOVING_LEAD_S}: for a host that keeps one acceleration per period, s. */
    static final double COARSE_LEAD_S = 0.1;
    /**
     * A follower this close in speed to the curve of its lead, as a share of its speed, is on it and holds its speed:
     * a leader that ran a little faster than it over the period leaves it 1e-8 to 1e-2 of its speed below the curve,
     * and half of its plans were accelerations of under 10 ms to gain a few mm/s (the SUMO scenario: 1e-6 of the
     * speed 5.5 s of thread CPU, 1e-4 4.2 s, 1e-3 3.5 s; the last exit 20,741, 20,742 and 20,747 s). A
     * ten-thousandth (3 mm/s at 30 m/s) is not worth full traction.
     */
    static final double LEAD_CURVE_BAND = 1e-4;

    // ---------------------------------------------------------------- traction

    /**
     * At full traction a train within this share of its balancing speed (its acceleration times the time constant)
     * runs on at constant speed: its speed no longer changes to the resolution of the step.
     */
    static final double BALANCE = 1e-9;
    /**
     * The slowest a train runs under full traction, m/s (1 cm/s, 36 m/h): a train below it that at full power cannot
     * exceed it where it is (it slows there at this speed), or could not reach it within {@link #CRAWL_TIME_S}, has
     * stalled. Its balancing speed on the climb is a creep no railway runs at, and integrating it would take work
     * without bound (a balancing speed of 1e-9 m/s: 10^8 steps for less than a millimetre).
     */
    static final double CRAWL_MPS = 0.01;
    /**
     * Speeds between the train's and {@link #CRAWL_MPS} at which full traction must accelerate it: a tractive effort
     * of many points may balance below the crawl speed and accelerate again above.
     */
    static final int CRAWL_SAMPLES = 32;
    /** See {@link #CRAWL_MPS}: the time full traction is given to reach that speed from where the train is, s. */
    static final double CRAWL_TIME_S = 3600.0;
    /**
     * A train that full traction cannot start where it stands, within this of a change of the track beyond which it
     * can, starts over the change, m (1 cm): the point mass carries the whole train at its head, and a stop a
     * fraction of a millimetre before the end of a climb (a chainage's rounding) would otherwise stall a train whose
     * full effort accelerates it at 0.2-0.6 m/s² beyond (issue 26). The stretch up to the change is run at the
     * acceleration found beyond it, from rest or from a speed it could have reached so ({@code Traction}).
     */
    static final double START_OVER_CHANGE_M = 0.01;
    /** A step under traction whose end contradicts the forces is taken again shorter at most this often. */
    static final int MAX_RETRIES = 12;
    /** ... each time this share as long: twelve retries reach 6e-8 of the step. */
    static final double RETRY_SHARE = 0.25;
    /**
     * A step under full power reaches at most this many times as far as the next corner of the tractive effort: its
     * end is beyond the corner, so the crossing is located, and its stages do not read the slope far beyond it.
     */
    static final double CORNER_REACH = 1.5;

    // ---------------------------------------------------------------- the balanced creep

    /** A balanced creep where the step is at least this many time constants: shorter, integration is cheap. */
    static final double STIFFNESS_FOR_CREEP = 4.0;
    /** ... and the train within this share of its balancing speed. */
    static final double CREEP_BALANCE = 1e-6;
    /** ... its time by Simpson's rule on 2 and 4 intervals agreeing to this share. */
    static final double CREEP_QUADRATURE = 1e-8;
    /**
     * ... over at most this many steps' distance at a time (halved where the quadrature asks): a creep of 1 cm/s over
     * 100 km is 10^7 s, and pieces of one step would be hundreds of thousands.
     */
    static final double CREEP_STEPS = 64.0;
    /** ... and every braking curve above the creep by this factor: a creep never runs into a braking point. */
    static final double CREEP_CLEARANCE = 1.01;
    /**
     * How far a balanced creep keeps from a corner of the tractive effort, as a share of the speed: a few roundings
     * of the speed, since the balance is found and checked within the segment of the table only.
     */
    static final double CORNER_MARGIN = 1e-12;
    /** Newton's method on the balancing speed stops once the acceleration is this share of its rate times the speed. */
    static final double BALANCE_NEWTON = 1e-12;

    // ---------------------------------------------------------------- differences and root finding

    /** The step of the difference that reads ∂a/∂v: this share of the speed, or this many m/s below 1 m/s. */
    static final double SPEED_DIFFERENCE = 1e-6;
    /** The step of the difference that reads how the forces change along the track, m. */
    static final double POSITION_DIFFERENCE_M = 1e-3;
    /**
     * The forces are read along the track only over more than this many roundings of the position: over fewer the
     * difference is rounding, not the track.
     */
    static final double POSITION_DIFFERENCE_ROUNDINGS = 1e3;
    /**
     * A step changes the speed by at most half of itself, or this much at low speed, m/s: a long step from rest
     * would evaluate the forces at speeds the train never reaches.
     */
    static final double MIN_SPEED_CHANGE_MPS = 0.05;
    /** Braking points and positions on a curve are found by Brent's method to this accuracy, m. */
    static final double ROOT_ACCURACY_M = 1e-10;
    /** ... in at most this many evaluations. */
    static final int ROOT_EVALUATIONS = 200;
    /** A cruise with nothing ahead looks for a braking point this far on, m (10,000 km: beyond any line). */
    static final double FAR_PROBE_M = 1e7;

    private DrivingTolerances() {
    }
}
