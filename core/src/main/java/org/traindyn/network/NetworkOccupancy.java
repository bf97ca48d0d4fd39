package org.traindyn.network;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.function.Consumer;

/**
 * Which stretches of track the trains (any occupant objects) cover from head to tail, in one
 * simulation. Each track keeps a small list of occupied offset intervals; moving an occupant reuses
 * its interval objects, so steady-state updates and look-ahead queries do not allocate. Occupants
 * are compared by identity. Not thread-safe: one occupancy per simulation.
 */
public final class NetworkOccupancy {

    /** Overlaps up to this length, in metres, are rounding errors of trains standing buffer to buffer. */
    public static final double OVERLAP_TOLERANCE_M = 1e-6;

    private final RailwayNetwork network;
    private final Map<Object, Occupant> byOwner = new IdentityHashMap<>();
    private final Map<RailwayTrack, Slots> byTrack = new IdentityHashMap<>();
    private Object lastAhead;
    private Consumer<Collision> collisionHandler = c -> {
        throw new CollisionException(c);
    };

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
     * Records (or moves) an occupant: it covers the route from {@code headDistanceM − lengthM} to
     * {@code headDistanceM}. The whole occupant must lie on the route's tracks.
     *
     * @param occupant the train or other object, compared by identity
     * @param route the route it is on
     * @param headDistanceM the head position, metres along the route
     * @param lengthM the occupant's length in metres, &gt; 0
     * @throws IllegalArgumentException if the occupant does not fit on the route
     */
    public void occupy(Object occupant, TrackRoute route, double headDistanceM, double lengthM) {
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
        Occupant occ = byOwner.get(occupant);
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
        if (occ == null) {
            occ = new Occupant(occupant);
            byOwner.put(occupant, occ);
        } else {
            occ.clear();
        }
        occ.route = route;
        occ.headM = head;
        occ.lengthM = lengthM;
        int last = route.legIndexAt(head);
        for (int i = route.legIndexAt(tail); i <= last; i++) {
            TrackRoute.Leg l = route.leg(i);
            double a = Math.max(tail, l.startM());
            double b = Math.min(head, l.endM());
            if (b - a > 0.0) {
                double oa = l.offsetAt(a);
                double ob = l.offsetAt(b);
                occ.add(slots(l.track()), Math.max(Math.min(oa, ob), 0.0), Math.min(Math.max(oa, ob), l.track().length()));
            }
        }
        for (int i = 0; i < occ.count; i++) {
            reportOverlaps(occ.pieces[i]);
        }
    }

    /**
     * Removes an occupant from the network.
     *
     * @param occupant an occupant recorded with {@link #occupy}
     * @throws IllegalArgumentException if it is not on the network
     */
    public void release(Object occupant) {
        Occupant occ = byOwner.remove(occupant);
        if (occ == null) {
            throw new IllegalArgumentException(occupant + " does not occupy the network; nothing to release");
        }
        occ.clear();
    }

    /**
     * Whether an object occupies the network.
     *
     * @param occupant the object
     * @return true between {@link #occupy} and {@link #release}
     */
    public boolean isOccupying(Object occupant) {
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
    public TrackRoute routeOf(Object occupant) {
        return get(occupant).route;
    }

    /**
     * The head position last given for an occupant.
     *
     * @param occupant the occupant
     * @return metres along {@link #routeOf(Object)}
     */
    public double headDistanceOf(Object occupant) {
        return get(occupant).headM;
    }

    /**
     * The distance from an occupant's head to the nearest other occupant ahead on its route.
     *
     * @param occupant the occupant
     * @param maxLookaheadM how far to look, metres
     * @return metres (0 if already touching or overlapping), or +∞ if nothing within the look-ahead and the route
     */
    public double freeDistanceAhead(Object occupant, double maxLookaheadM) {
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
    public double freeDistanceAhead(TrackRoute route, double headDistanceM, double maxLookaheadM, Object ignored) {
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
            if (s == null) {
                continue;
            }
            for (int j = 0; j < s.size; j++) {
                Piece p = s.items[j];
                if (p.occupant.owner == ignored) {
                    continue;
                }
                double a = l.distanceAt(p.lo);
                double b = l.distanceAt(p.hi);
                double lo = Math.min(a, b);
                double hi = Math.max(a, b);
                if (hi > head && lo <= limit && Math.max(lo, head) - head < best) {
                    best = Math.max(lo, head) - head;
                    lastAhead = p.occupant.owner;
                }
            }
        }
        return best;
    }

    /**
     * The occupant that the last {@link #freeDistanceAhead} call found nearest ahead, so that its
     * caller can bring that occupant's position up to date and ask again.
     *
     * @return the occupant, or null if none was found
     */
    public Object lastOccupantAhead() {
        return lastAhead;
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
    public boolean isFree(RailwayTrack track, double fromOffsetM, double toOffsetM, Object ignored) {
        Slots s = byTrack.get(track);
        if (s == null) {
            return true;
        }
        double lo = Math.min(fromOffsetM, toOffsetM);
        double hi = Math.max(fromOffsetM, toOffsetM);
        for (int j = 0; j < s.size; j++) {
            Piece p = s.items[j];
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
    public List<Object> occupantsOn(RailwayTrack track) {
        List<Object> list = new ArrayList<>();
        Slots s = byTrack.get(track);
        for (int j = 0; s != null && j < s.size; j++) {
            Object o = s.items[j].occupant.owner;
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
            for (int i = 0; s != null && i < s.size; i++) {
                for (int j = i + 1; j < s.size; j++) {
                    Collision c = overlap(s.items[i], s.items[j]);
                    if (c != null) {
                        list.add(c);
                    }
                }
            }
        }
        return list;
    }

    private void reportOverlaps(Piece mine) {
        Slots s = mine.slots;
        for (int j = 0; j < s.size; j++) {
            Collision c = overlap(mine, s.items[j]);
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

    private static boolean containsIdentity(List<Object> list, Object o) {
        for (Object x : list) {
            if (x == o) {
                return true;
            }
        }
        return false;
    }

    private Occupant get(Object occupant) {
        Occupant occ = byOwner.get(occupant);
        if (occ == null) {
            throw new IllegalArgumentException(occupant + " does not occupy the network");
        }
        return occ;
    }

    private Slots slots(RailwayTrack track) {
        Slots s = byTrack.get(track);
        if (s == null) {
            s = new Slots(track);
            byTrack.put(track, s);
        }
        return s;
    }

    /** One occupant's record, with a pool of pieces reused from move to move. */
    private static final class Occupant {
        final Object owner;
        TrackRoute route;
        double headM;
        double lengthM;
        Piece[] pieces = new Piece[2];
        int count;

        Occupant(Object owner) {
            this.owner = owner;
        }

        void add(Slots slots, double lo, double hi) {
            if (count == pieces.length) {
                pieces = Arrays.copyOf(pieces, count * 2);
            }
            Piece p = pieces[count];
            if (p == null) {
                p = new Piece(this);
                pieces[count] = p;
            }
            count++;
            p.lo = lo;
            p.hi = hi;
            slots.add(p);
        }

        void clear() {
            for (int i = 0; i < count; i++) {
                pieces[i].slots.remove(pieces[i]);
            }
            count = 0;
        }
    }

    /** The interval [lo, hi] of track offsets, in metres, that one occupant covers on one track. */
    private static final class Piece {
        final Occupant occupant;
        Slots slots;
        int slot;
        double lo;
        double hi;

        Piece(Occupant occupant) {
            this.occupant = occupant;
        }
    }

    /** The pieces on one track; unordered, removal by swapping in the last one. */
    private static final class Slots {
        final RailwayTrack track;
        Piece[] items = new Piece[4];
        int size;

        Slots(RailwayTrack track) {
            this.track = track;
        }

        void add(Piece p) {
            if (size == items.length) {
                items = Arrays.copyOf(items, size * 2);
            }
            p.slots = this;
            p.slot = size;
            items[size++] = p;
        }

        void remove(Piece p) {
            int i = p.slot;
            Piece last = items[--size];
            items[i] = last;
            last.slot = i;
            items[size] = null;
            p.slots = null;
        }
    }
}
