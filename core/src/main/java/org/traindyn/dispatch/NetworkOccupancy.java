package org.traindyn.dispatch;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.function.Consumer;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackRoute;

/**
 * Which stretches of track the trains (any occupant objects) cover from head to tail, in one
 * simulation. Each track keeps its occupied offset intervals sorted by position, so that the
 * occupant ahead of a place and the overlaps of a piece are found among its neighbours (binary
 * search) rather than by looking at every occupant of the track; moving an occupant along its
 * tracks moves its interval objects in place, so steady-state updates and look-ahead queries do not
 * allocate. Occupants are compared by identity. Not thread-safe: one occupancy per simulation.
 */
public final class NetworkOccupancy {

    /** Overlaps up to this length, in metres, are rounding errors of trains standing buffer to buffer. */
    public static final double OVERLAP_TOLERANCE_M = 1e-6;

    private final RailwayNetwork network;
    private final IdentityRecords<DispatchedTrain, Occupant> byOwner = new IdentityRecords<>(true);
    private final IdentityRecords<RailwayTrack, Slots> byTrack = new IdentityRecords<>(false);
    /** See {@link #changes()}. */
    private long changes;
    private DispatchedTrain lastAhead;
    private Consumer<Collision> collisionHandler = c -> {
        throw new CollisionException(c);
    };
    /**
     * Brings another occupant's record up to now before an overlap with it is reported (true if that moved it), or
     * null: records are kept at each train's own events, so one may lag behind where the train is.
     */
    private java.util.function.Predicate<DispatchedTrain> refresher;
    /** The occupants an {@link #occupy} found overlapping, brought up to now before anything is reported. */
    private final List<DispatchedTrain> overlapping = new ArrayList<>(2);

    /**
     * Creates an empty occupancy of a network.
     *
     * @param network the network whose tracks are occupied
     */
    public NetworkOccupancy(RailwayNetwork network) {
        this.network = Objects.requireNonNull(network, "network");
    }

    /** @return the network */
    public RailwayNetwork network() {
        return network;
    }

    /**
     * Sets what happens when an {@link #occupy} makes two occupants overlap; by default a
     * {@link CollisionException} is thrown. The new position is recorded before the handler runs.
     *
     * @param handler receives each collision
     */
    public void onCollision(Consumer<Collision> handler) {
        this.collisionHandler = Objects.requireNonNull(handler, "handler");
    }

    /**
     * Sets how another occupant's record is brought up to now before an overlap with it is reported: a record kept
     * at that train's own events may lag behind where it is, and an overlap with where it was is none.
     *
     * @param bringUpToNow brings an occupant's record up to now, true if that moved it
     */
    void refreshBeforeReporting(java.util.function.Predicate<DispatchedTrain> bringUpToNow) {
        this.refresher = bringUpToNow;
    }

    /**
     * Records (or moves) an occupant: it covers the route from {@code headDistanceM − lengthM} to
     * {@code headDistanceM}. The whole occupant must lie on the route's tracks. Recording it where it is
     * recorded already changes nothing and reports nothing.
     *
     * @param occupant the train or other object, compared by identity
     * @param route the route it is on
     * @param headDistanceM the head position, metres along the route
     * @param lengthM the occupant's length in metres, &gt; 0
     * @return true if this changed the record (false: recorded there already)
     * @throws IllegalArgumentException if the occupant does not fit on the route
     */
    public boolean occupy(DispatchedTrain occupant, TrackRoute route, double headDistanceM, double lengthM) {
        Objects.requireNonNull(occupant, "occupant");
        Objects.requireNonNull(route, "route");
        if (!(lengthM > 0.0) || Double.isInfinite(lengthM)) {
            throw new IllegalArgumentException("length of " + occupant + " must be a finite number of metres > 0, was " + lengthM);
        }
        double tail = headDistanceM - lengthM;
        if (!(headDistanceM <= route.length() + OVERLAP_TOLERANCE_M) || tail < -OVERLAP_TOLERANCE_M) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s (length %s m) with its head at %s m does not fit on route %s (%s m): it would cover %s … %s m;"
                            + " the route must include every track under the train",
                    occupant, lengthM, headDistanceM, route.trackNames(), route.length(), tail, headDistanceM));
        }
        Occupant occ = lookUp(occupant);
        if (occ == null || occ.route != route) { // a train moving along its route is checked once
            for (int i = 0; i < route.legCount(); i++) {
                RailwayTrack t = route.leg(i).track();
                if (!network.contains(t)) {
                    throw new IllegalArgumentException("route " + route.trackNames() + " of " + occupant + " runs on "
                            + t + ", which is not in the network");
                }
            }
        }
        double head = Math.min(headDistanceM, route.length());
        tail = Math.max(tail, 0.0);
        if (occ != null && occ.route == route && occ.headM == head && occ.lengthM == lengthM) {
            // Where it was recorded already: nothing changes (an overlap with it was reported when it arose).
            return false;
        }
        if (occ == null) {
            occ = new Occupant(occupant);
            byOwner.put(occupant, occ);
        }
        changes++;
        occ.route = route;
        occ.headM = head;
        occ.lengthM = lengthM;
        // A train moving along its route mostly stays on the same tracks: its pieces move in place.
        occ.begin();
        int last = route.legIndexAt(head);
        for (int i = route.legIndexAt(tail); i <= last; i++) {
            TrackRoute.Leg l = route.leg(i);
            double a = Math.max(tail, l.startM());
            double b = Math.min(head, l.endM());
            // A head (or tail) a rounding error beyond a track's end does not occupy the next track: a train
            // standing at the end of its track would else hold the switch against another train passing it.
            if (b - a > OVERLAP_TOLERANCE_M) {
                double oa = l.offsetAt(a);
                double ob = l.offsetAt(b);
                occ.put(this, l.track(), Math.max(Math.min(oa, ob), 0.0), Math.min(Math.max(oa, ob), l.track().length()));
            }
        }
        occ.end();
        if (!anyOverlap(occ)) {
            return true;
        }
        if (refresher != null) {
            // The others' records first brought up to now (each may in turn bring the ones ahead of it).
            List<DispatchedTrain> others = new ArrayList<>(overlapping);
            overlapping.clear();
            for (DispatchedTrain o : others) {
                refresher.test(o);
            }
        }
        for (int i = 0; i < occ.count; i++) {
            reportOverlaps(occ.pieces[i]);
        }
        return true;
    }

    /**
     * Removes an occupant from the network.
     *
     * @param occupant an occupant recorded with {@link #occupy}
     * @throws IllegalArgumentException if it is not on the network
     */
    public void release(DispatchedTrain occupant) {
        Occupant occ = byOwner.remove(occupant);
        if (occ == null) {
            throw new IllegalArgumentException(occupant + " does not occupy the network; nothing to release");
        }
        changes++;
        occ.clear();
    }

    /**
     * A count of the changes of the records: it grows whenever an occupant is recorded anew, moves or is
     * released, so that a query repeated with the count unchanged may reuse its answer.
     *
     * @return the number of changes so far
     */
    public long changes() {
        return changes;
    }

    /**
     * Whether an object occupies the network.
     *
     * @param occupant the object
     * @return true between {@link #occupy} and {@link #release}
     */
    public boolean isOccupying(DispatchedTrain occupant) {
        return byOwner.containsKey(occupant);
    }

    /** @return the number of occupants */
    public int size() {
        return byOwner.size();
    }

    /**
     * The route last given for an occupant.
     *
     * @param occupant the occupant
     * @return its route
     */
    public TrackRoute routeOf(DispatchedTrain occupant) {
        return get(occupant).route;
    }

    /**
     * The head position last given for an occupant.
     *
     * @param occupant the occupant
     * @return metres along {@link #routeOf(DispatchedTrain)}
     */
    public double headDistanceOf(DispatchedTrain occupant) {
        return get(occupant).headM;
    }

    /**
     * The distance from an occupant's head to the nearest other occupant ahead on its route.
     *
     * @param occupant the occupant
     * @param maxLookaheadM how far to look, metres
     * @return metres (0 if already touching or overlapping), or +∞ if nothing within the look-ahead and the route
     */
    public double freeDistanceAhead(DispatchedTrain occupant, double maxLookaheadM) {
        Occupant occ = get(occupant);
        return freeDistanceAhead(occ.route, occ.headM, maxLookaheadM, occupant);
    }

    /**
     * The distance from a head position to the nearest occupied point ahead on a route, e.g. for a
     * train that is not yet on the network.
     *
     * @param route the route
     * @param headDistanceM the head position, metres along the route
     * @param maxLookaheadM how far to look, metres
     * @param ignored an occupant not to count (the train itself), or null
     * @return metres (0 if the head is on occupied track), or +∞ if nothing within the look-ahead and the route
     */
    public double freeDistanceAhead(TrackRoute route, double headDistanceM, double maxLookaheadM, DispatchedTrain ignored) {
        if (!(maxLookaheadM >= 0.0)) {
            throw new IllegalArgumentException("look-ahead must be >= 0 m, was " + maxLookaheadM);
        }
        double head = Math.min(Math.max(headDistanceM, 0.0), route.length());
        if (Math.abs(head - headDistanceM) > OVERLAP_TOLERANCE_M) {
            route.legIndexAt(headDistanceM); // throws with the route in the message
        }
        double limit = Math.min(route.length(), head + maxLookaheadM);
        double best = Double.POSITIVE_INFINITY;
        lastAhead = null;
        for (int i = route.legIndexAt(head); i < route.legCount() && best == Double.POSITIVE_INFINITY; i++) {
            TrackRoute.Leg l = route.leg(i);
            if (l.startM() > limit) {
                break;
            }
            Slots s = byTrack.get(l.track());
            if (s == null || s.list.size() == 0) {
                continue;
            }
            double found = l.direction() == Direction.FORWARD ? nearestAfter(s.list, l, head, limit, ignored)
                    : nearestBefore(s.list, l, head, limit, ignored);
            if (found < best) {
                best = found;
            }
        }
        return best;
    }

    /**
     * On a leg run towards the track's END: the least {@code max(lo, head) − head} over the pieces (of
     * others) that reach beyond the head and begin within the limit, in route distances; sets
     * {@link #lastAhead}. Pieces over the head are found among those that may reach it, the first
     * one beyond it by binary search.
     */
    private double nearestAfter(SortedIntervals<Piece> list, TrackRoute.Leg l, double head, double limit,
                                DispatchedTrain ignored) {
        double h = l.offsetAt(head);
        int beyond = list.firstWithLoAbove(h);
        for (int j = list.firstThatMayReach(h); j < beyond; j++) {
            Piece p = list.get(j);
            if (p.occupant.owner != ignored && l.distanceAt(p.hi) > head && l.distanceAt(p.lo) <= limit) {
                return found(p, Math.max(l.distanceAt(p.lo), head) - head);
            }
        }
        for (int j = beyond; j < list.size(); j++) {
            Piece p = list.get(j);
            if (p.occupant.owner == ignored) {
                continue;
            }
            double lo = l.distanceAt(p.lo);
            if (lo > limit) {
                break;
            }
            if (l.distanceAt(p.hi) > head) {
                return found(p, Math.max(lo, head) - head);
            }
        }
        return Double.POSITIVE_INFINITY;
    }

    /**
     * On a leg run towards the track's START: route distance grows as the offset falls, so the nearest
     * piece ahead is the one whose upper end is highest below the head (or that covers the head).
     */
    private double nearestBefore(SortedIntervals<Piece> list, TrackRoute.Leg l, double head, double limit,
                                 DispatchedTrain ignored) {
        double h = l.offsetAt(head);
        double bestHi = Double.NEGATIVE_INFINITY;
        Piece best = null;
        // Candidates begin below the head; scanning down, none begins low enough to beat bestHi once
        // lo + the longest length falls to it.
        for (int j = list.firstWithLoAbove(h) - 1; j >= 0; j--) {
            Piece p = list.get(j);
            if (p.lo + list.maxLength() < bestHi) {
                break;
            }
            if (p.occupant.owner == ignored) {
                continue;
            }
            double lo = l.distanceAt(p.hi); // the piece's near end, in route distance
            double hi = l.distanceAt(p.lo);
            if (hi > head && lo <= limit) {
                double at = Math.min(p.hi, h);
                if (at > bestHi || (at == bestHi && best != null && p.index < best.index)) {
                    bestHi = at;
                    best = p;
                }
            }
        }
        return best == null ? Double.POSITIVE_INFINITY
                : found(best, Math.max(l.distanceAt(best.hi), head) - head);
    }

    private double found(Piece p, double distanceM) {
        lastAhead = p.occupant.owner;
        return distanceM;
    }

    /**
     * The occupant that the last {@link #freeDistanceAhead} call found nearest ahead, so that its
     * caller can bring that occupant's position up to date and ask again.
     *
     * @return the occupant, or null if none was found
     */
    public DispatchedTrain lastOccupantAhead() {
        return lastAhead;
    }

    /**
     * The occupants recorded on a track, each once, added to a list.
     *
     * @param track the track
     * @param out where they are added
     */
    void occupantsOn(RailwayTrack track, List<DispatchedTrain> out) {
        Slots s = byTrack.get(track);
        if (s == null) {
            return;
        }
        for (int j = 0; j < s.list.size(); j++) {
            DispatchedTrain o = s.list.get(j).occupant.owner;
            if (!out.contains(o)) {
                out.add(o);
            }
        }
    }

    /**
     * Whether a stretch of track is free of occupants other than {@code ignored}.
     *
     * @param track the track
     * @param fromOffsetM one end of the stretch, metres from START
     * @param toOffsetM the other end, metres from START
     * @param ignored an occupant not to count, or null
     * @return true if nobody else covers more than {@link #OVERLAP_TOLERANCE_M} of it
     */
    public boolean isFree(RailwayTrack track, double fromOffsetM, double toOffsetM, DispatchedTrain ignored) {
        Slots s = byTrack.get(track);
        if (s == null) {
            return true;
        }
        double lo = Math.min(fromOffsetM, toOffsetM);
        double hi = Math.max(fromOffsetM, toOffsetM);
        SortedIntervals<Piece> list = s.list;
        for (int j = list.firstThatMayReach(lo); j < list.size() && list.get(j).lo < hi; j++) {
            Piece p = list.get(j);
            if (p.occupant.owner != ignored && Math.min(hi, p.hi) - Math.max(lo, p.lo) > OVERLAP_TOLERANCE_M) {
                return false;
            }
        }
        return true;
    }

    /**
     * The occupants on a track, in no particular order.
     *
     * @param track the track
     * @return a new list, each occupant once
     */
    public List<DispatchedTrain> occupantsOn(RailwayTrack track) {
        List<DispatchedTrain> list = new ArrayList<>();
        Slots s = byTrack.get(track);
        for (int j = 0; s != null && j < s.list.size(); j++) {
            DispatchedTrain o = s.list.get(j).occupant.owner;
            if (!containsIdentity(list, o)) {
                list.add(o);
            }
        }
        return list;
    }

    /**
     * All current overlaps between different occupants, track by track in network order.
     *
     * @return a new list, empty when nobody overlaps
     */
    public List<Collision> collisions() {
        List<Collision> list = new ArrayList<>();
        for (RailwayTrack t : network.tracks()) {
            Slots s = byTrack.get(t);
            for (int i = 0; s != null && i < s.list.size(); i++) {
                // Sorted by lower end: only the pieces that begin before this one ends can overlap it.
                Piece a = s.list.get(i);
                for (int j = i + 1; j < s.list.size() && s.list.get(j).lo < a.hi; j++) {
                    Collision c = overlap(a, s.list.get(j));
                    if (c != null) {
                        list.add(c);
                    }
                }
            }
        }
        return list;
    }

    /** Whether an occupant's pieces overlap another's record; the others are noted in {@link #overlapping}. */
    private boolean anyOverlap(Occupant occ) {
        overlapping.clear();
        for (int i = 0; i < occ.count; i++) {
            Piece mine = occ.pieces[i];
            SortedIntervals<Piece> list = mine.slots.list;
            for (int j = list.firstThatMayReach(mine.lo); j < list.size() && list.get(j).lo < mine.hi; j++) {
                Piece other = list.get(j);
                if (overlap(mine, other) != null && !overlapping.contains(other.occupant.owner)) {
                    overlapping.add(other.occupant.owner);
                }
            }
        }
        return !overlapping.isEmpty();
    }

    private void reportOverlaps(Piece mine) {
        SortedIntervals<Piece> list = mine.slots.list;
        for (int j = list.firstThatMayReach(mine.lo); j < list.size() && list.get(j).lo < mine.hi; j++) {
            Collision c = overlap(mine, list.get(j));
            if (c != null) {
                collisionHandler.accept(c);
            }
        }
    }

    private static Collision overlap(Piece a, Piece b) {
        if (a.occupant == b.occupant) {
            return null;
        }
        double lo = Math.max(a.lo, b.lo);
        double hi = Math.min(a.hi, b.hi);
        return hi - lo > OVERLAP_TOLERANCE_M ? new Collision(a.occupant.owner, b.occupant.owner, a.slots.track, lo, hi) : null;
    }

    private static boolean containsIdentity(List<DispatchedTrain> list, DispatchedTrain o) {
        for (DispatchedTrain x : list) {
            if (x == o) {
                return true;
            }
        }
        return false;
    }

    /** The record of an occupant, or null. */
    private Occupant lookUp(DispatchedTrain occupant) {
        return byOwner.get(occupant);
    }

    private Occupant get(DispatchedTrain occupant) {
        Occupant occ = lookUp(occupant);
        if (occ == null) {
            throw new IllegalArgumentException(occupant + " does not occupy the network");
        }
        return occ;
    }

    private Slots slots(RailwayTrack track) {
        return byTrack.computeIfAbsent(track, Slots::new);
    }

    /** One occupant's record, with a pool of pieces reused from move to move. */
    private static final class Occupant {
        final DispatchedTrain owner;
        TrackRoute route;
        double headM;
        double lengthM;
        Piece[] pieces = new Piece[2];
        int count;
        /** Pieces set so far by the update under way ({@link #begin} … {@link #end}). */
        private int cursor;

        Occupant(DispatchedTrain owner) {
            this.owner = owner;
        }

        /** Starts an update: the pieces are set again in order, those on the same track as before in place. */
        void begin() {
            cursor = 0;
        }

        void put(NetworkOccupancy occupancy, RailwayTrack track, double lo, double hi) {
            if (cursor < count && pieces[cursor].slots.track == track) {
                Piece p = pieces[cursor++];
                p.slots.list.move(p, lo, hi);
                return;
            }
            // The train has come onto another track (or left one): the rest is laid anew.
            truncate(cursor);
            if (count == pieces.length) {
                pieces = Arrays.copyOf(pieces, count * 2);
            }
            Piece p = pieces[count];
            if (p == null) {
                p = new Piece(this);
                pieces[count] = p;
            }
            count++;
            cursor = count;
            p.lo = lo;
            p.hi = hi;
            p.slots = occupancy.slots(track);
            p.slots.list.add(p);
        }

        /** Ends an update: pieces not set again (tracks left behind) are removed. */
        void end() {
            truncate(cursor);
        }

        private void truncate(int keep) {
            for (int i = keep; i < count; i++) {
                pieces[i].slots.list.remove(pieces[i]);
                pieces[i].slots = null;
            }
            count = Math.min(count, keep);
        }

        void clear() {
            truncate(0);
        }
    }

    /** The interval [lo, hi] of track offsets, in metres, that one occupant covers on one track. */
    private static final class Piece extends SortedIntervals.Interval {
        final Occupant occupant;
        Slots slots;

        Piece(Occupant occupant) {
            this.occupant = occupant;
        }
    }

    /** The pieces on one track, sorted by their lower ends. */
    private static final class Slots {
        final RailwayTrack track;
        final SortedIntervals<Piece> list = new SortedIntervals<>();

        Slots(RailwayTrack track) {
            this.track = track;
        }
    }
}
