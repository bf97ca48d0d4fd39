package org.traindyn.dispatch;

import java.util.List;
import java.util.Optional;
import org.traindyn.kernel.Event;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackEnd;
import org.traindyn.network.TrackEndpoint;
import org.traindyn.network.TrackRoute;

/**
 * A train's movement authority: how far along its route the track is reserved for it — block by block where the
 * route has signals (each block from one signal to the next, all or nothing, for this train alone), as far as is
 * free on moving block — and the release of what lies behind its rear as it runs. One per train, made by the train;
 * the occupancy and the interlocking keep their records of the train here. Distances along the train's route, m.
 */
public final class MovementAuthority {

    /** Distances closer than this are the same place, m. */
    static final double EPS_M = 1e-6;
    /**
     * How far behind an entry the trains that could come up behind it are looked for, m: the braking distance from
     * 400 km/h at 0.31 m/s² (a train further back could not need the track it enters to stop).
     */
    static final double LOOK_BEHIND_ENTRY_M = 20_000.0;
    /** The most tracks behind an entry looked at (a dense yard within that distance). */
    static final int MAX_TRACKS_BEHIND_ENTRY = 64;

    private final Dispatcher dispatcher;
    private final DispatchedTrain train;
    private final RunningTrain running;
    /** The occupancy's and the interlocking's records of the train, at hand without a lookup. */
    final RecordSlots records = new RecordSlots();
    /** When the rear passes the next place where a reservation behind it can be released. */
    private final Event release;

    /** Route distance up to which the track is reserved for the train, m. */
    private double authorityM;
    /** True if the authority ends at a signal or the route's end (a place that stays where it is). */
    private boolean authorityFixed = true;
    /** The route distances of the signals on the route, for its direction; empty on moving block. */
    private double[] signalsM = new double[0];
    /** When, and on which route, the train's place in the occupancy was last recorded (NaN: not since it entered). */
    private double occupiedAtS = Double.NaN;
    private TrackRoute occupiedRoute;
    /** Where the rear was, on which route, when what lay behind it was last released. */
    private double retainedRearM = Double.NaN;
    private TrackRoute retainedRoute;
    /** The last request for authority and what it met (see {@link #update()}). */
    private final AuthorityRequest request = new AuthorityRequest();
    /** The last answer of {@link #distanceToStopM(double)} and what it was found from. */
    private final StopQuery stopQuery = new StopQuery();
    /** True while the authority falls short of what the train needs because track ahead is taken. */
    private boolean waitingForRoute;
    /** Since when the train has stood waiting for a route, s (NaN while it is not). */
    private double waitingSinceS = Double.NaN;
    /** True while dispatching's order (not a reservation) holds the authority short. */
    private boolean refusedByGate;
    /** When the train is next looked at, supervised at events (made then: the cyclic way needs none). */
    private LooksAtEvents looks;
    /**
     * The train at whose rear the last {@link #distanceToStopM} found the stop point, on moving block, running the
     * same way on the same track; with when, and the route distance of that rear, m. Null if none.
     */
    private MovementAuthority stopAhead;
    private double stopAheadAtS = Double.NaN;
    private double stopAheadRearM;
    /** The train ahead the last {@link #distanceToStopM} found at the stop point, for {@link #resolveStopAhead}. */
    private MovementAuthority stopAheadCandidate;
    /** The head of that train then, its route distance, m. */
    private double stopAheadHeadM;
    /** The train ahead this one follows by its motion ({@link #followAhead}), and the one that so follows this one. */
    private MovementAuthority followed;
    private MovementAuthority follower;
    /** How far dispatching's locks let the train reserve at its last request, route distance, m. */
    private double lastGateM = Double.POSITIVE_INFINITY;
    /** True while the train asks for authority: what the train ahead releases meanwhile it reserves itself. */
    private boolean updating;


    /**
     * A train's authority, empty until it enters the network.
     *
     * @param dispatcher the dispatching of the train's simulation
     * @param train the train, as the occupancy and the interlocking name it
     * @param running what the authority reads of the train's motion
     */
    public MovementAuthority(Dispatcher dispatcher, DispatchedTrain train, RunningTrain running) {
        this.dispatcher = dispatcher;
        this.train = train;
        this.running = running;
        // A subclass, not a lambda: one object less a train.
        this.release = new Event(dispatcher.simulation()) {
            @Override
            protected void actions() {
                rearPassedReleasePoint();
            }
        };
    }

    // ---------------------------------------------------------------- entering, moves, leaving

    /**
     * Reserves the track under a train about to enter, from its rear to its head, and takes its place in the
     * occupancy.
     *
     * @param route the route it enters on (its track)
     * @param headM the head's route distance, m
     * @return null if it may enter; else why not (whose reservation is in the way), everything it reserved
     *     released again
     */
    public String enter(TrackRoute route, double headM) {
        Interlocking il = dispatcher.interlocking();
        String behind = trainBehindThatCannotStop(route, headM);
        if (behind != null) {
            return behind;
        }
        if (il.reserveAsFarAsFree(train, route, headM - running.lengthM(), headM) < headM - EPS_M) {
            String why = il.refusalOf(train);
            il.releaseAll(train);
            return why;
        }
        dispatcher.occupancy().occupy(train, route, headM, running.lengthM());
        occupiedAtS = Double.NaN;
        dispatcher.disposition().enter(this, route, headM);
        signalsM = dispatcher.network().signalDistancesAlong(route);
        authorityM = headM;
        authorityFixed = true;
        // The trains behind whose plans ran through where this one now stands plan again (they can stop short of it).
        for (int i = 0; i < dispatcher.behindOnEntry.size(); i++) {
            MovementAuthority other = dispatcher.behindOnEntry.get(i);
            if (other.running.isOnNetwork()) {
                other.running.supervised(true);
            }
        }
        dispatcher.behindOnEntry.clear();
        return null;
    }

    /**
     * Whether a train behind, on moving block, could not stop short of this train if it entered now with its head at a
     * place ({@link #enter} refuses it then): what a source asks before it lets a train in.
     *
     * @param route the route it would enter on
     * @param headM its head's route distance, m
     * @return true if a train running the same way behind it could not stop short of its rear
     */
    public boolean trainBehindCouldNotStop(TrackRoute route, double headM) {
        boolean could = trainBehindThatCannotStop(route, headM) != null;
        dispatcher.behindOnEntry.clear();
        return could;
    }

    /**
     * On moving block, where reservations are shared by the trains running the same way, a train about to enter
     * ahead of another on the same track that could not stop short of its rear (at its speed now, at the deceleration
     * its brakes give, over a run of its look's period more) may not enter, nor where another train is now. The
     * trains looked at are those the occupancy records on that track and on the tracks that lead onto it, up to
     * {@link #LOOK_BEHIND_ENTRY_M} behind, each where it is now (the records of trains supervised at events may lag
     * behind them). The trains behind that may stop, and whose plans ran through the place, are planned again once it
     * has entered (see {@link #enter}).
     *
     * @return why not, naming the train, or null if no train behind is in the way
     */
    private String trainBehindThatCannotStop(TrackRoute route, double headM) {
        if (dispatcher.network().hasSignalAlong(route)) {
            return null;
        }
        double rearM = Math.max(0.0, headM - running.lengthM());
        TrackRoute.Leg leg = route.leg(route.legIndexAt(rearM));
        double rearOffset = leg.offsetAt(rearM);
        double now = dispatcher.time();
        double period = dispatcher.supervisesAtEvents() ? dispatcher.atEvents().watchPeriodS() : 1.0;
        // The trains recorded on the track and on the tracks behind it, each where it is now (their records may lag
        // behind them).
        List<DispatchedTrain> all = dispatcher.onEntryTrack;
        all.clear();
        dispatcher.occupancy().occupantsOn(leg.track(), all);
        boolean forward = leg.direction() == Direction.FORWARD;
        occupantsBehind(leg.track(), forward ? TrackEnd.START : TrackEnd.END,
                forward ? rearOffset : leg.track().length() - rearOffset, all);
        dispatcher.behindOnEntry.clear();
        for (int i = 0; i < all.size(); i++) {
            MovementAuthority other = all.get(i).getMovementAuthority();
            if (other == null || other == this || !other.running.isOnNetwork()) {
                continue;
            }
            TrackRoute r = other.running.route();
            double otherHead = other.running.headAt(now);
            // Looked for near its head: a lookup by identity would make a map for its route (bytes a train).
            for (int li : r.legsOn(leg.track(), r.legIndexAt(Math.max(0.0, Math.min(otherHead, r.length()))))) {
                TrackRoute.Leg l = r.leg(li);
                if (l.direction() != leg.direction()) {
                    continue;
                }
                double gap = l.distanceAt(rearOffset) - otherHead - dispatcher.safetyMarginM();
                if (gap < 0.0) {
                    // Its head past this train's rear: in the way if its rear is not clear of this train's head (where
                    // it is now; its record may lag behind).
                    if (otherHead - other.running.lengthM() < l.distanceAt(rearOffset) + running.lengthM() - EPS_M) {
                        return other.train + " is on " + leg.track() + " where it would enter";
                    }
                    continue;
                }
                double v = Math.max(0.0, other.running.speedAt(now));
                if (gap < v * v / (2.0 * other.running.brakingDecelerationMps2()) + v * period) {
                    return other.train + " behind on " + leg.track() + " could not stop short of it (" + Math.round(gap)
                            + " m at " + Math.round(v * 3.6) + " km/h)";
                }
                if (other.authorityM > l.distanceAt(rearOffset)) {
                    dispatcher.behindOnEntry.add(other);
                }
            }
        }
        return null;
    }

    /**
     * Adds the trains recorded on the tracks from which a train runs onto a track's end, and on those before them, up
     * to {@link #LOOK_BEHIND_ENTRY_M} behind a place (at most {@link #MAX_TRACKS_BEHIND_ENTRY} tracks): those that
     * could come up behind a train entering there.
     *
     * @param track the track entered
     * @param end the end of it a train comes in at
     * @param behindM metres of it behind the place
     * @param out where the trains are added (once each)
     */
    private void occupantsBehind(RailwayTrack track, TrackEnd end, double behindM, List<DispatchedTrain> out) {
        List<RailwayTrack> seen = dispatcher.tracksBehindEntry;
        seen.clear();
        seen.add(track);
        walkBehind(track.endpoint(end), behindM, out, seen);
        seen.clear();
    }

    private void walkBehind(TrackEndpoint at, double behindM, List<DispatchedTrain> out, List<RailwayTrack> seen) {
        if (behindM >= LOOK_BEHIND_ENTRY_M) {
            return;
        }
        Optional<RailwaySwitch> sw = dispatcher.network().switchAt(at);
        if (!sw.isPresent()) {
            return;
        }
        for (TrackEndpoint from : sw.get().connectedTo(at)) {
            RailwayTrack t = from.track();
            if (seen.size() >= MAX_TRACKS_BEHIND_ENTRY || seen.contains(t)) {
                continue;
            }
            seen.add(t);
            dispatcher.occupancy().occupantsOn(t, out);
            TrackEnd far = from.end() == TrackEnd.START ? TrackEnd.END : TrackEnd.START;
            walkBehind(t.endpoint(far), behindM + t.length(), out, seen);
        }
    }

    /**
     * Moves the authority to a new route that starts under the train: what is reserved ahead on it stays the
     * train's, whatever lies off it is released.
     *
     * @param route the new route
     * @param headM the head's distance along it, m
     */
    public void newRoute(TrackRoute route, double headM) {
        signalsM = dispatcher.network().signalDistancesAlong(route);
        double rear = Math.max(0.0, headM - running.lengthM());
        Interlocking il = dispatcher.interlocking();
        if (il.retainAhead(train, route, rear)) {
            dispatcher.released(train);
        }
        retainedRoute = null;
        authorityM = Math.max(headM, il.reservedUpTo(train, route, rear));
        authorityFixed = true;
        dispatcher.disposition().newRoute(train, route);
    }

    /** Releases everything the train holds as it leaves the network, and forgets its release event. */
    public void leave() {
        followAhead(false);
        MovementAuthority behind = follower;
        follower = null;
        dispatcher.occupancy().release(train);
        occupiedAtS = Double.NaN;
        dispatcher.interlocking().releaseAll(train);
        retainedRoute = null;
        release.cancel();
        waitingForRoute = false;
        dispatcher.disposition().forget(train);
        if (looks != null) {
            looks.stop();
        }
        dispatcher.released(train);
        if (behind != null) {
            // The train that followed this one's motion reserves what it left at once, and is planned again.
            behind.followed = null;
            if (behind.running.isOnNetwork()) {
                behind.update(false);
            }
            behind.running.trainAheadChangedMotion();
        }
    }

    /**
     * Dispatching gave the train another track of a passing place ahead: the train takes the new route (the same up
     * to beyond its authority), and the authority reads its signals.
     */
    void reroute(TrackRoute route) {
        running.rerouted(route);
        signalsM = dispatcher.network().signalDistancesAlong(route);
        retainedRoute = null;
    }

    // ---------------------------------------------------------------- the supervision

    /** The cyclic supervision of the train: its authority brought up to date, then the train told. */
    void supervise() {
        running.supervised(update());
    }

    /**
     * The supervision of the train at an event (supervised at events): its authority brought up to date, the train
     * told, and the next time it must ask found.
     */
    void superviseAtEvent() {
        running.supervised(update());
        scheduleSupervision();
    }

    /**
     * Finds when the train must next be looked at, supervised at events ({@link LooksAtEvents#schedule}). Asked at
     * every supervision, every new motion piece and every change of its move; does nothing while the supervision is
     * cyclic.
     */
    public void scheduleSupervision() {
        if (dispatcher.supervisesAtEvents()) {
            looks().schedule();
        }
    }

    /** @return the train's part in the supervision at events, made at its first use */
    LooksAtEvents looks() {
        if (looks == null) {
            looks = new LooksAtEvents(this);
        }
        return looks;
    }

    /** @return the train's part in the supervision at events, or null if it has none yet */
    LooksAtEvents looksIfAny() {
        return looks;
    }

    /**
     * The train's milestone (the end of a piece of its motion, a halt): supervised at events, a train that now stands
     * waiting for track may close a deadlock, and its next request is found again.
     */
    public void milestone() {
        if (!dispatcher.supervisesAtEvents() || !running.isOnNetwork()) {
            return;
        }
        double now = dispatcher.time();
        if (waitingForRoute && running.speedAt(now) == 0.0) {
            if (Double.isNaN(waitingSinceS)) {
                waitingSinceS = now;
            }
            dispatcher.standsWaiting();
        }
        scheduleSupervision();
    }

    /** Asks the train's route ahead again once other trains have released some (it was waiting). */
    void retry() {
        if (running.isOnNetwork() && waitingForRoute && update()) {
            running.authorityGrewOnRetry();
        }
    }

    /**
     * Extends the authority as far ahead as the train needs, after releasing what lies behind its rear.
     *
     * @return true if the authority grew
     */
    public boolean update() {
        return update(true);
    }

    /**
     * As {@link #update()}.
     *
     * @param mayReroute whether dispatching may give the train another track of a passing place now (not while its
     *     motion is being planned)
     * @return true if the authority grew or the route changed
     */
    boolean update(boolean mayReroute) {
        if (!running.isOnNetwork()) {
            return false;
        }
        dispatcher.countLook();
        Interlocking il = dispatcher.interlocking();
        double now = dispatcher.time();
        TrackRoute route = running.route();
        double s = running.headAt(now);
        if (signalsM.length > 0 && dispatcher.supervisesAtEvents()) {
            // With signals the track behind the rear is released for the next train where the rear passes a signal
            // or a switch (its own event, which tells the trains waiting): telling them at every request as well
            // would retry each of them, and each retry the one behind it, down the whole queue.
            retainBehindRear();
        } else {
            releaseBehindRear();
        }
        double before = authorityM;
        double ahead = running.approachDistanceM();
        if (signalsM.length == 0 && dispatcher.supervisesAtEvents()) {
            // On moving block asked at events rather than every period: a period's run at cruise speed further, so
            // that the next request falls about a period later rather than at once.
            ahead += running.cruiseSpeedMps() * dispatcher.atEvents().watchPeriodS();
        }
        double horizon = Math.min(running.neededUpToM(), s + ahead);
        if (request.sameAs(this, route, now, horizon)) {
            // Asked already at this instant, nothing released or moved anywhere since: the same answer (the
            // supervision asks, then the calculation at the same second).
            waitingForRoute = request.blocked;
            scheduleRelease();
            return false;
        }
        // Single line ahead is entered only as far as dispatching has locked it for the train.
        Disposition disposition = dispatcher.disposition();
        // With signals the last block runs to the first signal at or beyond the horizon: locked as far.
        double lockTo = signalsM.length == 0 || authorityM >= horizon - EPS_M ? horizon
                : Math.max(horizon, nextSignalAfter(route, horizon - 2 * EPS_M));
        double gate = disposition.gate(this, s, lockTo, mayReroute);
        lastGateM = gate;
        boolean rerouted = running.route() != route;
        route = running.route();
        boolean blocked = false;
        boolean byGate = false;
        for (int guard = 0; authorityM < horizon - EPS_M && guard < 100_000; guard++) {
            if (signalsM.length == 0) {
                // A train that follows the one ahead by its motion reserves up to its rear, however far: its plan
                // counts on all of it.
                double upTo = Math.min(followed != null ? Math.max(horizon, running.neededUpToM()) : horizon, gate);
                double reach = upTo > authorityM + EPS_M ? il.reserveAsFarAsFree(train, route, authorityM, upTo)
                        : authorityM;
                if (reach < upTo - EPS_M && dispatcher.supervisesAtEvents()) {
                    // The trains in the way are looked at only at their own events: where they are now may leave
                    // more free.
                    updating = true;
                    boolean refreshed;
                    try {
                        refreshed = refreshBlockers(il);
                    } finally {
                        updating = false;
                    }
                    if (refreshed) {
                        reach = Math.max(reach, il.reserveAsFarAsFree(train, route, reach, upTo));
                    }
                }
                boolean cut = reach < upTo - EPS_M;
                byGate = !cut && upTo < horizon - EPS_M;
                blocked = cut || byGate;
                // Cut short by another train's reservation, the end is that train's and may move.
                authorityFixed = !cut;
                authorityM = Math.max(authorityM, reach);
                break;
            }
            double next = nextSignalAfter(route, authorityM);
            if (next > gate + EPS_M) {
                blocked = true;
                byGate = true;
                break;
            }
            if (!il.reserveBlock(train, route, authorityM, next)) {
                blocked = true;
                break;
            }
            authorityM = next;
            authorityFixed = true;
        }
        if (byGate) {
            disposition.noteRefusal(this);
        }
        waitingForRoute = blocked;
        refusedByGate = byGate;
        request.remember(this, route, now, horizon, blocked);
        if (!blocked || running.speedAt(dispatcher.time()) > 0.0) {
            waitingSinceS = Double.NaN;
        } else {
            if (Double.isNaN(waitingSinceS)) {
                waitingSinceS = dispatcher.time();
            }
            // Standing, refused again: what it waits for may now close a cycle.
            dispatcher.standsWaiting();
        }
        scheduleRelease();
        return authorityM > before + EPS_M || rerouted;
    }

    /** Brings the records of the trains that refused this one its reservation up to now: true if that released any. */
    private boolean refreshBlockers(Interlocking il) {
        boolean any = false;
        for (int i = 0, n = il.blockerCount(train); i < n; i++) {
            DispatchedTrain b = il.blocker(train, i);
            MovementAuthority other = b == null || b == train ? null : b.getMovementAuthority();
            if (other != null && other.running.isOnNetwork()) {
                other.updateOccupancy();
                any |= other.retainBehindRear();
            }
        }
        return any;
    }

    /** The next signal beyond a route distance, or the route's end: where the block from there ends. */
    private double nextSignalAfter(TrackRoute route, double d) {
        int i = firstSignalBeyond(d);
        return i < signalsM.length ? Math.min(signalsM[i], route.length()) : route.length();
    }

    /**
     * The first signal more than {@link #EPS_M} beyond a route distance, found by bisection (the signals are in
     * order along the route; asked at every supervision, a scan would cost a route's signals each time).
     *
     * @return its index in the route's signals, or their number if there is none
     */
    private int firstSignalBeyond(double d) {
        double bound = d + EPS_M;
        int lo = 0;
        int hi = signalsM.length;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (signalsM[mid] > bound) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return lo;
    }

    /**
     * Schedules the moment the rear passes the next signal or switch behind the head, where the block or the switch
     * behind it can be released for the next train (asked at every supervision and every new motion piece).
     */
    public void scheduleRelease() {
        TrackRoute route = running.route();
        double lengthM = running.lengthM();
        double rear = running.headAt(dispatcher.time()) - lengthM;
        int next = firstSignalBeyond(rear);
        double point = next < signalsM.length ? signalsM[next] : Double.POSITIVE_INFINITY;
        int leg = route.legIndexAt(Math.max(0.0, Math.min(rear, route.length())));
        if (leg + 1 < route.legCount()) {
            point = Math.min(point, route.leg(leg).endM());
        }
        if (Double.isFinite(point)) {
            double t = running.timeAtHead(point + lengthM + EPS_M);
            if (Double.isFinite(t)) {
                // Asked at every supervision and every new motion piece, mostly for the same instant.
                release.rescheduleAtUnlessDue(Math.max(t, dispatcher.time()));
                scheduleSupervision();
                return;
            }
        }
        release.cancel();
        scheduleSupervision();
    }

    private void rearPassedReleasePoint() {
        if (!running.isOnNetwork()) {
            return;
        }
        updateOccupancy();
        if (retainBehindRear()) {
            if (dispatcher.supervisesAtEvents()) {
                dispatcher.released(train);
            } else {
                dispatcher.routesReleased();
            }
        }
        scheduleRelease();
    }

    /**
     * Brings the train's records up to now for another who looks at the track it is on or left: where it is, and
     * the track behind its rear released, as the cyclic supervision has them every period. With signals, supervised
     * at events, the trains waiting are told at the train's own events where its rear passes a signal, not here.
     *
     * @return true if its record moved or track was released
     */
    boolean bringRecordsUpToNow() {
        if (!running.isOnNetwork()) {
            return false;
        }
        boolean moved = updateOccupancy();
        boolean released = signalsM.length > 0 && dispatcher.supervisesAtEvents() ? retainBehindRear()
                : releaseBehindRear();
        return moved || released;
    }

    /**
     * Releases what the train holds behind its rear (the supervision does it for every train before any asks for
     * more, so that what one releases is free for all in the same round); the same rear on the same route releases
     * nothing more.
     *
     * @return true if anything was released
     */
    boolean releaseBehindRear() {
        if (retainBehindRear()) {
            dispatcher.released(train);
            return true;
        }
        return false;
    }

    /** As {@link #releaseBehindRear()}, telling nobody. */
    private boolean retainBehindRear() {
        if (!running.isOnNetwork()) {
            return false;
        }
        TrackRoute route = running.route();
        double rear = Math.max(0.0, running.headAt(dispatcher.time()) - running.lengthM());
        if (rear == retainedRearM && route == retainedRoute) {
            return false;
        }
        retainedRearM = rear;
        retainedRoute = route;
        boolean released = dispatcher.interlocking().retainAhead(train, route, rear);
        if (released && follower != null) {
            follower.takeOverFromTrainAhead();
        }
        return released;
    }

    /**
     * Reserves what the train ahead, which this one follows by its motion, has just released, at once: as far as
     * free, up to where dispatching's locks let it at its last request and it needs, so that its reservation runs on
     * to that train's rear between its looks. Not while it asks for authority itself (it reserves right after).
     */
    private void takeOverFromTrainAhead() {
        if (updating || followed == null || authorityFixed || !running.isOnNetwork()) {
            return;
        }
        double upTo = Math.min(lastGateM, running.neededUpToM());
        if (upTo > authorityM + EPS_M) {
            authorityM = Math.max(authorityM, dispatcher.interlocking().reserveAsFarAsFree(train, running.route(),
                    authorityM, upTo));
        }
    }

    // ---------------------------------------------------------------- following the train ahead by its motion

    /**
     * The train has been given a new motion: the train that follows it by its motion is told at once (its plan was
     * checked against the old one).
     */
    public void motionChanged() {
        MovementAuthority behind = follower;
        if (behind != null) {
            behind.running.trainAheadChangedMotion();
        }
    }

    /**
     * Follows the train at whose rear the stop point was found just now ({@link #distanceToStopM}) by its motion: this
     * train is told when that one's motion changes ({@link RunningTrain#trainAheadChangedMotion}), reserves up to
     * its rear however far, and takes over what it releases at once. A train is followed so by one
     * train at a time.
     *
     * @param on true to follow, false to stop following
     * @return true if the train now follows the train ahead so
     */
    public boolean followAhead(boolean on) {
        MovementAuthority ahead = on ? resolveStopAhead() : null;
        if (followed != null && followed != ahead) {
            if (followed.follower == this) {
                followed.follower = null;
            }
            followed = null;
        }
        if (ahead == null || (ahead.follower != null && ahead.follower != this)) {
            return false;
        }
        ahead.follower = this;
        followed = ahead;
        return true;
    }

    /** @return true while the train follows the train ahead by its motion ({@link #followAhead}) */
    public boolean followsAhead() {
        return followed != null;
    }

    /**
     * How far the stop point found just now at the rear of the train ahead ({@link #distanceToStopM}) moves on by a
     * later time, by that train's motion as it is now: its head's run from now, up to the end of the track that rear
     * is on (beyond, another train might come between them).
     *
     * @param timeS a model time, s
     * @return metres, &gt;= 0, nondecreasing in time; NaN if the stop point is not at the rear of a train ahead
     *     running the same way on the same track, or was not found at this instant
     */
    public double stopAdvanceM(double timeS) {
        MovementAuthority ahead = resolveStopAhead();
        double now = dispatcher.time();
        if (ahead == null || !ahead.running.isOnNetwork() || !running.isOnNetwork()) {
            return Double.NaN;
        }
        TrackRoute route = running.route();
        int leg = route.legIndexAt(Math.max(0.0, Math.min(stopAheadRearM, route.length())));
        // Beyond the end of its route a train that runs on is taken over by the next block: no stop there.
        double room = leg == route.legCount() - 1 && running.runsOn() ? Double.POSITIVE_INFINITY
                : Math.max(0.0, route.leg(leg).endM() - stopAheadRearM);
        double run = ahead.running.plannedHeadAt(Math.max(now, timeS)) - stopAheadHeadM;
        return run >= 0.0 ? Math.min(run, room) : 0.0;
    }

    /**
     * The speed at which the stop point found just now at the rear of the train ahead moves on at a later time, by
     * that train's motion as it is now, with whether it never slows between two times: what bounds the stop point
     * between two instants from below ({@link #stopAdvanceM}).
     *
     * @param fromS a model time, s, not before now
     * @param toS a later one, s
     * @return the speed at {@code fromS}, m/s, if the stop point moves on at no less until {@code toS} (up to the end
     *     of the track it may advance to); NaN if it may slow, or is not known
     */
    public double stopSpeedIfNotSlowingMps(double fromS, double toS) {
        MovementAuthority ahead = resolveStopAhead();
        if (ahead == null || !ahead.running.isOnNetwork() || !running.isOnNetwork()
                || !ahead.running.speedsUpOrHoldsBetween(fromS, toS)) {
            return Double.NaN;
        }
        // Held at the end of the track that rear is on, the stop point stops there: not known to move on past.
        TrackRoute route = running.route();
        int leg = route.legIndexAt(Math.max(0.0, Math.min(stopAheadRearM, route.length())));
        boolean capped = !(leg == route.legCount() - 1 && running.runsOn());
        if (capped && ahead.running.plannedHeadAt(toS) - stopAheadHeadM >= route.leg(leg).endM() - stopAheadRearM) {
            return Double.NaN;
        }
        return ahead.running.speedAt(fromS);
    }

    /**
     * Notes the train ahead at whose rear the stop point lies, if it runs the same way on the same track as this
     * train's route there: what {@link #stopAdvanceM} reads.
     */
    private void noteStopAhead(MovementAuthority ahead, double s, double free, double stop) {
        // Only noted here; the rest found for the few that ask, at this instant (resolveStopAhead).
        stopAhead = null;
        stopAheadAtS = dispatcher.time();
        boolean atRear = ahead != null && signalsM.length == 0 && !authorityFixed && free < Double.POSITIVE_INFINITY
                && Math.abs(stop - (free - dispatcher.safetyMarginM())) <= 1e-3;
        stopAheadCandidate = atRear ? ahead : null;
        stopAheadRearM = s + free;
    }

    /** The train ahead noted at this instant by {@link #noteStopAhead}, if its rear is the stop point; else null. */
    private MovementAuthority resolveStopAhead() {
        if (stopAheadAtS != dispatcher.time()) {
            return null;
        }
        MovementAuthority ahead = stopAheadCandidate;
        if (ahead == null) {
            return stopAhead;
        }
        stopAheadCandidate = null;
        TrackRoute route = running.route();
        double rearM = stopAheadRearM;
        TrackRoute aheadRoute = ahead.running.route();
        double aheadRear = ahead.running.headAt(stopAheadAtS) - ahead.running.lengthM();
        if (rearM > route.length() || aheadRoute == null) {
            return null;
        }
        TrackRoute.Leg mine = route.leg(route.legIndexAt(Math.max(0.0, rearM)));
        TrackRoute.Leg theirs = aheadRoute.leg(aheadRoute.legIndexAt(Math.max(0.0, Math.min(aheadRear,
                aheadRoute.length()))));
        if (mine.track() != theirs.track() || mine.direction() != theirs.direction()) {
            return null;
        }
        stopAhead = ahead;
        stopAheadHeadM = ahead.running.headAt(stopAheadAtS);
        return ahead;
    }


    /**
     * Records where the train is now in the occupancy.
     *
     * @return true if that changed the record
     */
    public boolean updateOccupancy() {
        if (!running.isOnNetwork()) {
            return false;
        }
        double now = dispatcher.time();
        TrackRoute route = running.route();
        if (now == occupiedAtS && route == occupiedRoute) {
            // Recorded at this instant already, where the head still is (a new motion starts where the old one is):
            // the supervision, the calculation and the followers ask again and again at the same instant.
            return false;
        }
        occupiedAtS = now;
        occupiedRoute = route;
        return dispatcher.occupancy().occupy(train, route, running.headAt(now), running.lengthM());
    }

    // ---------------------------------------------------------------- where the train must stand

    /**
     * Where the train must stand, from its head: its stop target, the end of its authority, or the safety margin
     * behind the tail of the train ahead, whichever is nearest.
     *
     * @param stopTargetM the route distance of its stop target, m (+∞ if none)
     * @return metres ahead (negative after an overrun), +∞ if nothing ahead
     */
    public double distanceToStopM(double stopTargetM) {
        if (!running.isOnNetwork()) {
            return 0.0;
        }
        double now = dispatcher.time();
        // Asked again at the same instant with nothing recorded or reserved anywhere since, the answer is the same:
        // the calculation and a re-plan asked for at the supervision both ask at each second on moving block.
        if (stopQuery.sameAs(this, now, stopTargetM)) {
            return stopQuery.distanceM;
        }
        double d = findDistanceToStopM(stopTargetM);
        stopQuery.remember(this, now, stopTargetM, d);
        return d;
    }

    /** What {@link #distanceToStopM(double)} finds: the records brought up to now, the authority extended. */
    private double findDistanceToStopM(double stopTargetM) {
        updateOccupancy();
        double s = running.headAt(dispatcher.time());
        NetworkOccupancy occupancy = dispatcher.occupancy();
        double free = occupancy.freeDistanceAhead(train, Double.POSITIVE_INFINITY);
        DispatchedTrain ahead = occupancy.lastOccupantAhead();
        MovementAuthority aheadAuthority = ahead == null || ahead == train ? null : ahead.getMovementAuthority();
        if (aheadAuthority != null && aheadAuthority.running.isOnNetwork()) {
            // Its recorded place may be up to a supervision old: where it is now lets this train
            // follow closer, and on moving block reserve up to its rear as it is now.
            if (aheadAuthority.updateOccupancy()) {
                free = occupancy.freeDistanceAhead(train, Double.POSITIVE_INFINITY);
            }
            if (!authorityFixed && signalsM.length == 0) {
                update(false);
            }
        } else {
            aheadAuthority = null;
        }
        double stop = Math.min(Math.min(stopTargetM - s, toAuthority(s)), free - dispatcher.safetyMarginM());
        noteStopAhead(aheadAuthority, s, free, stop);
        return stop;
    }

    /**
     * Where the train must stand at a place that stays where it is: its stop target, or the end of its
     * authority where that is a signal or the route's end.
     *
     * @param stopTargetM the route distance of its stop target, m (+∞ if none)
     * @return metres ahead of the head (negative after an overrun), +∞ if nowhere
     */
    public double distanceToStopTargetM(double stopTargetM) {
        if (!running.isOnNetwork()) {
            return 0.0;
        }
        double s = running.headAt(dispatcher.time());
        return Math.min(stopTargetM - s, authorityFixed ? toAuthority(s) : Double.POSITIVE_INFINITY);
    }

    /**
     * Metres from the head to the end of the authority (less the safety margin where that end is another train's),
     * or +∞ where a move that runs on reaches the end of its route with it: there the next block takes the train
     * over.
     */
    private double toAuthority(double s) {
        if (running.runsOn() && authorityM >= running.route().length() - EPS_M) {
            return Double.POSITIVE_INFINITY;
        }
        return authorityM - s - (authorityFixed ? 0.0 : dispatcher.safetyMarginM());
    }

    // ---------------------------------------------------------------- read-only view

    /** @return how far along its route the track is reserved for the train, m */
    public double distanceM() {
        return authorityM;
    }

    /** @return true while the authority falls short of what the train needs because track ahead is taken */
    public boolean isWaitingForRoute() {
        return waitingForRoute;
    }

    /** @return since when the train has stood still waiting for a route, s (NaN if it is not) */
    public double waitingSinceS() {
        return waitingSinceS;
    }

    /** @return true while the train is on the network */
    public boolean isOnNetwork() {
        return running.isOnNetwork();
    }

    /** @return the train it is the authority of */
    public DispatchedTrain train() {
        return train;
    }

    /** @return what the authority reads of the train's motion */
    RunningTrain running() {
        return running;
    }

    /** @return the dispatching the authority belongs to */
    Dispatcher dispatcher() {
        return dispatcher;
    }

    /** @return true if the authority ends at a signal or the route's end, false at another train's moving reservation */
    public boolean endsAtFixedPlace() {
        return authorityFixed;
    }

    /** @return true while dispatching's order (not a reservation) holds the authority short */
    boolean isRefusedByGate() {
        return refusedByGate;
    }

    /** @return when the train last asked for authority, s (NaN before it first did) */
    double lastAskedS() {
        return request.timeS;
    }

    /** @return the model time now, s */
    double dispatcherTime() {
        return dispatcher.time();
    }

    @Override
    public String toString() {
        return "movement authority of " + train + " to " + authorityM + " m";
    }
}
