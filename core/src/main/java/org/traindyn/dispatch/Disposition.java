package org.traindyn.dispatch;

import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackEndpoint;
import org.traindyn.network.TrackRoute;
import org.traindyn.network.TrackUse;

/**
 * The dispatcher's answer to a train asking for the next stretch of its route (MATSim railsim's disposition): a train
 * enters single line only when it holds all of it in its direction up to a place where it can stand clear (a track
 * of a passing place, a terminal track, its target), locked for it and its followers and closed to trains of the
 * other direction; at a passing place it is given a track that is free in its direction and that it fits, the
 * preferred one for its use; the last free track of a place is kept for the other direction while a train of that
 * direction heads there; and trains wanting the same single line at once are ordered by the rules, under priorities
 * a train of higher order coming behind passing another at the place where that one stands. One per simulation; not
 * thread-safe.
 */
final class Disposition {

    private static final double EPS_M = 1e-6;

    private final Dispatcher dispatcher;
    private LineLayout layout;
    private boolean anyToDispatch;
    private DispatchingRules rules = DispatchingRules.firstComeFirstServed();
    private final Map<DispatchedTrain, Integer> priorities = new IdentityHashMap<>();
    private final Map<DispatchedTrain, Double> plannedS = new IdentityHashMap<>();
    /** The route of each train's next move, where it is known before the move begins (a stop, then on). */
    private final Map<DispatchedTrain, TrackRoute> onward = new IdentityHashMap<>();
    /** What the last refused request met: the trains in the way and the refusal in words. */
    private final List<DispatchedTrain> refusedBy = new ArrayList<>();
    private String refusal;

    Disposition(Dispatcher dispatcher) {
        this.dispatcher = dispatcher;
    }

    private LineLayout layout() {
        if (layout == null || layout.outdated(dispatcher.network())) {
            layout = LineLayout.of(dispatcher.network());
            anyToDispatch = layout.anyToDispatch();
        }
        return layout;
    }

    void setRules(DispatchingRules r) {
        this.rules = r;
    }

    DispatchingRules rules() {
        return rules;
    }

    void setPriority(DispatchedTrain t, int priority) {
        priorities.put(t, priority);
    }

    int priority(DispatchedTrain t) {
        Integer p = priorities.get(t);
        return p == null ? 0 : p;
    }

    void setPlannedS(DispatchedTrain t, double s) {
        plannedS.put(t, s);
    }

    double plannedS(DispatchedTrain t) {
        Double p = plannedS.get(t);
        return p == null || Double.isNaN(p) ? Double.POSITIVE_INFINITY : p;
    }

    void forget(DispatchedTrain t) {
        priorities.remove(t);
        plannedS.remove(t);
        onward.remove(t);
    }

    void setOnward(DispatchedTrain t, TrackRoute r) {
        if (r == null) {
            onward.remove(t);
        } else {
            onward.put(t, r);
        }
    }

    /** A train has begun a move: the onward route it was given is its route now, once the move runs on it. */
    void newRoute(DispatchedTrain t, TrackRoute route) {
        TrackRoute o = onward.get(t);
        if (o != null && route.contains(o.lastLeg().track())) {
            onward.remove(t);
        }
    }

    /**
     * A train's way ahead as dispatching foresees it: its route, and beyond the end of its move the route of its next
     * move where that is known (given only as far as both are given).
     */
    private TrackRoute wayAhead(MovementAuthority u) {
        TrackRoute r = u.running().route();
        TrackRoute o = onward.get(u.train());
        if (o == null || r.lastLeg().track() != o.firstLeg().track()) {
            return r;
        }
        try {
            TrackRoute joined = dispatcher.network().concat(r.withMarks(r.startDistanceM(), r.length()), o);
            return r.isFound() && o.isFound() ? joined : joined.withMarks(joined.startDistanceM(),
                    joined.endDistanceM());
        } catch (RuntimeException e) {
            return r;
        }
    }

    // ---------------------------------------------------------------- the gate

    /**
     * How far along its route a train may extend its movement authority: the end of the direction locks it holds
     * from its head on; asks for the next stretch (and the next) where the train needs more than it holds.
     *
     * @param a the train's authority
     * @param headM its head, route distance, m
     * @param horizonM how far it needs its authority now, m
     * @param mayReroute whether the train's route may be changed now (another track of a passing place)
     * @return the route distance up to which it may reserve, m (+∞ where nothing needs locking); after a refusal
     *     {@link #noteRefusal} records it
     */
    double gate(MovementAuthority a, double headM, double horizonM, boolean mayReroute) {
        refusedBy.clear();
        refusal = null;
        if (!rules.dispatches() || !anyToDispatch && layout != null && !layout.outdated(dispatcher.network())) {
            return Double.POSITIVE_INFINITY;
        }
        layout();
        if (!anyToDispatch) {
            return Double.POSITIVE_INFINITY;
        }
        for (int guard = 0; guard < 1000; guard++) {
            TrackRoute route = a.running().route();
            double g = lockedUpTo(a, route, headM);
            if (g >= horizonM - EPS_M) {
                return g;
            }
            Run run = planRun(a, route, g, a.running().neededUpToM(), mayReroute, null);
            if (run == null) {
                return g;
            }
            if (!run.feasible) {
                refuse(run);
                return g;
            }
            if (behindATrainWithoutTheRun(a, run, headM) || standsInTheWayOnward(a, run) || leadsIntoDeadlock(a, run)
                    || !precedes(a, run)) {
                return g;
            }
            grant(a, run);
        }
        return lockedUpTo(a, a.running().route(), headM);
    }

    /**
     * Whether a train ahead on the route, before the run's single line, stands in the way without holding that line
     * itself: this train cannot get to the line before it, and locking the line and the place beyond now would keep
     * room there for a train that cannot use it first (the one ahead was then refused it for want of room).
     */
    private boolean behindATrainWithoutTheRun(MovementAuthority a, Run run, double headM) {
        NetworkOccupancy occ = dispatcher.occupancy();
        double gap = run.fromM - headM;
        if (run.lines.isEmpty() || !(gap > EPS_M) || !occ.isOccupying(a.train())) {
            return false;
        }
        double free = occ.freeDistanceAhead(run.route, headM, gap, a.train());
        DispatchedTrain ahead = occ.lastOccupantAhead();
        if (!(free < gap - EPS_M) || ahead == null) {
            return false;
        }
        List<DispatchedTrain> owners = new ArrayList<>();
        for (RailwayTrack t : run.lines.get(0).tracks) {
            dispatcher.interlocking().locksOn(t, owners);
        }
        if (owners.contains(ahead)) {
            // The train ahead holds the line in this direction: this one may follow it.
            return false;
        }
        refusedBy.clear();
        refusedBy.add(ahead);
        refusal = String.format(Locale.ROOT, "%s: behind %s, which has not got it yet", describe(run, null), ahead);
        return true;
    }

    /** Where the train's locks from a point on end, skipping track that needs none. */
    private double lockedUpTo(MovementAuthority a, TrackRoute route, double fromM) {
        Interlocking il = dispatcher.interlocking();
        double needed = a.running().neededUpToM();
        double g = fromM;
        while (g < needed - EPS_M) {
            double l = il.lockedUpTo(a.train(), route, g);
            if (l > g + EPS_M) {
                g = l;
                continue;
            }
            TrackRoute.Leg leg = route.leg(route.legIndexAt(Math.min(g + EPS_M, route.length())));
            if (layout.sectionOf(leg.track()).kind == LineLayout.Kind.ALONE && leg.endM() > g + EPS_M) {
                g = leg.endM();
                continue;
            }
            break;
        }
        return g >= needed - EPS_M ? Double.POSITIVE_INFINITY : g;
    }

    /** Records the last refusal in the interlocking, where waits and deadlocks read it. */
    void noteRefusal(MovementAuthority a) {
        if (refusal != null && !refusedBy.isEmpty()) {
            dispatcher.interlocking().noteRefusal(a.train(), refusedBy, refusal);
        }
    }

    /** @return true if the last {@link #gate} call was refused (rather than holding everything needed) */
    boolean refused() {
        return refusal != null;
    }

    // ---------------------------------------------------------------- runs

    /** A stretch to lock at once: single line up to the next place to stand, on a route (maybe another). */
    private static final class Run {
        TrackRoute route;
        double fromM;
        double toM;
        /** The single-line sections of the run, each with the way it is run (+1 along the section, −1 against). */
        final List<LineLayout.Section> lines = new ArrayList<>();
        final List<Integer> lineWays = new ArrayList<>();
        boolean feasible;
        List<DispatchedTrain> blockers = new ArrayList<>();
        String why;
        /** The track of the passing place the run ends on (the one chosen), and all of the place's, or null. */
        LineLayout.Section place;
        List<LineLayout.Section> placeTracks;
    }

    /**
     * The next stretch a train would lock from a point of its route, with the track of the passing place at its
     * end chosen; feasible or not, with what is in the way.
     *
     * @param ignoreOn sections whose locks do not count (asking whether a contender could go if they were free)
     */
    private Run planRun(MovementAuthority a, TrackRoute route, double fromM, double needed, boolean choose,
                        Set<LineLayout.Section> ignoreOn) {
        int first = route.legIndexAt(Math.min(fromM + EPS_M, route.length()));
        int i = first;
        Run run = new Run();
        LineLayout.Section placeSection = null;
        int placeFrom = -1;
        int placeTo = -1;
        while (i < route.legCount()) {
            TrackRoute.Leg leg = route.leg(i);
            LineLayout.Section sec = layout.sectionOf(leg.track());
            if (sec.kind == LineLayout.Kind.ALONE) {
                return null;
            }
            int j = i;
            while (j < route.legCount() && layout.sectionOf(route.leg(j).track()) == sec) {
                j++;
            }
            if (sec.kind == LineLayout.Kind.LINE) {
                run.lines.add(sec);
                run.lineWays.add(layout.signOf(leg.track()) * leg.direction().sign());
                i = j;
                if (route.leg(j - 1).endM() >= needed - EPS_M) {
                    break;
                }
                continue;
            }
            placeSection = sec;
            placeFrom = i;
            placeTo = j;
            i = j;
            break;
        }
        run.route = route;
        run.fromM = fromM;
        run.toM = Math.min(needed, route.leg(Math.max(first, i - 1)).endM());
        if (!(run.toM > fromM + EPS_M)) {
            return null;
        }
        boolean inside = placeSection != null && fromM > route.leg(placeFrom).startM() + EPS_M;
        List<Candidate> candidates = candidates(a, route, placeSection, placeFrom, placeTo, choose && !inside);
        Run best = null;
        for (Candidate c : candidates) {
            Run r = c.route == route ? run : withRoute(run, c, placeFrom);
            r.place = c.section;
            r.placeTracks = c.place;
            check(a, r, c, ignoreOn);
            if (r.feasible) {
                return r;
            }
            if (best == null) {
                best = r;
            }
        }
        if (candidates.isEmpty()) {
            check(a, run, null, ignoreOn);
            return run;
        }
        return best;
    }

    /** The run on another route: the same single line, then the other track of the place, to its end. */
    private static Run withRoute(Run base, Candidate c, int placeFrom) {
        Run run = new Run();
        run.route = c.route;
        run.fromM = base.fromM;
        run.lines.addAll(base.lines);
        run.lineWays.addAll(base.lineWays);
        run.toM = c.route.leg(placeFrom + c.section.tracks.size() - 1).endM();
        return run;
    }

    /** A track of a passing place a train may be given, and the route through it. */
    private static final class Candidate {
        final LineLayout.Section section;
        final TrackRoute route;
        /** The direction of travel on each of the section's tracks, in the train's way. */
        final Map<RailwayTrack, Direction> way;
        final List<LineLayout.Section> place;
        final List<Map<RailwayTrack, Direction>> placeWays;
        /** How much of the section trains can stand on: up to its last signal for the train's way, or all, m. */
        final double usableM;

        Candidate(LineLayout.Section section, TrackRoute route, Map<RailwayTrack, Direction> way,
                  List<LineLayout.Section> place, List<Map<RailwayTrack, Direction>> placeWays, double usableM) {
            this.section = section;
            this.route = route;
            this.way = way;
            this.place = place;
            this.placeWays = placeWays;
            this.usableM = usableM;
        }
    }

    /**
     * The tracks of the passing place at the end of a run the train may take, best first: the track of its route
     * alone where its route is given or it stops there; else each track of the place that it fits before those it
     * does not, free ones before ones taken in its direction, then the one meant for it.
     */
    private List<Candidate> candidates(MovementAuthority a, TrackRoute route, LineLayout.Section place, int from,
                                       int to, boolean choose) {
        List<Candidate> out = new ArrayList<>();
        if (place == null) {
            return out;
        }
        RailwayNetwork net = dispatcher.network();
        if (from < 1 || to >= route.legCount()) {
            // The train starts on the place, or its route ends there: the track is the route's.
            out.add(new Candidate(place, route, waysOn(route, from, to), List.of(place),
                    List.of(waysOn(route, from, to)), usableM(net, route, from, to)));
            return out;
        }
        TrackRoute.Leg before = route.leg(from - 1);
        TrackRoute.Leg after = route.leg(to);
        TrackEndpoint arriving = before.track().endpoint(before.direction().exitEnd());
        TrackEndpoint leaving = after.track().endpoint(after.direction().entryEnd());
        List<LineLayout.Section> alts = layout.alternatives(net, arriving, leaving);
        if (!alts.contains(place)) {
            alts.add(0, place);
        }
        List<Map<RailwayTrack, Direction>> ways = new ArrayList<>();
        List<TrackRoute> routes = new ArrayList<>();
        List<Double> usable = new ArrayList<>();
        for (LineLayout.Section s : alts) {
            if (s == place) {
                routes.add(route);
                ways.add(waysOn(route, from, to));
                usable.add(usableM(net, route, from, to));
                continue;
            }
            List<RailwayTrack> tracks = tracksFrom(s, arriving, net);
            TrackRoute r = net.replaceLegs(route, from, to, tracks);
            routes.add(r);
            ways.add(waysOn(r, from, from + tracks.size()));
            usable.add(usableM(net, r, from, from + tracks.size()));
        }
        boolean mayChoose = choose && route.isFound() && route.endDistanceM() > route.leg(to - 1).endM() + EPS_M;
        double length = a.running().lengthM();
        List<Integer> order = new ArrayList<>();
        for (int k = 0; k < alts.size(); k++) {
            if (mayChoose || alts.get(k) == place) {
                order.add(k);
            }
        }
        Interlocking il = dispatcher.interlocking();
        // A track that a train coming the other way must take (its route through the place is given) is left to it
        // where another will do: taking it would leave the two no place to pass.
        boolean[] needed = new boolean[alts.size()];
        if (mayChoose) {
            for (int k : order) {
                needed[k] = mustTakeComingTheOtherWay(a, ways.get(k));
            }
        }
        order.sort((x, y) -> {
            LineLayout.Section sx = alts.get(x);
            LineLayout.Section sy = alts.get(y);
            int fx = usable.get(x) >= length ? 0 : 1;
            int fy = usable.get(y) >= length ? 0 : 1;
            if (fx != fy) {
                return fx - fy;
            }
            int tx = taken(il, a.train(), sx, ways.get(x)) == Taken.FREE ? 0 : 1;
            int ty = taken(il, a.train(), sy, ways.get(y)) == Taken.FREE ? 0 : 1;
            // (A track taken in the train's own direction may still hold it behind the trains there: see check.)
            if (tx != ty) {
                return tx - ty;
            }
            if (needed[x] != needed[y]) {
                return needed[x] ? 1 : -1;
            }
            int px = preference(net, sx);
            int py = preference(net, sy);
            if (px != py) {
                return px - py;
            }
            return Integer.compare(x, y);
        });
        for (int k : order) {
            out.add(new Candidate(alts.get(k), routes.get(k), ways.get(k), alts, ways, usable.get(k)));
        }
        return out;
    }

    /**
     * Whether a train on the network coming the other way has its way ahead given through a track of a passing place
     * (it may not be given another there).
     *
     * @param a the train choosing
     * @param mine the ways it would run the candidate track's pieces
     * @return true if such a train must take that track
     */
    private boolean mustTakeComingTheOtherWay(MovementAuthority a, Map<RailwayTrack, Direction> mine) {
        double now = dispatcher.time();
        List<? extends DispatchedTrain> trains = dispatcher.trains();
        for (int n = 0; n < trains.size(); n++) {
            MovementAuthority u = trains.get(n).getMovementAuthority();
            if (u == null || u == a || !u.isOnNetwork()) {
                continue;
            }
            TrackRoute r = wayAhead(u);
            for (int i = r.legIndexAt(Math.min(Math.max(0.0, u.running().headAt(now) - u.running().lengthM()),
                    r.length())); i < r.legCount(); i++) {
                TrackRoute.Leg leg = r.leg(i);
                Direction d = mine.get(leg.track());
                if (d != null && d != leg.direction()) {
                    // Given there: its route was given, or it ends on the place.
                    if (!(r.isFound() && r.endDistanceM() > leg.endM() + EPS_M)) {
                        return true;
                    }
                    break;
                }
            }
        }
        return false;
    }

    /**
     * How far into a place's track a train can stand behind trains taking a length of it at its far end, m: all of
     * what they leave on moving block; with signals only up to the last signal before them (trains never share a
     * block).
     */
    private static double roomBehindM(RailwayNetwork net, Candidate c, double takenM) {
        TrackRoute r = c.route;
        int from = -1;
        int to = -1;
        for (int i = 0; i < r.legCount(); i++) {
            if (c.section.tracks.contains(r.leg(i).track())) {
                from = from < 0 ? i : from;
                to = i + 1;
            }
        }
        double a = r.leg(from).startM();
        double b = r.leg(to - 1).endM();
        double free = c.usableM - takenM;
        boolean any = false;
        double best = 0.0;
        for (double d : net.signalDistancesAlong(r)) {
            if (d > a + EPS_M && d <= b + EPS_M) {
                any = true;
                if (d - a <= free + EPS_M) {
                    best = Math.max(best, d - a);
                }
            }
        }
        return any ? best : free;
    }

    /** The length of the legs {@code from … to − 1} up to the last signal on them for the route's way, m. */
    private static double usableM(RailwayNetwork net, TrackRoute r, int from, int to) {
        double a = r.leg(from).startM();
        double b = r.leg(to - 1).endM();
        double last = b;
        boolean any = false;
        for (double d : net.signalDistancesAlong(r)) {
            if (d > a + EPS_M && d <= b + EPS_M) {
                last = d;
                any = true;
            }
        }
        return (any ? last : b) - a;
    }

    /** For a train running through: its main track first, tracks meant for stopping trains last. */
    private static int preference(RailwayNetwork net, LineLayout.Section s) {
        Optional<TrackUse> use = Optional.empty();
        for (RailwayTrack t : s.tracks) {
            Optional<TrackUse> u = net.preferredUse(t);
            if (u.isPresent()) {
                use = u;
            }
        }
        return !use.isPresent() ? 1 : use.get() == TrackUse.THROUGH ? 0 : 2;
    }

    /** The section's tracks in the order a train entering it at the switch of an end runs them. */
    private static List<RailwayTrack> tracksFrom(LineLayout.Section s, TrackEndpoint arriving, RailwayNetwork net) {
        List<RailwayTrack> tracks = new ArrayList<>(s.tracks);
        boolean fromStart = net.switchAt(arriving).orElse(null) == s.startSwitch
                && net.switchAt(arriving).get().connects(arriving, s.startEnd);
        if (!fromStart) {
            Collections.reverse(tracks);
        }
        return tracks;
    }

    private static Map<RailwayTrack, Direction> waysOn(TrackRoute r, int from, int to) {
        Map<RailwayTrack, Direction> m = new IdentityHashMap<>();
        for (int i = Math.max(0, from); i < Math.min(to, r.legCount()); i++) {
            m.put(r.leg(i).track(), r.leg(i).direction());
        }
        return m;
    }

    /** How a track of a passing place is held by other trains, as seen by a train running one way through it. */
    private enum Taken { FREE, OURS, THEIRS }

    private static Taken taken(Interlocking il, DispatchedTrain self, LineLayout.Section s,
                               Map<RailwayTrack, Direction> way) {
        boolean ours = false;
        for (RailwayTrack t : s.tracks) {
            Direction d = way.get(t);
            if (d == null) {
                // Not on the train's way (behind it, where it starts inside the section).
                continue;
            }
            int dirs = il.lockDirections(t, self);
            int mine = d == Direction.FORWARD ? 1 : 2;
            if ((dirs & ~mine) != 0) {
                return Taken.THEIRS;
            }
            ours |= dirs != 0;
        }
        return ours ? Taken.OURS : Taken.FREE;
    }

    /** Whether the run can be locked now: nothing locked against it, and a place left for the other direction. */
    private void check(MovementAuthority a, Run r, Candidate c, Set<LineLayout.Section> ignoreOn) {
        Interlocking il = dispatcher.interlocking();
        DispatchedTrain self = a.train();
        r.blockers = new ArrayList<>();
        for (int i = r.route.legIndexAt(Math.min(r.fromM + EPS_M, r.route.length())); i < r.route.legCount(); i++) {
            TrackRoute.Leg leg = r.route.leg(i);
            if (leg.startM() >= r.toM - EPS_M) {
                break;
            }
            LineLayout.Section sec = layout.sectionOf(leg.track());
            boolean ignoring = ignoreOn != null && ignoreOn.contains(sec);
            for (DispatchedTrain o : il.lockedAgainst(self, r.route, Math.max(r.fromM, leg.startM()),
                    Math.min(r.toM, leg.endM()), null)) {
                // Asked whether a contender could go: the trains already on the contested line will clear it.
                if (ignoring && occupies(o, sec)) {
                    continue;
                }
                if (!r.blockers.contains(o)) {
                    r.blockers.add(o);
                }
            }
        }
        if (!r.blockers.isEmpty()) {
            r.feasible = false;
            r.why = String.format(Locale.ROOT, "%s, held the other way (%s)", describe(r, c), names(r.blockers));
            return;
        }
        Taken t = c == null ? Taken.FREE : taken(il, self, c.section, c.way);
        if (t == Taken.THEIRS) {
            // Locked the other way by a train whose own run does not reach here (it stands there, say).
            r.feasible = false;
            r.blockers.addAll(holders(c.section, self));
            r.why = String.format(Locale.ROOT, "%s, held the other way (%s)", describe(r, c), names(r.blockers));
            return;
        }
        if (t == Taken.OURS) {
            // Trains of its own direction stand there, or will: it may follow them only if it fits in behind.
            List<DispatchedTrain> there = new ArrayList<>();
            double taken = standingLengthM(a, c.section, there);
            double room = roomBehindM(dispatcher.network(), c, taken);
            if (!there.isEmpty() && room < a.running().lengthM() - EPS_M) {
                r.feasible = false;
                r.blockers.addAll(there);
                r.why = String.format(Locale.ROOT, "%s: no room behind %s there", describe(r, c), names(there));
                return;
            }
        }
        if (c != null && c.place.size() >= 2 && t == Taken.FREE) {
            boolean othersOurs = true;
            for (int k = 0; k < c.place.size(); k++) {
                LineLayout.Section s = c.place.get(k);
                if (s != c.section && taken(il, self, s, c.placeWays.get(k)) != Taken.OURS) {
                    othersOurs = false;
                }
            }
            if (othersOurs) {
                DispatchedTrain coming = headingTheOtherWay(a, c);
                if (coming != null) {
                    r.feasible = false;
                    r.blockers.add(coming);
                    r.why = String.format(Locale.ROOT, "%s: the last free track of the place, kept for %s coming the"
                            + " other way", describe(r, c), coming);
                    return;
                }
            }
        }
        r.feasible = true;
    }

    /** Whether a train waits for another: that one is in the way of its last refused request. */
    private boolean waitsFor(DispatchedTrain t, DispatchedTrain other) {
        if (!t.isWaitingForRoute()) {
            return false;
        }
        Interlocking il = dispatcher.interlocking();
        for (int i = 0, n = il.blockerCount(t); i < n; i++) {
            if (il.blocker(t, i) == other) {
                return true;
            }
        }
        return false;
    }

    /** Whether a train is on a section now. */
    private boolean occupies(DispatchedTrain t, LineLayout.Section s) {
        for (RailwayTrack track : s.tracks) {
            if (dispatcher.occupancy().occupantsOn(track).contains(t)) {
                return true;
            }
        }
        return false;
    }

    /** The other trains holding locks on a section. */
    private List<DispatchedTrain> holders(LineLayout.Section s, DispatchedTrain self) {
        List<DispatchedTrain> out = new ArrayList<>();
        for (RailwayTrack t : s.tracks) {
            List<DispatchedTrain> owners = new ArrayList<>();
            dispatcher.interlocking().locksOn(t, owners);
            for (DispatchedTrain o : owners) {
                if (o != self && !out.contains(o)) {
                    out.add(o);
                }
            }
        }
        return out;
    }

    /** Adds the trains standing on a section's tracks that hold no lock there to a list of its holders. */
    private void addStanding(LineLayout.Section s, DispatchedTrain self, List<DispatchedTrain> out) {
        for (RailwayTrack t : s.tracks) {
            for (DispatchedTrain o : dispatcher.occupancy().occupantsOn(t)) {
                if (o != self && !out.contains(o)) {
                    out.add(o);
                }
            }
        }
    }

    /**
     * The length the trains standing on a section take, or that will stand there: those whose locks end there (not
     * running on through it), a safety margin each; a train running on to leave the network at the section's end
     * does not stand.
     */
    private double standingLengthM(MovementAuthority self, LineLayout.Section s, List<DispatchedTrain> there) {
        double now = dispatcher.time();
        double total = 0.0;
        Interlocking il = dispatcher.interlocking();
        for (DispatchedTrain t : holders(s, self.train())) {
            MovementAuthority u = t.getMovementAuthority();
            if (u == null || !u.isOnNetwork()) {
                continue;
            }
            TrackRoute r = u.running().route();
            double head = u.running().headAt(now);
            double rear = Math.max(0.0, head - u.running().lengthM());
            double exitM = Double.NaN;
            for (int i = r.legIndexAt(Math.min(rear, r.length())); i < r.legCount(); i++) {
                if (s.tracks.contains(r.leg(i).track())) {
                    exitM = r.leg(i).endM();
                }
            }
            if (Double.isNaN(exitM)) {
                continue;
            }
            double lockedTo = il.lockedUpTo(t, r, Math.min(head, r.length()));
            boolean endsThere = lockedTo <= exitM + EPS_M;
            boolean leaves = u.running().runsOn() && exitM >= r.length() - EPS_M;
            if (endsThere && !leaves) {
                there.add(t);
                total += u.running().lengthM() + dispatcher.safetyMarginM();
            }
        }
        return total;
    }

    private static String describe(Run r, Candidate c) {
        StringBuilder b = new StringBuilder();
        for (LineLayout.Section s : r.lines) {
            b.append(b.length() == 0 ? "" : ", ").append(s.name());
        }
        if (c != null) {
            b.append(b.length() == 0 ? "" : " and ").append(c.section.name());
        }
        return b.length() == 0 ? "the track ahead" : b.toString();
    }

    private static String names(List<DispatchedTrain> trains) {
        StringBuilder b = new StringBuilder();
        for (DispatchedTrain t : trains) {
            b.append(b.length() == 0 ? "" : ", ").append(t);
        }
        return b.toString();
    }

    /** A train on the network whose route ahead runs through the place the other way and that holds none of it. */
    private DispatchedTrain headingTheOtherWay(MovementAuthority self, Candidate c) {
        double now = dispatcher.time();
        List<? extends DispatchedTrain> trains = dispatcher.trains();
        for (int n = 0; n < trains.size(); n++) {
            DispatchedTrain t = trains.get(n);
            MovementAuthority ua = t.getMovementAuthority();
            if (ua == null || ua == self || !ua.isOnNetwork() || waitsFor(t, self.train())) {
                // (A train that waits for this one to go first needs no track kept for it.)
                continue;
            }
            TrackRoute r = ua.running().route();
            double head = ua.running().headAt(now);
            double needed = ua.running().neededUpToM();
            for (int i = r.legIndexAt(Math.min(head, r.length())); i < r.legCount(); i++) {
                TrackRoute.Leg leg = r.leg(i);
                if (leg.startM() >= needed - EPS_M) {
                    break;
                }
                for (int k = 0; k < c.place.size(); k++) {
                    Direction mine = c.placeWays.get(k).get(leg.track());
                    if (mine != null && c.place.get(k).tracks.contains(leg.track()) && leg.direction() != mine
                            && leg.endM() > head + EPS_M) {
                        return t;
                    }
                }
            }
        }
        return null;
    }

    // ---------------------------------------------------------------- the order

    /**
     * Whether the train may have the run before the others that want its single line: under first come, first
     * served, the one that has waited longest or gets there first; under priorities, one of higher priority (or
     * equal priority and planned earlier) that comes within the hold time goes first.
     */
    private boolean precedes(MovementAuthority a, Run run) {
        if (run.lines.isEmpty()) {
            return true;
        }
        double now = dispatcher.time();
        double keyA = key(a, run.fromM, now);
        boolean priorities = rules.order() == DispatchingRules.Order.PRIORITIES;
        Set<LineLayout.Section> contested = Collections.newSetFromMap(new IdentityHashMap<>());
        contested.addAll(run.lines);
        List<? extends DispatchedTrain> trains = dispatcher.trains();
        int indexA = -1;
        for (int n = 0; n < trains.size(); n++) {
            if (trains.get(n) == a.train()) {
                indexA = n;
            }
        }
        LineLayout.Section standsOn = priorities ? placeToStand(a, run) : null;
        for (int n = 0; n < trains.size(); n++) {
            DispatchedTrain t = trains.get(n);
            MovementAuthority u = t.getMovementAuthority();
            if (u == null || u == a || !u.isOnNetwork()) {
                continue;
            }
            if (standsOn != null && overtakes(a, run, standsOn, u, now)) {
                refusedBy.clear();
                refusedBy.add(t);
                refusal = String.format(Locale.ROOT, "%s, kept for %s, which %s and passes it at %s",
                        describe(run, null), t, priority(t) != priority(a.train()) ? "has priority"
                                : "is planned first", standsOn.name());
                return false;
            }
            TrackRoute r = u.running().route();
            double head = u.running().headAt(now);
            double g = lockedUpTo(u, r, head);
            if (!Double.isFinite(g)) {
                continue;
            }
            int meets = meets(run, u, r, g);
            if (meets > 0 && inTheWay(a, u, r, head, g)) {
                continue;
            }
            if (meets == 0 || (meets > 0 && !priorities)) {
                continue;
            }
            double keyU = key(u, g, now);
            boolean requesting = Math.min(u.running().neededUpToM(), head + u.running().approachDistanceM())
                    >= g - EPS_M;
            boolean first;
            if (priorities && keyU <= now + rules.holdS()) {
                int pu = priority(t);
                int pa = priority(a.train());
                double plu = plannedS(t);
                double pla = plannedS(a.train());
                if (pu != pa) {
                    first = pu > pa;
                } else if (plu != pla) {
                    first = plu < pla;
                } else {
                    first = meets < 0 && requesting && (keyU < keyA || (keyU == keyA && n < indexA));
                }
            } else {
                first = meets < 0 && requesting && (keyU < keyA || (keyU == keyA && n < indexA));
            }
            if (!first || waitsFor(u, a)) {
                continue;
            }
            Run theirs = planRun(u, r, g, u.running().neededUpToM(), true, contested);
            if (theirs == null || !theirs.feasible) {
                continue;
            }
            refusedBy.clear();
            refusedBy.add(t);
            refusal = String.format(Locale.ROOT, "%s, kept for %s, which %s", describe(run, null), t,
                    priorities && priority(t) != priority(a.train()) ? "has priority"
                            : priorities && plannedS(t) != plannedS(a.train()) ? "is planned first" : "came first");
            return false;
        }
        return true;
    }

    /**
     * Whether a train is waiting and its last refusal named the other: the line is then not kept for it against that
     * other, which is in its way (it could not use the line first, and keeping it would close a cycle of waits).
     */
    private boolean waitsFor(MovementAuthority u, MovementAuthority other) {
        if (!u.isWaitingForRoute()) {
            return false;
        }
        Interlocking il = dispatcher.interlocking();
        for (int i = 0, n = il.blockerCount(u.train()); i < n; i++) {
            if (il.blocker(u.train(), i) == other.train()) {
                return true;
            }
        }
        return false;
    }

    /**
     * The track of a passing place a train stands on, or will stand on if it is refused the run: the one its locks
     * end on, just before the run's single line, if it fits there, up to the last signal for its way; else null.
     */
    private LineLayout.Section placeToStand(MovementAuthority a, Run run) {
        TrackRoute route = run.route;
        if (run.fromM <= EPS_M) {
            return null;
        }
        int last = route.legIndexAt(Math.max(0.0, run.fromM - EPS_M));
        LineLayout.Section x = layout.sectionOf(route.leg(last).track());
        if (x.kind != LineLayout.Kind.PASSING || route.leg(last).endM() > run.fromM + EPS_M) {
            return null;
        }
        int first = last;
        while (first > 0 && layout.sectionOf(route.leg(first - 1).track()) == x) {
            first--;
        }
        double usable = usableM(dispatcher.network(), route, first, last + 1);
        return usable >= a.running().lengthM() - EPS_M ? x : null;
    }

    /**
     * Under priorities: whether a train coming behind in the same direction is to pass the train at the passing
     * place where that one stands (or will stand) before the run's single line. It does if its way runs through the
     * place on another track (or it may still be given one, a free one: its route was found, and it holds none of
     * the place yet), then on over that line the same way, it comes first by the order (higher priority, or equal
     * and planned earlier), and at its cruise speed it gets to the line within the hold time.
     */
    private boolean overtakes(MovementAuthority a, Run run, LineLayout.Section standsOn, MovementAuthority u,
                              double now) {
        DispatchedTrain self = a.train();
        DispatchedTrain other = u.train();
        int pu = priority(other);
        int pa = priority(self);
        if (pu < pa || pu == pa && !(plannedS(other) < plannedS(self))) {
            return false;
        }
        TrackRoute r = u.running().route();
        double head = u.running().headAt(now);
        double needed = u.running().neededUpToM();
        int i = r.legIndexAt(Math.min(head, r.length()));
        while (i < r.legCount() && r.leg(i).startM() < needed - EPS_M) {
            LineLayout.Section s = layout.sectionOf(r.leg(i).track());
            if (run.lines.contains(s)) {
                // On the line already, or running onto it elsewhere: it does not pass the train at its place.
                return false;
            }
            int j = i;
            while (j < r.legCount() && layout.sectionOf(r.leg(j).track()) == s) {
                j++;
            }
            if (s.kind == LineLayout.Kind.PASSING && i >= 1 && j < r.legCount()) {
                TrackRoute.Leg before = r.leg(i - 1);
                TrackRoute.Leg after = r.leg(j);
                List<LineLayout.Section> alts = layout.alternatives(dispatcher.network(),
                        before.track().endpoint(before.direction().exitEnd()),
                        after.track().endpoint(after.direction().entryEnd()));
                if (s == standsOn || alts.contains(standsOn)) {
                    if (s == standsOn ? !mayTakeAnother(u, r, i, j, alts, standsOn)
                            : taken(dispatcher.interlocking(), other, s, waysOn(r, i, j)) != Taken.FREE) {
                        return false;
                    }
                    double gate = r.leg(j - 1).endM();
                    if (meets(run, u, r, gate) <= 0) {
                        return false;
                    }
                    double v = Math.max(1.0, Math.max(u.running().speedAt(now), u.running().cruiseSpeedMps()));
                    return Math.max(0.0, gate - head) / v <= rules.holdS() && waitsAtMostFor(other, self)
                            && !comesTheOtherWay(a, run, u, alts, standsOn);
                }
            }
            i = j;
        }
        return false;
    }

    /**
     * Whether a train other than these two comes the other way towards the place or over the run's single line: the
     * train is then not held at the place (it would keep a track the other may need, and the line longer).
     */
    private boolean comesTheOtherWay(MovementAuthority a, Run run, MovementAuthority u, List<LineLayout.Section> alts,
                                     LineLayout.Section standsOn) {
        List<LineLayout.Section> place = new ArrayList<>(alts);
        if (!place.contains(standsOn)) {
            place.add(standsOn);
        }
        RailwayNetwork net = dispatcher.network();
        RailwaySwitch entered = null;
        for (TrackRoute.Leg leg : run.route.legs()) {
            if (standsOn.tracks.contains(leg.track())) {
                entered = net.switchAt(leg.track().endpoint(leg.direction().entryEnd())).orElse(null);
                break;
            }
        }
        double now = dispatcher.time();
        List<? extends DispatchedTrain> trains = dispatcher.trains();
        for (int n = 0; n < trains.size(); n++) {
            MovementAuthority w = trains.get(n).getMovementAuthority();
            if (w == null || w == a || w == u || !w.isOnNetwork()) {
                continue;
            }
            TrackRoute r = wayAhead(w);
            double needed = r == w.running().route() ? w.running().neededUpToM() : r.length();
            LineLayout.Section previous = null;
            for (int i = r.legIndexAt(Math.min(w.running().headAt(now), r.length())); i < r.legCount(); i++) {
                TrackRoute.Leg leg = r.leg(i);
                if (leg.startM() >= needed - EPS_M) {
                    break;
                }
                LineLayout.Section s = layout.sectionOf(leg.track());
                int k = run.lines.indexOf(s);
                if (k >= 0 && run.lineWays.get(k) != layout.signOf(leg.track()) * leg.direction().sign()) {
                    return true;
                }
                if (s != previous && place.contains(s) && entered != null
                        && net.switchAt(leg.track().endpoint(leg.direction().entryEnd())).orElse(null) != entered) {
                    // It runs into the place from its other end.
                    return true;
                }
                previous = s;
            }
        }
        return false;
    }

    /**
     * Whether a train standing for a route waits for nobody but another train (which is to clear its way), or does
     * not stand waiting: a train held up by others does not come when its speed says.
     */
    private boolean waitsAtMostFor(DispatchedTrain t, DispatchedTrain other) {
        if (!t.isWaitingForRoute() || t.getSpeedMps() > 0.0) {
            return true;
        }
        Interlocking il = dispatcher.interlocking();
        for (int i = 0, n = il.blockerCount(t); i < n; i++) {
            if (il.blocker(t, i) != other) {
                return false;
            }
        }
        return true;
    }

    /**
     * Whether a train whose way runs through a track of a place may still be given another: its route was found and
     * runs on beyond the place, it holds nothing of the place yet, and another of its tracks nobody else holds.
     */
    private boolean mayTakeAnother(MovementAuthority u, TrackRoute r, int from, int to, List<LineLayout.Section> alts,
                                   LineLayout.Section taken) {
        if (!r.isFound() || r.endDistanceM() <= r.leg(to - 1).endM() + EPS_M) {
            return false;
        }
        Interlocking il = dispatcher.interlocking();
        double head = Math.min(u.running().headAt(dispatcher.time()), r.length());
        double start = r.leg(from).startM();
        if (il.lockedUpTo(u.train(), r, head) > start + EPS_M || il.reservedUpTo(u.train(), r, head) > start + EPS_M) {
            return false;
        }
        List<LineLayout.Section> tracks = new ArrayList<>(alts);
        if (!tracks.contains(taken)) {
            tracks.add(taken);
        }
        return anotherFree(new PlaceOnRoute(tracks, taken, true), u.train());
    }

    /**
     * Whether another train's next stretch runs over the run's single line: −1 the other way, +1 the same way (a
     * train behind), 0 not at all.
     */
    private int meets(Run run, MovementAuthority u, TrackRoute r, double fromM) {
        double needed = u.running().neededUpToM();
        for (int i = r.legIndexAt(Math.min(fromM + EPS_M, r.length())); i < r.legCount(); i++) {
            TrackRoute.Leg leg = r.leg(i);
            if (leg.startM() >= needed - EPS_M) {
                break;
            }
            LineLayout.Section s = layout.sectionOf(leg.track());
            int k = run.lines.indexOf(s);
            if (k >= 0) {
                return run.lineWays.get(k) == layout.signOf(leg.track()) * leg.direction().sign() ? 1 : -1;
            }
            if (s.kind != LineLayout.Kind.LINE) {
                return 0;
            }
        }
        return 0;
    }

    /** Whether a train stands on another's way before that one's next stretch: it cannot be overtaken there. */
    private static boolean inTheWay(MovementAuthority a, MovementAuthority u, TrackRoute r, double headU, double g) {
        TrackRoute ra = a.running().route();
        double now = a.dispatcherTime();
        double headA = a.running().headAt(now);
        RailwayTrack atHead = ra.trackAt(Math.min(headA, ra.length()));
        RailwayTrack atRear = ra.trackAt(Math.max(0.0, headA - a.running().lengthM()));
        for (int i = r.legIndexAt(Math.min(headU, r.length())); i < r.legCount() && r.leg(i).startM() < g; i++) {
            if (r.leg(i).track() == atHead || r.leg(i).track() == atRear) {
                return true;
            }
        }
        return false;
    }

    /** When a train comes for a stretch: since it has stood waiting, else when it gets there at its speed now. */
    private static double key(MovementAuthority u, double gateM, double now) {
        double since = u.waitingSinceS();
        if (!Double.isNaN(since)) {
            return since;
        }
        double v = Math.max(u.running().speedAt(now), 1.0);
        return now + Math.max(0.0, gateM - u.running().headAt(now)) / v;
    }

    /** Locks the run for the train, on the route chosen for it. */
    private void grant(MovementAuthority a, Run run) {
        if (run.route != a.running().route()) {
            a.reroute(run.route);
        }
        dispatcher.interlocking().lock(a.train(), run.route, run.fromM, run.toM);
    }

    /** A passing place a route runs through: its tracks, the one the route takes, and whether it may take another. */
    private static final class PlaceOnRoute {
        final List<LineLayout.Section> tracks;
        final LineLayout.Section taken;
        final boolean mayChoose;

        PlaceOnRoute(List<LineLayout.Section> tracks, LineLayout.Section taken, boolean mayChoose) {
            this.tracks = tracks;
            this.taken = taken;
            this.mayChoose = mayChoose;
        }
    }

    /**
     * The places of a way joined of a move and the next (a stop, then on), the place where the move ends taken as
     * given: the train stops on that track, whatever the rest of its way may choose.
     */
    private static List<PlaceOnRoute> stoppingAt(List<PlaceOnRoute> places, TrackRoute move) {
        RailwayTrack end = move.lastLeg().track();
        for (int k = 0; k < places.size(); k++) {
            PlaceOnRoute p = places.get(k);
            if (p.mayChoose && p.taken.tracks.contains(end)) {
                places.set(k, new PlaceOnRoute(p.tracks, p.taken, false));
            }
        }
        return places;
    }

    /** The passing places a route runs through from a distance on (between its first and its last leg), in order. */
    private List<PlaceOnRoute> placesAhead(TrackRoute r, double fromM, double neededM) {
        List<PlaceOnRoute> out = new ArrayList<>();
        RailwayNetwork net = dispatcher.network();
        int i = r.legIndexAt(Math.min(Math.max(fromM, 0.0) + EPS_M, r.length()));
        while (i < r.legCount() && r.leg(i).startM() < neededM - EPS_M) {
            LineLayout.Section sec = layout.sectionOf(r.leg(i).track());
            int j = i;
            while (j < r.legCount() && layout.sectionOf(r.leg(j).track()) == sec) {
                j++;
            }
            if (sec.kind == LineLayout.Kind.PASSING && i == 0 && j < r.legCount()) {
                // The route begins on the place: the train stands there; its track is the one it is on.
                List<LineLayout.Section> alone = new ArrayList<>();
                alone.add(sec);
                out.add(new PlaceOnRoute(alone, sec, false));
            } else if (sec.kind == LineLayout.Kind.PASSING && i >= 1 && j < r.legCount()) {
                TrackRoute.Leg before = r.leg(i - 1);
                TrackRoute.Leg after = r.leg(j);
                List<LineLayout.Section> alts = layout.alternatives(net,
                        before.track().endpoint(before.direction().exitEnd()),
                        after.track().endpoint(after.direction().entryEnd()));
                if (!alts.contains(sec)) {
                    alts.add(sec);
                }
                out.add(new PlaceOnRoute(alts, sec, r.isFound() && r.endDistanceM() > r.leg(j - 1).endM() + EPS_M));
            }
            i = j;
        }
        return out;
    }

    /**
     * Whether the train, given the run, would meet a train coming the other way with no place left where the two
     * could pass: that train holds a track of a passing place further along the train's way, and at every passing
     * place from the run's on to that one both must take the same track (their routes are given, or the place has
     * one track). The train is then not given the run, and waits where it is; the other comes through first.
     */
    private boolean leadsIntoDeadlock(MovementAuthority a, Run run) {
        if (run.place == null || run.lines.isEmpty()) {
            // No single line to enter: the train is on its place already, or goes from one place to the next.
            return false;
        }
        List<PlaceOnRoute> mine = placesAhead(run.route, run.fromM, neededOn(a, run.route));
        TrackRoute myWay = run.route;
        TrackRoute onwardOfMine = onward.get(a.train());
        if (onwardOfMine != null && run.route.lastLeg().track() == onwardOfMine.firstLeg().track()) {
            // The move ends at a passing place and the next goes on from there: foresee both.
            try {
                TrackRoute both = dispatcher.network().concat(run.route.withMarks(run.route.startDistanceM(),
                        run.route.length()), onwardOfMine);
                mine = stoppingAt(placesAhead(both, run.fromM, both.length()), run.route);
                myWay = both;
            } catch (RuntimeException e) {
                // not joined: the move alone
            }
        }
        int first = -1;
        for (int k = 0; k < mine.size(); k++) {
            if (mine.get(k).taken == run.place) {
                first = k;
                break;
            }
        }
        if (first < 0) {
            return false;
        }
        Interlocking il = dispatcher.interlocking();
        double now = dispatcher.time();
        for (int k = first + 1; k < mine.size(); k++) {
            PlaceOnRoute further = mine.get(k);
            List<DispatchedTrain> there = holders(further.taken, a.train());
            int locking = there.size();
            addStanding(further.taken, a.train(), there);
            for (int n = 0; n < there.size(); n++) {
                DispatchedTrain o = there.get(n);
                MovementAuthority u = o.getMovementAuthority();
                // A train holding the track against this way, or standing on it (at a stop, where its locks have
                // ended): whether they can pass is decided by their ways ahead.
                if (u == null || !u.isOnNetwork() || n < locking && !lockedOtherWay(il, o, further.taken, myWay)) {
                    continue;
                }
                if (further.mayChoose && anotherFree(further, a.train())) {
                    continue;
                }
                // Their whole way ahead, not only what they need now: a train standing at its place needs little.
                TrackRoute r = wayAhead(u);
                List<PlaceOnRoute> theirs = placesAhead(r, u.running().headAt(now) - u.running().lengthM(),
                        r.length());
                if (r != u.running().route()) {
                    stoppingAt(theirs, u.running().route());
                }
                if (!canPass(mine.subList(first, k + 1), theirs)) {
                    refusedBy.clear();
                    refusedBy.add(o);
                    refusal = String.format(Locale.ROOT, "%s and %s: %s, coming the other way from %s, could not be"
                            + " passed before it", describe(run, null), run.place.name(), o, further.taken.name());
                    return true;
                }
            }
        }
        return false;
    }

    /**
     * Whether the train, given the run, could not go on from the place it ends at: the trains that hold its next
     * stretch against it need that very track of the place and have no other (two trains each standing where the
     * other must go).
     */
    private boolean standsInTheWayOnward(MovementAuthority a, Run run) {
        if (run.place == null || run.lines.isEmpty()) {
            return false;
        }
        Run next = planRun(a, run.route, run.toM, neededOn(a, run.route), true, null);
        if (next == null || next.feasible) {
            return false;
        }
        double now = dispatcher.time();
        for (DispatchedTrain o : next.blockers) {
            MovementAuthority u = o.getMovementAuthority();
            if (u == null || !u.isOnNetwork()) {
                continue;
            }
            TrackRoute r = wayAhead(u);
            double needed = r == u.running().route() ? u.running().neededUpToM() : r.length();
            boolean needsIt = false;
            double placeEndM = Double.NaN;
            for (int i = r.legIndexAt(Math.min(u.running().headAt(now), r.length())); i < r.legCount(); i++) {
                if (r.leg(i).startM() >= needed - EPS_M) {
                    break;
                }
                if (run.place.tracks.contains(r.leg(i).track())) {
                    needsIt = true;
                    placeEndM = r.leg(i).endM();
                }
            }
            // It could take another track of the place only if its route there is its own to choose.
            boolean mayChoose = r.isFound() && r.endDistanceM() > placeEndM + EPS_M;
            if (!needsIt || mayChoose && anotherFree(new PlaceOnRoute(run.placeTracks, run.place, true), o)) {
                continue;
            }
            refusedBy.clear();
            refusedBy.add(o);
            refusal = String.format(Locale.ROOT, "%s and %s: it could not go on from there, where %s, which holds its"
                    + " way on, must go", describe(run, null), run.place.name(), o);
            return true;
        }
        return false;
    }

    /** Whether a train holds a section locked against a route's direction on it. */
    private static boolean lockedOtherWay(Interlocking il, DispatchedTrain o, LineLayout.Section s, TrackRoute route) {
        for (TrackRoute.Leg leg : route.legs()) {
            if (s.tracks.contains(leg.track())) {
                List<DispatchedTrain> against = il.lockedAgainst(null, route, leg.startM(), leg.endM(), null);
                if (against.contains(o)) {
                    return true;
                }
            }
        }
        return false;
    }

    /** Whether a place has a track, besides the one taken, that nobody but a train holds. */
    private boolean anotherFree(PlaceOnRoute p, DispatchedTrain self) {
        Interlocking il = dispatcher.interlocking();
        for (LineLayout.Section s : p.tracks) {
            if (s == p.taken) {
                continue;
            }
            boolean free = true;
            for (RailwayTrack t : s.tracks) {
                free &= il.lockDirections(t, self) == 0;
            }
            if (free) {
                return true;
            }
        }
        return false;
    }

    /**
     * Whether two trains running towards each other through the same passing places can pass at one of them: they
     * take different tracks there, or one of them may choose another and the place has more than one. A place of
     * mine that is not on their way at all lets them pass too (they part before).
     */
    private static boolean canPass(List<PlaceOnRoute> mine, List<PlaceOnRoute> theirs) {
        for (PlaceOnRoute m : mine) {
            PlaceOnRoute t = null;
            for (PlaceOnRoute x : theirs) {
                if (x.tracks.contains(m.taken) || m.tracks.contains(x.taken)) {
                    t = x;
                }
            }
            if (t == null) {
                return true;
            }
            if (t.taken != m.taken || (m.mayChoose || t.mayChoose) && m.tracks.size() > 1) {
                return true;
            }
        }
        return false;
    }

    /** The route distance up to which the train needs its route, on another route of the same move. */
    private static double neededOn(MovementAuthority a, TrackRoute other) {
        TrackRoute now = a.running().route();
        double needed = a.running().neededUpToM();
        if (other == now) {
            return needed;
        }
        return needed >= now.length() - EPS_M ? other.length()
                : needed + other.endDistanceM() - now.endDistanceM();
    }

    /** Takes the refusal of a run as the last refusal. */
    private void refuse(Run run) {
        refusedBy.clear();
        refusedBy.addAll(run.blockers);
        refusal = run.why;
    }

    /**
     * Locks what a train entering the network stands on, from its rear up to its next place to stand, if nothing is
     * locked against it (an entry where another train holds the track the other way enters without a lock).
     *
     * @param a the train's authority
     * @param route the route it enters on
     * @param headM its head, m
     */
    void enter(MovementAuthority a, TrackRoute route, double headM) {
        if (!rules.dispatches()) {
            return;
        }
        layout();
        if (!anyToDispatch) {
            return;
        }
        double rear = Math.max(0.0, headM - a.running().lengthM());
        Run run = planRun(a, route, rear, route.length(), false, null);
        if (run != null && run.feasible) {
            dispatcher.interlocking().lock(a.train(), route, run.fromM, run.toM);
        }
    }
}
