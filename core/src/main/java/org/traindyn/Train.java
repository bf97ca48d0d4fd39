package org.traindyn;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import org.traindyn.dispatch.DispatchedTrain;
import org.traindyn.dispatch.MovementAuthority;
import org.traindyn.dispatch.RunningTrain;
import org.traindyn.kernel.Event;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackPosition;
import org.traindyn.network.TrackRoute;
import org.traindyn.physics.motion.MotionChain;
import org.traindyn.physics.motion.MotionPiece;

/**
 * A train agent that moves the AnyLogic way: it accelerates at a constant rate to its cruise speed,
 * holds it, and brakes at a constant rate so as to stand exactly at its stop target or a safety
 * margin behind the tail of the train ahead. Its motion is a sequence of closed-form
 * constant-acceleration pieces, so its position and speed are exact functions of the model time;
 * kernel events fall exactly on reaching the cruise speed, the braking point and the halt.
 *
 * <p>The train lies on its route from head to tail and occupies those tracks in its model's
 * {@link org.traindyn.dispatch.NetworkOccupancy}. Units: metres, seconds, m/s, m/s².
 */
public class Train implements DispatchedTrain {

    /**
     * A train standing this close to its stop target has arrived, m: stops are exact to 1e-12 m, and a train held
     * short of its target (by the train ahead, the end of its authority) has not arrived, however near it stands.
     */
    public static final double ARRIVAL_TOLERANCE_M = 1e-6;
    private static final double EPS_M = 1e-6;

    private final RailModel model;
    private final String name;
    private final double lengthM;
    /** Cruise speed of AnyLogic's TrainMoveTo by default, m/s. */
    public static final double DEFAULT_CRUISE_SPEED_MPS = 60.0 / 3.6;
    private double cruiseMps = Double.NaN;
    private double moveCruiseMps = DEFAULT_CRUISE_SPEED_MPS;
    private double accelerationMps2 = 1.0;
    private double decelerationMps2 = 1.0;

    /** The route it runs on (it includes the tracks under the tail). */
    TrackRoute route;
    /** The piece of motion it runs now. */
    Motion motion;
    /** The piece the dynamics last commanded, reused for every command. */
    private final Motion hostMotion = Motion.standing(0.0, 0.0);
    private boolean onNetwork;
    private double stopTargetM = Double.POSITIVE_INFINITY;
    private double targetM = Double.NaN;
    private boolean stopsAtTarget;
    /** What to do once the move under way arrives; null while no move is under way. */
    Runnable onArrival;
    /** Planned at constant rates, or by the dynamics (see {@link #drivenByDynamics(boolean)}). */
    private MotionPlanning planning = new MotionPlanning.ConstantRates();
    private final Event milestone;
    /** How far along its route the track is reserved for it, and the release of what lies behind its rear. */
    private final MovementAuthority authority;

    /**
     * Creates a train that is not yet on the network.
     *
     * @param model the rail model it will run in
     * @param name its name, for messages
     * @param lengthM its length, m, &gt; 0
     */
    public Train(RailModel model, String name, double lengthM) {
        this.model = Objects.requireNonNull(model, "model");
        this.name = Objects.requireNonNull(name, "name");
        this.lengthM = positive("length (m)", lengthM);
        // A subclass, not a lambda: one object less a train.
        this.milestone = new Event(model.simulation()) {
            @Override
            protected void actions() {
                milestoneReached();
            }
        };
        this.authority = new MovementAuthority(model.dispatcher(), this, new Running());
    }

    // ---------------------------------------------------------------- settings

    /** @return its movement authority: how far along its route the track is reserved for it */
    @Override
    public MovementAuthority getMovementAuthority() {
        return authority;
    }

    /** @return the name */
    public String getName() {
        return name;
    }

    /** @return the rail model */
    public RailModel getModel() {
        return model;
    }

    /** @return the length, m */
    public double getLengthM() {
        return lengthM;
    }

    /**
     * The speed a move runs at when its block gives none: the one set with
     * {@link #setCruiseSpeedMps}, else {@link #defaultCruiseSpeedMps()}. A move never changes it.
     *
     * @return cruise speed, m/s
     */
    public double getCruiseSpeedMps() {
        return Double.isNaN(cruiseMps) ? defaultCruiseSpeedMps() : cruiseMps;
    }

    /**
     * The cruise speed of a train whose own was never set: AnyLogic's 60 km/h for a plain train,
     * the maximum speed for a train that knows its characteristics.
     *
     * @return cruise speed, m/s
     */
    protected double defaultCruiseSpeedMps() {
        return DEFAULT_CRUISE_SPEED_MPS;
    }

    /** @return the cruise speed of the move under way (or of the last one), m/s */
    public double getMoveCruiseSpeedMps() {
        return moveCruiseMps;
    }

    /**
     * Sets the train's own cruise speed, and that of the move under way (a running train re-plans at once).
     *
     * @param speedMps cruise speed, m/s, &gt; 0
     */
    public void setCruiseSpeedMps(double speedMps) {
        this.cruiseMps = positive("cruise speed (m/s)", speedMps);
        this.moveCruiseMps = cruiseMps;
        if (onNetwork) {
            changed();
        }
    }

    /** @return the constant acceleration used to reach the cruise speed, m/s² */
    public double getAccelerationMps2() {
        return accelerationMps2;
    }

    /** @param mps2 constant acceleration, m/s², &gt; 0 */
    public void setAccelerationMps2(double mps2) {
        this.accelerationMps2 = positive("acceleration (m/s2)", mps2);
    }

    /** @return the constant service deceleration, m/s², positive */
    public double getDecelerationMps2() {
        return decelerationMps2;
    }

    /** @param mps2 constant deceleration, m/s², &gt; 0 */
    public void setDecelerationMps2(double mps2) {
        this.decelerationMps2 = positive("deceleration (m/s2)", mps2);
    }

    // ---------------------------------------------------------------- state

    /** @return true between {@link #enter} and {@link #leave} */
    public boolean isOnNetwork() {
        return onNetwork;
    }

    /** @return the speed now, m/s, never negative (0 when not on the network) */
    public double getSpeed() {
        return onNetwork ? motion.speedAt(model.time()) : 0.0;
    }

    /** @return the speed now, m/s (same as {@link #getSpeed()}) */
    public double getSpeedMps() {
        return getSpeed();
    }

    /** @return the acceleration now, m/s², negative while braking */
    public double getCurrentAccelerationMps2() {
        return onNetwork ? motion.accelerationAt(model.time()) : 0.0;
    }

    /** @return the route the train runs on (it includes the tracks under the tail), or null off the network */
    public TrackRoute getRoute() {
        return onNetwork ? route : null;
    }

    /** @return the head's distance along {@link #getRoute()}, m (NaN off the network) */
    public double getRouteDistance() {
        return onNetwork ? headAt(model.time()) : Double.NaN;
    }

    /** @return where the head is now, facing the direction of travel, or null off the network */
    public TrackPosition getHeadPosition() {
        return onNetwork ? route.positionAt(getRouteDistance()) : null;
    }

    /** @return where the tail is now, facing the direction of travel, or null off the network */
    public TrackPosition getTailPosition() {
        return onNetwork ? route.positionAt(Math.max(0.0, getRouteDistance() - lengthM)) : null;
    }

    /** @return the track under the head, or null off the network */
    public RailwayTrack getTrack() {
        return onNetwork ? route.trackAt(getRouteDistance()) : null;
    }

    /** @return the head's offset from the START of {@link #getTrack()}, m */
    public double getOffset() {
        return onNetwork ? route.offsetAt(getRouteDistance()) : Double.NaN;
    }

    /** @return true if the head runs from its track's START towards its END */
    public boolean isMovingForward() {
        return !onNetwork || route.leg(route.legIndexAt(getRouteDistance())).direction() == Direction.FORWARD;
    }

    /** @return the route distance of the present move's target, m (NaN before the first move) */
    public double getTargetDistanceM() {
        return targetM;
    }

    /** @return true while a move is under way (its arrival has not happened yet) */
    public boolean isMoving() {
        return onNetwork && onArrival != null;
    }

    // ---------------------------------------------------------------- network

    /**
     * Puts the train on the network with its head at a position and its body behind it on the same track.
     *
     * @param head the head's position and direction of travel
     * @param speedMps initial speed, m/s, &gt;= 0
     * @throws IllegalArgumentException if the train does not fit on the track behind its head
     * @throws IllegalStateException if it is on the network already
     */
    public void enter(TrackPosition head, double speedMps) {
        Objects.requireNonNull(head, "head");
        if (onNetwork) {
            throw new IllegalStateException(this + " is on the network already");
        }
        if (!(speedMps >= 0.0) || Double.isInfinite(speedMps)) {
            throw new IllegalArgumentException(this + ": initial speed must be finite and >= 0 m/s, was " + speedMps);
        }
        RailwayTrack track = head.track();
        TrackRoute r = model.network().route(head.direction(), List.of(track));
        double s = head.direction() == Direction.FORWARD ? head.offsetM() : track.length() - head.offsetM();
        if (s < lengthM - EPS_M) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s (length %s m) does not fit on %s behind its head at %s m: only %s m of track behind it",
                    this, lengthM, track, head.offsetM(), s));
        }
        enterOn(r, s, speedMps, () -> track + " at " + head.offsetM() + " m");
    }

    /**
     * Puts the train on the network with its head at a distance along a route and its body behind it on
     * that route, which may run over several tracks (a train that starts where its track is short).
     *
     * @param r the route the body lies on, in the direction of travel
     * @param s the head's route distance, m; the route must hold the whole train behind it
     * @param speedMps initial speed, m/s, &gt;= 0
     * @throws IllegalArgumentException if the train does not fit on the route behind its head
     * @throws IllegalStateException if it is on the network already
     */
    public void enter(TrackRoute r, double s, double speedMps) {
        Objects.requireNonNull(r, "route");
        if (onNetwork) {
            throw new IllegalStateException(this + " is on the network already");
        }
        if (!(speedMps >= 0.0) || Double.isInfinite(speedMps)) {
            throw new IllegalArgumentException(this + ": initial speed must be finite and >= 0 m/s, was " + speedMps);
        }
        if (!(s <= r.length() + EPS_M) || s < lengthM - EPS_M) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s (length %s m) does not fit on route %s behind its head at %s m", this, lengthM,
                    r, s));
        }
        enterOn(r, s, speedMps, () -> r + " at " + s + " m");
    }

    /**
     * Enters on a route the train fits on, with the track under it reserved for it, else refused naming the place (its
     * name made only then: a source enters every train).
     */
    private void enterOn(TrackRoute r, double s, double speedMps, java.util.function.Supplier<String> place) {
        String why = authority.enter(r, s);
        if (why != null) {
            throw new IllegalStateException(String.format(Locale.ROOT,
                    "%s cannot enter %s: the track under it is reserved for another train: %s", this, place.get(),
                    why));
        }
        route = r;
        motion = new Motion(model.time(), s, speedMps, 0.0, speedMps);
        stopTargetM = r.length();
        targetM = Double.NaN;
        onArrival = null;
        onNetwork = true;
        model.added(this);
        changed();
    }

    /**
     * Takes the train off the network: releases its tracks and cancels its pending events.
     *
     * @throws IllegalStateException if it is not on the network
     */
    public void leave() {
        if (!onNetwork) {
            throw new IllegalStateException(this + " is not on the network (never entered, or left already)");
        }
        motion = Motion.standing(model.time(), headAt(model.time()));
        authority.leave();
        milestone.cancel();
        onNetwork = false;
        onArrival = null;
        model.removed(this);
        left();
    }

    // ---------------------------------------------------------------- moves

    /**
     * The route from the train's tail to a target found automatically (shortest way).
     *
     * @param target the target track
     * @param offsetM target offset on it, m from its START, or NaN for its far end
     * @return a route starting under the tail, its start mark at the head, its end mark at the target
     * @throws org.traindyn.network.NoRouteException if the target cannot be reached
     */
    public TrackRoute routeTo(RailwayTrack target, double offsetM) {
        TrackPosition head = checkedHead();
        return withTail(model.network().findRoute(head, target, offsetM));
    }

    /**
     * The route from the train's tail along the given tracks; the list may start with the head's track.
     *
     * @param tracks the tracks to run on, in order
     * @param offsetM target offset on the last one, m from its START, or NaN for its far end
     * @return a route starting under the tail, its start mark at the head, its end mark at the target
     * @throws org.traindyn.network.NoRouteException if the tracks do not form a way from the head
     */
    public TrackRoute routeAlong(List<RailwayTrack> tracks, double offsetM) {
        TrackPosition head = checkedHead();
        List<RailwayTrack> list = new ArrayList<>(tracks);
        if (list.isEmpty() || list.get(0) != head.track()) {
            list.add(0, head.track());
        }
        RailwayNetwork net = model.network();
        TrackRoute ahead = net.route(head.direction(), list);
        double start = ahead.firstLeg().distanceAt(head.offsetM());
        RailwayTrack last = list.get(list.size() - 1);
        double end;
        if (Double.isNaN(offsetM)) {
            end = ahead.length();
        } else {
            if (!(offsetM >= 0.0 && offsetM <= last.length())) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "target offset %s m is not on %s (0 … %s m)", offsetM, last, last.length()));
            }
            end = ahead.lastLeg().distanceAt(offsetM);
        }
        if (end < start) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "target %s m on %s is behind the head of %s", offsetM, last, this));
        }
        return withTail(ahead.withMarks(start, end));
    }

    private TrackRoute withTail(TrackRoute ahead) {
        double s = headAt(model.time());
        int from = route.legIndexAt(Math.max(0.0, s - lengthM));
        int to = route.legIndexAt(s);
        TrackRoute under = route.subRoute(from, to + 1);
        double headOnSub = s - route.leg(from).startM();
        under = under.withMarks(Math.min(headOnSub, under.length()), under.length());
        return model.network().concat(under, ahead);
    }

    private TrackPosition checkedHead() {
        if (!onNetwork) {
            throw new IllegalStateException(this + " is not on the network");
        }
        return getHeadPosition();
    }

    /**
     * Starts a move along a route made by {@link #routeTo} or {@link #routeAlong} at this instant.
     *
     * @param newRoute the route; its start mark is the head, its end mark the target
     * @param cruiseSpeedMps cruise speed, m/s, &gt; 0
     * @param stopAtTarget true to decelerate and stand at the target; false to run on at speed
     * @param arrival what to do once the train stands at the target (or its head reaches it)
     */
    public void startMove(TrackRoute newRoute, double cruiseSpeedMps, boolean stopAtTarget, Runnable arrival) {
        Objects.requireNonNull(newRoute, "route");
        Objects.requireNonNull(arrival, "arrival");
        checkedHead();
        double now = model.time();
        double s = headAt(now);
        double newHead = newRoute.startDistanceM();
        if (newHead < lengthM - EPS_M || newRoute.trackAt(newHead - EPS_M) != route.trackAt(s - EPS_M)) {
            throw new IllegalArgumentException("route " + newRoute + " does not start under " + this
                    + "; build it with routeTo or routeAlong");
        }
        moveCruiseMps = positive("cruise speed (m/s)", cruiseSpeedMps);
        // The piece under way goes on; only its distances move to the new route.
        motion = motion.isExact() ? motion.shifted(s - newHead)
                : new Motion(now, s, motion.speedAt(now), motion.accelerationAt(now), motion.vEnd).shifted(s - newHead);
        route = newRoute;
        authority.motionChanged();
        targetM = newRoute.endDistanceM();
        stopsAtTarget = stopAtTarget;
        stopTargetM = stopAtTarget ? targetM : Double.POSITIVE_INFINITY;
        onArrival = arrival;
        // What is reserved ahead on the new route stays the train's; whatever lies off it is released.
        authority.newRoute(newRoute, newHead);
        updateOccupancy();
        updateAuthority();
        changed();
        checkArrival();
    }

    /**
     * Refuses a stop at the end of a route that leaves the train's rear off the target's track and the
     * tracks joined to it end to end by joints behind it (a train too long for a platform or a loop would
     * foul the track before it).
     *
     * @param r a route made by {@link #routeTo} or {@link #routeAlong}
     * @throws IllegalArgumentException naming the train, the track and both lengths
     */
    public void checkFitsOnTargetTrack(TrackRoute r) {
        double target = r.endDistanceM();
        int index = r.legIndexAt(target);
        TrackRoute.Leg leg = r.leg(index);
        double behind = target - leg.startM();
        // A joint joins two tracks end to end (a track cut where its gradient changes): standing over it fouls nothing.
        for (int i = index - 1; i >= 0 && behind < lengthM - EPS_M; i--) {
            TrackRoute.Leg before = r.leg(i);
            RailwaySwitch sw = model.network().switchAt(before.track().endpoint(before.direction().exitEnd()))
                    .orElse(null);
            if (sw == null || sw.kind() != RailwaySwitch.Kind.JOINT) {
                break;
            }
            behind += before.length();
        }
        if (behind < lengthM - EPS_M) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s (%.1f m long) does not fit on %s (%.1f m) behind its target at %.1f m on it: only %.1f m"
                            + " of the track lie behind the target, so its rear would foul the track before",
                    this, lengthM, leg.track(), leg.length(), leg.offsetAt(target), behind));
        }
    }

    /** Called when the train has left the network. */
    void left() {
    }

    /** @return true if the train is moved by the dynamics rather than by its own constant rates */
    public boolean isDrivenByDynamics() {
        return planning.byDynamics();
    }

    /**
     * Hands the planning of the train's motion to the dynamics (a DynTrain registered with its simulation's
     * TrainDynamics), or back to its own constant rates (made anew: what planning at constant rates kept is let go
     * of while the dynamics move the train).
     *
     * @param byDynamics true when the dynamics take the train over
     */
    void drivenByDynamics(boolean byDynamics) {
        planning = byDynamics ? MotionPlanning.ByDynamics.INSTANCE : new MotionPlanning.ConstantRates();
    }

    // ---------------------------------------------------------------- motion

    /**
     * The train ahead, which this one follows by its motion, has been given a new motion (see
     * {@link MovementAuthority#followAhead}); a train moved by the dynamics asks for a re-plan.
     */
    void trainAheadChangedMotion() {
    }

    double headAt(double t) {
        return Math.min(motion.positionAt(t), route.length());
    }

    /**
     * Sets a closed-form piece of motion from now, run for a time and then its end speed held (the host side of
     * the dynamics, for a host that runs the dynamics' pieces exactly).
     */
    void setExactMotion(MotionPiece piece, double durationS) {
        double now = model.time();
        double s = headAt(now);
        double cruiseBefore = motion.cruiseSpeedFrom(now);
        motion = hostMotion.setExact(now, s, piece, durationS);
        // A cruise that goes on at the same speed changes nothing for the train that follows this one's motion.
        if (!(motion.cruiseSpeedFrom(now) == cruiseBefore)) {
            authority.motionChanged();
        }
        updateOccupancy();
        scheduleMilestone(Double.POSITIVE_INFINITY);
        authority.scheduleRelease();
    }

    /** Sets a chain of closed-form pieces from now, run to its end (the host side of the dynamics). */
    void setExactChain(MotionChain chain) {
        double now = model.time();
        double s = headAt(now);
        double cruiseBefore = motion.cruiseSpeedFrom(now);
        motion = hostMotion.setChain(now, s, chain);
        // A cruise that goes on at the same speed changes nothing for the train that follows this one's motion.
        if (!(motion.cruiseSpeedFrom(now) == cruiseBefore)) {
            authority.motionChanged();
        }
        updateOccupancy();
        scheduleMilestone(Double.POSITIVE_INFINITY);
        authority.scheduleRelease();
    }

    /** Sets a new motion piece from now (the host side of the dynamics). */
    void setMotion(double accelerationMps2, double speedMps) {
        double now = model.time();
        double s = headAt(now);
        double v = motion.speedAt(now);
        // The host's pieces reuse one object of this train's own (the constant-rate driver's are new ones).
        double cruiseBefore = motion.cruiseSpeedFrom(now);
        motion = hostMotion.set(now, s, v, accelerationMps2, speedMps);
        // A cruise that goes on at the same speed changes nothing for the train that follows this one's motion.
        if (!(motion.cruiseSpeedFrom(now) == cruiseBefore)) {
            authority.motionChanged();
        }
        updateOccupancy();
        scheduleMilestone(Double.POSITIVE_INFINITY);
        authority.scheduleRelease();
    }

    /**
     * Where the train must stand, from its head: its stop target, the end of its movement authority, or the safety
     * margin behind the tail of the train ahead, whichever is nearest.
     *
     * @return metres ahead (negative after an overrun), +∞ if nothing ahead
     */
    double distanceToStopM() {
        return authority.distanceToStopM(stopTargetM);
    }

    /**
     * Extends the movement authority as far ahead as the train needs (see {@link MovementAuthority#update()}).
     *
     * @return true if the authority grew
     */
    boolean updateAuthority() {
        return authority.update();
    }

    /**
     * How far ahead the train asks for its route: more than its braking distance from the speed it
     * may reach, so that a route that can be set is set before the train would have to brake for it.
     *
     * @return metres ahead of the head
     */
    double approachDistanceM() {
        double v = Math.max(motion.speedAt(model.time()), Math.min(moveCruiseMps, maxSpeedMps()));
        return 1.5 * v * v / (2.0 * nominalDecelerationMps2()) + 10.0 * v + 100.0;
    }

    /** @return the train's own maximum speed, m/s (a plain train: its cruise speed) */
    double maxSpeedMps() {
        return Math.max(getCruiseSpeedMps(), moveCruiseMps);
    }

    /** @return the deceleration its brakes give at rest on level track, m/s² (a plain train: its constant rate) */
    double nominalDecelerationMps2() {
        return decelerationMps2;
    }

    /** @return true while the train's authority falls short of what it needs because track ahead is taken */
    public boolean isWaitingForRoute() {
        return onNetwork && authority.isWaitingForRoute();
    }

    /** @return since when the train has stood still waiting for a route, s (NaN if it is not) */
    public double waitingSinceS() {
        return authority.waitingSinceS();
    }

    /** @return its movement authority: how far along its route the track is reserved for it, m */
    public double getAuthorityDistanceM() {
        return onNetwork ? authority.distanceM() : Double.NaN;
    }

    /**
     * Where the train must stand at a place that stays where it is: its stop target, or the end of
     * its movement authority at a signal or its route's end.
     *
     * @return metres ahead of the head (negative after an overrun), +∞ if nowhere
     */
    double distanceToStopTargetM() {
        return authority.distanceToStopTargetM(stopTargetM);
    }

    /** Records where the train is now; returns true if that changed the record. */
    boolean updateOccupancy() {
        return authority.updateOccupancy();
    }

    /** Called when the movement authority has grown; a train moved by the dynamics is planned again. */
    void authorityGrew() {
    }

    /**
     * Called when the supervision looked at the train and its authority did not grow; a train moved by the dynamics
     * a period at a time behind the rear of a train ahead is planned again (no calculation would).
     */
    void lookedAtUnchanged() {
    }

    /** @return until when the train's plan needs no look at its authority, s: now for a train planned here */
    double planHoldsWithoutLookUntilS() {
        return model.time();
    }

    private void milestoneReached() {
        updateOccupancy();
        planning.milestone(this);
        authority.milestone();
    }

    /** Something the plan depends on changed: the planning is told, and the authority asks again when it must. */
    private void changed() {
        planning.changed(this);
        authority.scheduleSupervision();
    }

    /** Schedules the milestone where the present piece needs one, if none is pending (the dynamics' trains). */
    void scheduleMilestoneIfNone() {
        if (onNetwork && !milestone.isScheduled()) {
            scheduleMilestone(Double.POSITIVE_INFINITY);
        }
    }

    void scheduleMilestone(double plannedS) {
        double now = model.time();
        // A planned re-plan never falls on the present instant, so that planning always moves on.
        double next = Double.isFinite(plannedS) ? Math.max(plannedS, now + 1e-9) : plannedS;
        if (motion.vEnd == 0.0 && motion.endS > now) {
            next = Math.min(next, motion.endS);
        }
        if (onArrival != null && !stopsAtTarget) {
            // At the target now (a re-plan at the instant the head gets there, before the milestone that was
            // due then): the milestone is now, so that the arrival is not left to the next supervision.
            double reach = motion.timeAtPosition(targetM);
            if (reach >= now) {
                next = Math.min(next, reach);
            }
        }
        if (Double.isFinite(next)) {
            // Already due then after a new piece that leaves the milestone where it was.
            milestone.rescheduleAtUnlessDue(next);
        } else {
            milestone.cancel();
        }
    }

    /** Runs the arrival action if the move's target is reached. */
    void checkArrival() {
        if (!onNetwork || onArrival == null) {
            return;
        }
        double now = model.time();
        double s = headAt(now);
        // Running on, the head is there when the motion says it gets there (the milestone's own time), whatever
        // the rounding of the position then.
        boolean arrived = stopsAtTarget
                ? motion.speedAt(now) == 0.0 && Math.abs(targetM - s) <= ARRIVAL_TOLERANCE_M
                : s >= targetM - EPS_M || motion.timeAtPosition(targetM) <= now;
        if (arrived) {
            Runnable r = onArrival;
            onArrival = null;
            TrackRoute before = route;
            r.run();
            if (onNetwork && onArrival == null && route == before && !stopsAtTarget) {
                // Ran onto nothing: stand at the end of the route rather than run off it.
                stopTargetM = route.length();
                changed();
            }
        }
    }

    private static double positive(String what, double value) {
        if (!(value > 0.0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s must be a finite number > 0, was %s", what, value));
        }
        return value;
    }

    @Override
    public String toString() {
        return "train '" + name + "'";
    }

    /** The train as its movement authority reads it, and the supervision's verdicts. */
    private final class Running implements RunningTrain {

        @Override
        public boolean isOnNetwork() {
            return onNetwork;
        }

        @Override
        public TrackRoute route() {
            return route;
        }

        @Override
        public double lengthM() {
            return lengthM;
        }

        @Override
        public double headAt(double timeS) {
            return Train.this.headAt(timeS);
        }

        @Override
        public double speedAt(double timeS) {
            return motion.speedAt(timeS);
        }

        @Override
        public double brakingDecelerationMps2() {
            return nominalDecelerationMps2();
        }

        @Override
        public double plannedHeadAt(double timeS) {
            return runsOn() ? motion.positionAt(timeS) : Train.this.headAt(timeS);
        }

        @Override
        public boolean speedsUpOrHoldsBetween(double fromS, double toS) {
            // Short of the end of a route it stops at, unless it runs on there.
            return motion.speedsUpOrHoldsBetween(fromS, toS)
                    && (runsOn() || motion.positionAt(toS) <= route.length());
        }

        @Override
        public double timeAtHead(double routeDistanceM) {
            return motion.timeAtPosition(routeDistanceM);
        }

        @Override
        public double planHoldsWithoutLookUntilS() {
            return Train.this.planHoldsWithoutLookUntilS();
        }

        @Override
        public double neededUpToM() {
            // A train needs its route up to where its (last) move stops it, or to the route's end.
            return stopsAtTarget && !Double.isNaN(targetM) ? targetM : route.length();
        }

        @Override
        public double approachDistanceM() {
            return Train.this.approachDistanceM();
        }

        @Override
        public double cruiseSpeedMps() {
            return Math.min(moveCruiseMps, maxSpeedMps());
        }

        @Override
        public boolean runsOn() {
            return onArrival != null && !stopsAtTarget;
        }

        @Override
        public void supervised(boolean authorityGrew) {
            planning.supervised(Train.this, authorityGrew);
        }

        @Override
        public void trainAheadChangedMotion() {
            Train.this.trainAheadChangedMotion();
        }

        @Override
        public void authorityGrewOnRetry() {
            planning.authorityGrewOnRetry(Train.this);
        }

        @Override
        public void rerouted(TrackRoute r) {
            // The same route up to beyond the head: the motion's distances hold; the target moved with the route.
            route = r;
            authority.motionChanged();
            targetM = r.endDistanceM();
            stopTargetM = onArrival == null ? r.length() : stopsAtTarget ? targetM : Double.POSITIVE_INFINITY;
            scheduleMilestone(Double.POSITIVE_INFINITY);
        }
    }
}
