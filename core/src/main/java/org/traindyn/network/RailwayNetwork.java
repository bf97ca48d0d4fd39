package org.traindyn.network;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.PriorityQueue;
import org.traindyn.units.Speed;

/**
 * Tracks and the switches joining their ends, with route finding. Build it first, then share it:
 * once nothing more is added, reading it (finding routes) from several threads is safe. Each
 * simulation keeps its own {@link org.traindyn.dispatch.NetworkOccupancy}.
 */
public final class RailwayNetwork {

    /**
     * Most legs of the route shapes kept for sharing, all shapes together (about 50 MB of legs and keys); past it,
     * routes keep legs of their own. A bound on legs rather than on shapes lets a network of many short routes share
     * them all (100 lines of 81 tracks, a train every 4 km: 8,100 shapes).
     */
    private static final int MAX_SHARED_LEGS = 1 << 20;
    /** One route per shape of routes found, whose legs later routes of the same shape share (thread-safe). */
    private final Map<RouteShape, TrackRoute> routeShapes = new java.util.concurrent.ConcurrentHashMap<>();
    /** A route search's arrays, kept for the next search (taken by one thread at a time). */
    private final java.util.concurrent.atomic.AtomicReference<RouteSearch> spareSearch =
            new java.util.concurrent.atomic.AtomicReference<>();
    /** The legs of the shapes kept (a bound, so an approximate count under threads will do). */
    private final java.util.concurrent.atomic.AtomicInteger sharedLegs = new java.util.concurrent.atomic.AtomicInteger();
    private final List<RailwayTrack> tracks = new ArrayList<>();
    private final List<RailwaySwitch> switches = new ArrayList<>();
    // Views made once: dispatching asks for the sizes at every request, to see whether its layout is outdated.
    private final List<RailwayTrack> tracksView = Collections.unmodifiableList(tracks);
    private final List<RailwaySwitch> switchesView = Collections.unmodifiableList(switches);
    private final Map<RailwayTrack, Integer> trackIndex = new IdentityHashMap<>();
    private final Map<String, RailwayTrack> tracksById = new HashMap<>();
    private final Map<String, RailwaySwitch> switchesById = new HashMap<>();
    private final Map<String, Signal> signalsById = new HashMap<>();
    private final Map<RailwayTrack, List<Signal>> signalsByTrack = new IdentityHashMap<>();
    private final List<Signal> signals = new ArrayList<>();
    // switchByNode[2 * trackIndex + end.ordinal()]: the switch joining that track end, or null
    private final List<RailwaySwitch> switchByNode = new ArrayList<>();
    private final Map<RailwayTrack, TrackUse> preferredUse = new IdentityHashMap<>();

    /**
     * Adds a track.
     *
     * @param track a track whose id is not yet used here
     * @return the track
     */
    public RailwayTrack addTrack(RailwayTrack track) {
        Objects.requireNonNull(track, "track");
        if (trackIndex.containsKey(track)) {
            throw new IllegalArgumentException(track + " is already in the network");
        }
        if (tracksById.containsKey(track.id())) {
            throw new IllegalArgumentException("the network already has a track with id '" + track.id() + "'");
        }
        trackIndex.put(track, tracks.size());
        tracks.add(track);
        tracksById.put(track.id(), track);
        switchByNode.add(null);
        switchByNode.add(null);
        return track;
    }

    /**
     * Creates and adds a track.
     *
     * @param id a new track id
     * @param shape its geometry, metres
     * @return the track
     */
    public RailwayTrack addTrack(String id, ShapePolyLine shape) {
        return addTrack(new RailwayTrack(id, shape));
    }

    /**
     * Creates and adds a track with a line speed limit.
     *
     * @param id a new track id
     * @param shape its geometry, metres
     * @param speedLimit its speed limit, &gt; 0
     * @return the track
     */
    public RailwayTrack addTrack(String id, ShapePolyLine shape, Speed speedLimit) {
        return addTrack(new RailwayTrack(id, shape, Objects.requireNonNull(speedLimit, "speed limit")));
    }

    /**
     * Adds a switch; its tracks must be in the network and each track end can be joined by one switch only.
     *
     * @param sw the switch
     * @return the switch
     */
    public RailwaySwitch addSwitch(RailwaySwitch sw) {
        Objects.requireNonNull(sw, "switch");
        if (switchesById.containsKey(sw.id())) {
            throw new IllegalArgumentException("the network already has a switch with id '" + sw.id() + "'");
        }
        for (TrackEndpoint e : sw.endpoints()) {
            if (!contains(e.track())) {
                throw new IllegalArgumentException("switch '" + sw.id() + "' joins " + e.track()
                        + ", which is not in the network; add the track first");
            }
            RailwaySwitch other = switchByNode.get(node(e));
            if (other != null) {
                throw new IllegalArgumentException("switch '" + sw.id() + "' joins " + e
                        + ", which is already joined by switch '" + other.id() + "'");
            }
        }
        for (TrackEndpoint e : sw.endpoints()) {
            switchByNode.set(node(e), sw);
        }
        switches.add(sw);
        switchesById.put(sw.id(), sw);
        return sw;
    }

    /**
     * Creates and adds a switch.
     *
     * @param id a new switch id
     * @param endpoints the track ends it joins, at least two
     * @return the switch
     */
    public RailwaySwitch addSwitch(String id, TrackEndpoint... endpoints) {
        return addSwitch(new RailwaySwitch(id, endpoints));
    }

    /**
     * Creates and adds a joint of two track ends.
     *
     * @param id a new switch id
     * @param a one end
     * @param b the other
     * @return the switch
     */
    public RailwaySwitch addJoint(String id, TrackEndpoint a, TrackEndpoint b) {
        return addSwitch(RailwaySwitch.joint(id, a, b));
    }

    /**
     * Creates and adds a turnout (see {@link RailwaySwitch#turnout}).
     *
     * @param id a new switch id
     * @param toe the end on the switch's own side
     * @param branches the ends on its other side, two or more
     * @return the switch
     */
    public RailwaySwitch addTurnout(String id, TrackEndpoint toe, TrackEndpoint... branches) {
        return addSwitch(RailwaySwitch.turnout(id, toe, branches));
    }

    /**
     * Creates and adds a crossing (see {@link RailwaySwitch#crossing}).
     *
     * @param id a new switch id
     * @param a1 first line, one side
     * @param b1 first line, other side
     * @param a2 second line, one side
     * @param b2 second line, other side
     * @return the switch
     */
    public RailwaySwitch addCrossing(String id, TrackEndpoint a1, TrackEndpoint b1, TrackEndpoint a2, TrackEndpoint b2) {
        return addSwitch(RailwaySwitch.crossing(id, a1, b1, a2, b2));
    }

    /**
     * Creates and adds a single slip (see {@link RailwaySwitch#singleSlip}).
     *
     * @param id a new switch id
     * @param a1 first line, one side
     * @param b1 first line, other side
     * @param a2 second line, one side
     * @param b2 second line, other side
     * @return the switch
     */
    public RailwaySwitch addSingleSlip(String id, TrackEndpoint a1, TrackEndpoint b1, TrackEndpoint a2,
                                       TrackEndpoint b2) {
        return addSwitch(RailwaySwitch.singleSlip(id, a1, b1, a2, b2));
    }

    /**
     * Creates and adds a double slip (see {@link RailwaySwitch#doubleSlip}).
     *
     * @param id a new switch id
     * @param a1 first line, one side
     * @param b1 first line, other side
     * @param a2 second line, one side
     * @param b2 second line, other side
     * @return the switch
     */
    public RailwaySwitch addDoubleSlip(String id, TrackEndpoint a1, TrackEndpoint b1, TrackEndpoint a2,
                                       TrackEndpoint b2) {
        return addSwitch(RailwaySwitch.doubleSlip(id, a1, b1, a2, b2));
    }

    /**
     * Adds a signal for trains running one way along a track.
     *
     * @param id a new signal id
     * @param track a track of this network
     * @param offsetM where it stands, m from the track's START (0 … length)
     * @param direction the direction of travel it is for
     * @return the signal
     */
    public Signal addSignal(String id, RailwayTrack track, double offsetM, Direction direction) {
        if (id == null || id.isBlank()) {
            throw new IllegalArgumentException("a signal needs a non-blank id, got " + (id == null ? "null" : "'" + id + "'"));
        }
        if (signalsById.containsKey(id)) {
            throw new IllegalArgumentException("the network already has a signal with id '" + id + "'");
        }
        checkInNetwork(Objects.requireNonNull(track, "signal '" + id + "': track"));
        if (!(offsetM >= 0.0 && offsetM <= track.length())) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "signal '%s' at %s m is off %s (0 … %s m)", id, offsetM, track, track.length()));
        }
        Signal sg = new Signal(id, track, offsetM, Objects.requireNonNull(direction, "signal '" + id + "': direction"));
        signalsById.put(id, sg);
        signals.add(sg);
        List<Signal> on = signalsByTrack.computeIfAbsent(track, t -> new ArrayList<>());
        on.add(sg);
        on.sort((a, b) -> Double.compare(a.offsetM(), b.offsetM()));
        return sg;
    }

    /** @return the signals in the order added, unmodifiable */
    public List<Signal> signals() {
        return Collections.unmodifiableList(signals);
    }

    /**
     * The signal with an id.
     *
     * @param id the id
     * @return the signal
     * @throws IllegalArgumentException if there is none
     */
    public Signal signal(String id) {
        Signal sg = signalsById.get(id);
        if (sg == null) {
            throw new IllegalArgumentException("the network has no signal with id '" + id + "'");
        }
        return sg;
    }

    /**
     * Whether a train meets a signal along a route (a route without one is run on moving block).
     *
     * @param route the route
     * @return true if a signal stands on one of its tracks for the direction of travel there
     */
    public boolean hasSignalAlong(TrackRoute route) {
        // Asked before every entry of a waiting train: no array, unlike signalDistancesAlong.
        for (TrackRoute.Leg leg : route.legs()) {
            List<Signal> on = signalsByTrack.get(leg.track());
            if (on != null) {
                for (int i = 0; i < on.size(); i++) {
                    if (on.get(i).direction() == leg.direction()) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /**
     * The signals a train meets along a route, for its direction of travel on each track.
     *
     * @param route the route
     * @return their route distances, m, increasing (a signal counted once)
     */
    public double[] signalDistancesAlong(TrackRoute route) {
        // Asked at every train's entry and every new route: a primitive array, not a list of boxed distances.
        double[] out = new double[8];
        int n = 0;
        for (TrackRoute.Leg leg : route.legs()) {
            List<Signal> on = signalsByTrack.get(leg.track());
            if (on == null) {
                continue;
            }
            for (Signal sg : on) {
                if (sg.direction() == leg.direction()) {
                    double d = leg.distanceAt(sg.offsetM());
                    if (n == 0 || d > out[n - 1] + 1e-9) {
                        if (n == out.length) {
                            out = Arrays.copyOf(out, 2 * n);
                        }
                        out[n++] = d;
                    }
                }
            }
        }
        double[] a = Arrays.copyOf(out, n);
        Arrays.sort(a);
        return a;
    }

    /**
     * The signals on a track, for drawing or reports.
     *
     * @param track a track
     * @return its signals by offset, unmodifiable (empty if none)
     */
    public List<Signal> signalsOn(RailwayTrack track) {
        List<Signal> on = signalsByTrack.get(track);
        return on == null ? List.of() : Collections.unmodifiableList(on);
    }

    /** @return the tracks in the order added, unmodifiable */
    public List<RailwayTrack> tracks() {
        return tracksView;
    }

    /** @return the switches in the order added, unmodifiable */
    public List<RailwaySwitch> switches() {
        return switchesView;
    }

    /**
     * Whether a track is in this network.
     *
     * @param track the track
     * @return true if it was added here
     */
    public boolean contains(RailwayTrack track) {
        return trackIndex.containsKey(track);
    }

    /**
     * The track with an id.
     *
     * @param id the id
     * @return the track
     * @throws IllegalArgumentException if there is none
     */
    public RailwayTrack track(String id) {
        RailwayTrack t = tracksById.get(id);
        if (t == null) {
            throw new IllegalArgumentException("the network has no track with id '" + id + "'");
        }
        return t;
    }

    /**
     * The switch with an id.
     *
     * @param id the id
     * @return the switch
     * @throws IllegalArgumentException if there is none
     */
    public RailwaySwitch railwaySwitch(String id) {
        RailwaySwitch s = switchesById.get(id);
        if (s == null) {
            throw new IllegalArgumentException("the network has no switch with id '" + id + "'");
        }
        return s;
    }

    /**
     * The switch joining a track end.
     *
     * @param endpoint the track end
     * @return the switch, or empty if the track ends there (buffer stop or network boundary)
     */
    public Optional<RailwaySwitch> switchAt(TrackEndpoint endpoint) {
        return Optional.ofNullable(switchByNode.get(node(endpoint)));
    }

    /**
     * The shortest route from a position to the far end of a track (the whole target track is on the route).
     *
     * @param from where the journey starts, with its direction of travel
     * @param to the target track
     * @return the route; its start mark is {@code from}, its end mark the exit end of {@code to}
     * @throws NoRouteException if {@code to} cannot be reached travelling on from {@code from}
     */
    public TrackRoute findRoute(TrackPosition from, RailwayTrack to) {
        return findRoute(from, to, Double.NaN);
    }

    /**
     * The shortest route from a position to an offset on a track. Trains do not reverse: the route
     * leaves {@code from} in its direction of travel and passes each switch along one of its legs.
     * Ties between equally short routes are broken by a fixed order (distance, then track order),
     * so the result is reproducible.
     *
     * @param from where the journey starts, with its direction of travel
     * @param to the target track
     * @param offsetM the target offset on {@code to}, metres from its START
     * @return the route; its start mark is {@code from}, its end mark the target
     * @throws NoRouteException if {@code to} cannot be reached travelling on from {@code from}
     */
    public TrackRoute findRoute(TrackPosition from, RailwayTrack to, double offsetM) {
        Objects.requireNonNull(from, "from");
        Objects.requireNonNull(to, "to");
        checkInNetwork(from.track());
        checkInNetwork(to);
        boolean hasOffset = !Double.isNaN(offsetM);
        if (hasOffset && !(offsetM >= 0.0 && offsetM <= to.length())) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "target offset %s m is not on %s (0 … %s m)", offsetM, to, to.length()));
        }
        RailwayTrack start = from.track();
        Direction dir = from.direction();
        double startMark = dir == Direction.FORWARD ? from.offsetM() : start.length() - from.offsetM();
        if (start == to && (!hasOffset || dir.sign() * (offsetM - from.offsetM()) >= 0.0)) {
            return make(List.of(start), List.of(dir), startMark, hasOffset, offsetM);
        }
        // The search's arrays are kept from one search to the next (one thread at a time; another makes its own), so
        // that a search costs what it explores: a model of many trains on a large network searches once a train.
        RouteSearch search = spareSearch.getAndSet(null);
        if (search == null) {
            search = new RouteSearch();
        }
        try {
            return findRoute(search, from, to, offsetM, hasOffset, start, dir, startMark);
        } finally {
            spareSearch.set(search);
        }
    }

    private TrackRoute findRoute(RouteSearch search, TrackPosition from, RailwayTrack to, double offsetM,
                                 boolean hasOffset, RailwayTrack start, Direction dir, double startMark) {
        search.begin(2 * tracks.size());
        int startNode = node(start.endpoint(dir.exitEnd()));
        search.set(startNode, from.distanceToExitM(), -1);
        // Entries are {distance, node}; node breaks ties so that the search order is reproducible.
        PriorityQueue<double[]> queue = new PriorityQueue<>((a, b) ->
                a[0] != b[0] ? Double.compare(a[0], b[0]) : Double.compare(a[1], b[1]));
        queue.add(new double[] {search.dist(startNode), startNode});
        double best = Double.POSITIVE_INFINITY;
        int bestPred = -1;
        TrackEndpoint bestEntry = null;
        while (!queue.isEmpty()) {
            double[] top = queue.poll();
            int k = (int) top[1];
            double d = top[0];
            if (d > search.dist(k)) {
                continue;
            }
            if (d >= best) {
                break;
            }
            RailwaySwitch sw = switchByNode.get(k);
            if (sw == null) {
                continue;
            }
            // Only along the switch's legs: a train never turns back through a switch.
            for (TrackEndpoint e : sw.connectedTo(endpointOf(k))) {
                int entered = node(e);
                RailwayTrack u = e.track();
                if (u == to) {
                    double total = d + (hasOffset ? (e.end() == TrackEnd.START ? offsetM : u.length() - offsetM) : u.length());
                    if (total < best) {
                        best = total;
                        bestPred = k;
                        bestEntry = e;
                    }
                }
                int exit = entered ^ 1;
                double nd = d + u.length();
                if (nd < search.dist(exit)) {
                    search.set(exit, nd, k);
                    queue.add(new double[] {nd, exit});
                }
            }
        }
        if (bestEntry == null) {
            throw new NoRouteException(String.format(Locale.ROOT, "no route from %s to %s%s", from, to,
                    hasOffset ? " at " + offsetM + " m" : ""));
        }
        List<RailwayTrack> t = new ArrayList<>();
        List<Direction> d = new ArrayList<>();
        t.add(to);
        d.add(Direction.entering(bestEntry.end()));
        for (int k = bestPred; k >= 0; k = search.pred(k)) {
            t.add(tracks.get(k >> 1));
            d.add((k & 1) == TrackEnd.END.ordinal() ? Direction.FORWARD : Direction.BACKWARD); // k is an exit end
        }
        Collections.reverse(t);
        Collections.reverse(d);
        return make(t, d, startMark, hasOffset, offsetM);
    }

    private TrackRoute make(List<RailwayTrack> t, List<Direction> d, double startMark, boolean hasOffset,
            double offsetM) {
        double lastStart = 0.0;
        for (int i = 0; i < t.size() - 1; i++) {
            lastStart += t.get(i).length();
        }
        RailwayTrack last = t.get(t.size() - 1);
        double end = lastStart + (hasOffset
                ? (d.get(d.size() - 1) == Direction.FORWARD ? offsetM : last.length() - offsetM)
                : last.length());
        return shaped(t, d, startMark, end, true);
    }

    /**
     * A route over tracks in directions, its legs those of an earlier route over the same ones where there is one:
     * the trains of a line find the same legs again and again, and one copy serves them all.
     */
    private TrackRoute shaped(List<RailwayTrack> t, List<Direction> d, double startM, double endM, boolean found) {
        RouteShape key = new RouteShape(t, d);
        TrackRoute same = routeShapes.get(key);
        if (same != null) {
            return new TrackRoute(same, startM, endM, found);
        }
        TrackRoute made = new TrackRoute(t, d, startM, endM, found);
        if (sharedLegs.get() + t.size() <= MAX_SHARED_LEGS && routeShapes.putIfAbsent(key, made) == null) {
            sharedLegs.addAndGet(t.size());
        }
        return made;
    }

    /**
     * The distances and predecessors of one route search over the network's track ends: an entry counts only where
     * stamped with the present search's number, so that a search costs what it explores, not the network's size.
     */
    private static final class RouteSearch {
        private double[] dist = new double[0];
        private int[] pred = new int[0];
        private int[] stamp = new int[0];
        private int number;

        /** Starts a search over that many nodes: every distance infinite, no predecessor. */
        void begin(int nodes) {
            if (stamp.length < nodes) {
                dist = new double[nodes];
                pred = new int[nodes];
                stamp = new int[nodes];
                number = 0;
            }
            if (++number == Integer.MAX_VALUE) {
                Arrays.fill(stamp, 0);
                number = 1;
            }
        }

        double dist(int node) {
            return stamp[node] == number ? dist[node] : Double.POSITIVE_INFINITY;
        }

        int pred(int node) {
            return stamp[node] == number ? pred[node] : -1;
        }

        void set(int node, double distance, int predecessor) {
            dist[node] = distance;
            pred[node] = predecessor;
            stamp[node] = number;
        }
    }

    /** The tracks and directions of a route, as a key: equal when the same tracks (by identity) run the same ways. */
    private static final class RouteShape {
        private final RailwayTrack[] tracks;
        private final Direction[] directions;
        private final int hash;

        RouteShape(List<RailwayTrack> t, List<Direction> d) {
            this.tracks = t.toArray(new RailwayTrack[0]);
            this.directions = d.toArray(new Direction[0]);
            this.hash = 31 * Arrays.hashCode(tracks) + Arrays.hashCode(directions);
        }

        @Override
        public boolean equals(Object o) {
            if (!(o instanceof RouteShape)) {
                return false;
            }
            RouteShape r = (RouteShape) o;
            return hash == r.hash && Arrays.equals(tracks, r.tracks) && Arrays.equals(directions, r.directions);
        }

        @Override
        public int hashCode() {
            return hash;
        }
    }

    /**
     * The same route with some of its legs replaced by other tracks (another track of a passing place): the start
     * mark stays, the end mark moves by the difference in length, and a route found automatically stays so.
     *
     * @param route the route
     * @param from the first leg replaced, after the leg of the start mark
     * @param to one past the last leg replaced, before the leg of the end mark
     * @param tracks the tracks that take their place, joined to the legs before and after them
     * @return the new route
     * @throws NoRouteException if the tracks do not join the route where they are put
     */
    public TrackRoute replaceLegs(TrackRoute route, int from, int to, List<RailwayTrack> tracks) {
        Objects.requireNonNull(route, "route");
        if (from < 1 || to >= route.legCount() || from > to || tracks.isEmpty()) {
            throw new IllegalArgumentException("replaceLegs(" + from + ", " + to + ") of route " + route.trackNames()
                    + " with " + tracks + ": the legs replaced must lie between its first and its last");
        }
        if (route.startDistanceM() > route.leg(from).startM() || route.endDistanceM() < route.leg(to).startM()) {
            throw new IllegalArgumentException("replaceLegs: the start and end marks of " + route
                    + " must lie outside the legs replaced");
        }
        List<RailwayTrack> list = new ArrayList<>();
        for (int i = 0; i < from; i++) {
            list.add(route.leg(i).track());
        }
        list.addAll(tracks);
        for (int i = to; i < route.legCount(); i++) {
            list.add(route.leg(i).track());
        }
        TrackRoute whole = route(route.firstLeg().direction(), list);
        double removed = route.leg(to).startM() - route.leg(from).startM();
        double added = 0.0;
        for (RailwayTrack t : tracks) {
            added += t.length();
        }
        List<Direction> d = new ArrayList<>();
        for (TrackRoute.Leg l : whole.legs()) {
            d.add(l.direction());
        }
        double end = Math.min(route.endDistanceM() + added - removed, whole.length());
        return new TrackRoute(whole.tracks(), d, route.startDistanceM(), end, route.isFound());
    }

    /**
     * Says which trains a track of a passing place or station is meant for; dispatching gives a train choosing
     * among the place's tracks one meant for it first.
     *
     * @param track a track of this network
     * @param use its use, or null for none
     */
    public void setPreferredUse(RailwayTrack track, TrackUse use) {
        checkInNetwork(Objects.requireNonNull(track, "track"));
        if (use == null) {
            preferredUse.remove(track);
        } else {
            preferredUse.put(track, use);
        }
    }

    /**
     * @param track a track of this network
     * @return which trains it is meant for, or empty
     */
    public Optional<TrackUse> preferredUse(RailwayTrack track) {
        return Optional.ofNullable(preferredUse.get(track));
    }

    /**
     * A route along the given tracks, travelling the first one towards the end joined to the second
     * (FORWARD for a single track).
     *
     * @param route the tracks in order, consecutive ones joined by a switch
     * @return the route; its marks span all of it
     * @throws NoRouteException if two consecutive tracks are not joined, or only behind the direction of travel
     */
    public TrackRoute route(List<RailwayTrack> route) {
        Objects.requireNonNull(route, "route");
        if (route.size() < 2) {
            return route(Direction.FORWARD, route);
        }
        for (RailwayTrack t : route) {
            checkInNetwork(Objects.requireNonNull(t, "route track"));
        }
        RailwayTrack a = route.get(0);
        RailwayTrack b = route.get(1);
        if (entryInto(a.end(), b) != null) {
            return route(Direction.FORWARD, route);
        }
        if (entryInto(a.start(), b) != null) {
            return route(Direction.BACKWARD, route);
        }
        throw new NoRouteException(a + " and " + b + " are not joined by a switch (route " + ids(route) + ")");
    }

    /**
     * A route along the given tracks.
     *
     * @param tracks the tracks in order
     * @return the route; its marks span all of it
     */
    public TrackRoute route(RailwayTrack... tracks) {
        return route(List.of(tracks));
    }

    /**
     * A route along the given tracks with a given direction on the first one.
     *
     * @param onFirst the direction of travel on the first track
     * @param route the tracks in order, consecutive ones joined by a switch
     * @return the route; its marks span all of it
     * @throws NoRouteException if two consecutive tracks are not joined at the exit end of the first
     */
    public TrackRoute route(Direction onFirst, List<RailwayTrack> route) {
        Objects.requireNonNull(onFirst, "onFirst");
        Objects.requireNonNull(route, "route");
        if (route.isEmpty()) {
            throw new IllegalArgumentException("a route needs at least one track");
        }
        List<Direction> dirs = new ArrayList<>(route.size());
        Direction dir = onFirst;
        for (int i = 0; i < route.size(); i++) {
            RailwayTrack cur = Objects.requireNonNull(route.get(i), "route track " + i);
            checkInNetwork(cur);
            if (i > 0) {
                RailwayTrack prev = route.get(i - 1);
                TrackEndpoint entry = entryInto(prev.endpoint(dir.exitEnd()), cur);
                if (entry == null) {
                    String why = entryInto(prev.endpoint(dir.entryEnd()), cur) != null
                            ? " are joined only at " + prev.id() + "'s " + dir.entryEnd()
                                    + ", behind the direction of travel " + dir
                            : " are not joined by a switch";
                    throw new NoRouteException(prev + " and " + cur + why + " (route " + ids(route) + ")");
                }
                dir = Direction.entering(entry.end());
            }
            dirs.add(dir);
        }
        return new TrackRoute(route, dirs, 0.0, sumLength(route));
    }

    /**
     * Joins two routes: the second must start on the last track of the first in the same direction
     * (the leg is then shared) or on a track joined to its exit end.
     *
     * @param first the earlier route
     * @param second the later route
     * @return the combined route, start mark of {@code first}, end mark of {@code second}
     */
    public TrackRoute concat(TrackRoute first, TrackRoute second) {
        TrackRoute.Leg last = first.lastLeg();
        TrackRoute.Leg next = second.firstLeg();
        boolean shared = last.track() == next.track() && last.direction() == next.direction();
        if (!shared) {
            TrackEndpoint entry = last.track().endpoint(last.direction().exitEnd());
            RailwaySwitch sw = switchByNode.get(node(entry));
            if (sw == null || !sw.connects(entry, next.track().endpoint(next.direction().entryEnd()))) {
                throw new NoRouteException("cannot join route " + first.trackNames() + " to route "
                        + second.trackNames() + ": " + last + " does not lead into " + next);
            }
        }
        List<RailwayTrack> t = new ArrayList<>(first.tracks());
        List<Direction> d = new ArrayList<>();
        for (TrackRoute.Leg l : first.legs()) {
            d.add(l.direction());
        }
        for (int i = shared ? 1 : 0; i < second.legCount(); i++) {
            t.add(second.leg(i).track());
            d.add(second.leg(i).direction());
        }
        double shift = shared ? last.startM() : first.length();
        // Summed in another order, a mark at the second route's very end may lie an ulp beyond the joined length.
        double end = Math.min(shift + second.endDistanceM(), sumLength(t));
        return shaped(t, d, first.startDistanceM(), end, second.isFound());
    }

    /** The end of {@code track} that the switch at {@code exit} leads into along one of its legs, or null. */
    private TrackEndpoint entryInto(TrackEndpoint exit, RailwayTrack track) {
        RailwaySwitch sw = switchByNode.get(node(exit));
        if (sw == null) {
            return null;
        }
        for (TrackEndpoint e : sw.connectedTo(exit)) {
            if (e.track() == track) {
                return e;
            }
        }
        return null;
    }

    private TrackEndpoint endpointOf(int node) {
        return tracks.get(node >> 1).endpoint(TrackEnd.values()[node & 1]);
    }

    private static double sumLength(List<RailwayTrack> route) {
        double s = 0.0;
        for (RailwayTrack t : route) {
            s += t.length();
        }
        return s;
    }

    private static String ids(List<RailwayTrack> route) {
        List<String> ids = new ArrayList<>();
        for (RailwayTrack t : route) {
            ids.add(t == null ? "null" : t.id());
        }
        return ids.toString();
    }

    private void checkInNetwork(RailwayTrack track) {
        if (!contains(track)) {
            throw new IllegalArgumentException(track + " is not in the network");
        }
    }

    private int node(TrackEndpoint e) {
        Integer i = trackIndex.get(e.track());
        if (i == null) {
            throw new IllegalArgumentException(e.track() + " is not in the network");
        }
        return 2 * i + e.end().ordinal();
    }

    @Override
    public String toString() {
        return "RailwayNetwork[" + tracks.size() + " tracks, " + switches.size() + " switches]";
    }
}
