package org.traindyn.dispatch;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackEndpoint;
import org.traindyn.network.TrackRoute;

/**
 * Route reservation: which stretches of track and which switches are set for which train. A train
 * (any owner object) may run only on track reserved for it. A request is either for a block (from a
 * signal to the next: all of it or nothing, and exclusive: no other reservation may overlap it) or,
 * on a line without signals (moving block), for as much of a stretch as is free, shared with trains
 * running the same way (they keep apart by braking curves on each other's rear) and closed to every
 * train running the other way. Reservations are released behind the train's rear as it runs on.
 * One per simulation; not thread-safe.
 */
public final class Interlocking {

    /** Overlaps up to this length, in metres, are rounding. */
    private static final double TOLERANCE_M = 1e-6;
    /**
     * A stretch that begins this close beyond a switch begins at the switch, m: twice the rounding, so that one that
     * ended a rounding beyond it (the switch then not locked) is followed by one that locks it.
     */
    private static final double SWITCH_REACH_M = 2 * TOLERANCE_M;

    private final RailwayNetwork network;
    private final NetworkOccupancy occupancy;
    private final IdentityRecords<DispatchedTrain, Holder> holders = new IdentityRecords<>(true);
    private final IdentityRecords<RailwayTrack, TrackReservations> byTrack = new IdentityRecords<>(false);
    private final Map<RailwaySwitch, List<Lock>> locks = new IdentityHashMap<>();
    /** Notes what {@link #isFree} meets, reused (it holds nothing). */
    private final Holder probe = new Holder(null);
    /** See {@link #changes()}. */
    private long changes;
    /** See {@link #releases()}. */
    private long releases;

    /**
     * @param network the network whose tracks are reserved
     * @param occupancy where the trains are: on moving block a train reserves no further than the
     *                  rear of the train ahead of it, so that it never holds a switch beyond that train
     */
    public Interlocking(RailwayNetwork network, NetworkOccupancy occupancy) {
        this.network = Objects.requireNonNull(network, "network");
        this.occupancy = Objects.requireNonNull(occupancy, "occupancy");
    }

    /** What one owner holds, and what its last refused request was refused for. */
    private static final class Holder {
        final DispatchedTrain owner;
        final List<Piece> pieces = new ArrayList<>(2);
        final List<Lock> locks = new ArrayList<>();
        /**
         * The owners in the way of the last refused request after the first ({@link #refusedBy}), made when a
         * second is met: a follower on moving block meets only the train ahead, once a period.
         */
        List<DispatchedTrain> moreBlockers;
        /** What the last refused request met first, kept as parts and put into words only when asked. */
        RailwayTrack refusedTrack;
        RailwaySwitch refusedSwitch;
        double refusedLo;
        double refusedHi;
        DispatchedTrain refusedBy;
        /** The request met the rear of the train ahead on moving block (at refusedLo on refusedTrack). */
        boolean refusedByTrainAhead;
        /** What dispatching refused the train, in words (a direction lock, a place), or null. */
        String refusedText;

        Holder(DispatchedTrain owner) {
            this.owner = owner;
        }

        void clearRefusal() {
            if (moreBlockers != null) {
                moreBlockers.clear();
            }
            refusedTrack = null;
            refusedSwitch = null;
            refusedBy = null;
            refusedByTrainAhead = false;
            refusedText = null;
        }

        String refusal() {
            if (refusedBy == null) {
                return "";
            }
            if (refusedText != null) {
                return refusedText;
            }
            if (refusedByTrainAhead) {
                return String.format(Locale.ROOT, "%s %.1f m, where the train ahead stands (%s)", refusedTrack.id(),
                        refusedLo, refusedBy);
            }
            String what = refusedSwitch != null ? "switch " + refusedSwitch.id()
                    : String.format(Locale.ROOT, "%s %.1f-%.1f m", refusedTrack.id(), refusedLo, refusedHi);
            return what + " (" + refusedBy + ")";
        }
    }

    /**
     * The reservations of one track, sorted by position, in three lists: blocks, and moving-block
     * stretches of each direction. Within each list and between lists nothing conflicting overlaps
     * (moving-block stretches of one direction may overlap one another), so a request of a
     * moving-block stretch with no block and nothing of the other direction on the track meets no
     * conflict there at all, and otherwise only the reservations near it are looked at.
     */
    private static final class TrackReservations {
        final SortedIntervals<Piece> blocks = new SortedIntervals<>();
        final SortedIntervals<Piece> forward = new SortedIntervals<>();
        final SortedIntervals<Piece> backward = new SortedIntervals<>();
        /** Direction locks (see {@link #lock}): shared by trains of one direction, closed to the other. */
        final SortedIntervals<Piece> lockedForward = new SortedIntervals<>();
        final SortedIntervals<Piece> lockedBackward = new SortedIntervals<>();

        SortedIntervals<Piece> listOf(boolean exclusive, boolean lock, Direction direction) {
            if (lock) {
                return direction == Direction.FORWARD ? lockedForward : lockedBackward;
            }
            return exclusive ? blocks : direction == Direction.FORWARD ? forward : backward;
        }
    }

    /** A reserved interval of track offsets, for one direction of travel. */
    private static final class Piece extends SortedIntervals.Interval {
        final Holder holder;
        final RailwayTrack track;
        final Direction direction;
        final boolean exclusive;
        /** A direction lock, not a reservation of track to run on. */
        final boolean lock;
        final SortedIntervals<Piece> list;

        Piece(Holder holder, RailwayTrack track, double lo, double hi, Direction direction, boolean exclusive,
              boolean lock, SortedIntervals<Piece> list) {
            this.holder = holder;
            this.track = track;
            this.lo = lo;
            this.hi = hi;
            this.direction = direction;
            this.exclusive = exclusive;
            this.lock = lock;
            this.list = list;
        }
    }

    /** A switch set for a passage from one of its ends to another. */
    private static final class Lock {
        final Holder holder;
        final RailwaySwitch sw;
        final TrackEndpoint from;
        final TrackEndpoint to;
        final boolean exclusive;

        Lock(Holder holder, RailwaySwitch sw, TrackEndpoint from, TrackEndpoint to, boolean exclusive) {
            this.holder = holder;
            this.sw = sw;
            this.from = from;
            this.to = to;
            this.exclusive = exclusive;
        }

        boolean sharableWith(boolean otherExclusive, TrackEndpoint otherFrom, TrackEndpoint otherTo) {
            return !exclusive && !otherExclusive && from.equals(otherFrom) && to.equals(otherTo);
        }
    }

    private Holder holder(DispatchedTrain owner) {
        return holders.computeIfAbsent(Objects.requireNonNull(owner, "owner"), Holder::new);
    }

    // ---------------------------------------------------------------- requests

    /**
     * Reserves a whole block for an owner, exclusively: every stretch of track and every switch on
     * it must be reserved by nobody else. All or nothing.
     *
     * @param owner the train
     * @param route its route
     * @param fromM where the block begins, metres along the route
     * @param toM where it ends
     * @return true if it is now reserved for the owner
     */
    public boolean reserveBlock(DispatchedTrain owner, TrackRoute route, double fromM, double toM) {
        Holder h = holder(owner);
        h.clearRefusal();
        double reach = firstConflict(h, route, fromM, toM, true);
        if (reach < toM - TOLERANCE_M) {
            return false;
        }
        add(h, route, fromM, toM, true);
        return true;
    }

    /**
     * Reserves as much of a stretch as is free for a train running on moving block: shared with
     * trains running the same way, refused where any other reservation runs the other way or is a block.
     *
     * @param owner the train
     * @param route its route
     * @param fromM where the stretch begins, metres along the route
     * @param toM where it should end
     * @return how far it is now reserved, metres along the route (at least {@code fromM})
     */
    public double reserveAsFarAsFree(DispatchedTrain owner, TrackRoute route, double fromM, double toM) {
        Holder h = holder(owner);
        h.clearRefusal();
        double reach = Math.max(fromM, Math.min(toM, firstConflict(h, route, fromM, toM, false)));
        if (reach > fromM + TOLERANCE_M) {
            add(h, route, fromM, reach, false);
        }
        return reach;
    }

    /**
     * Locks a stretch of a route for the owner's direction of travel, as a dispatcher sets the direction of a single
     * line: shared with trains locking it the same way, refused where another train has locked any of it the other
     * way. All or nothing. A lock reserves no track to run on (the owner still reserves its blocks or moving-block
     * stretches inside it); it is released behind the owner's rear as its reservations are.
     *
     * @param owner the train
     * @param route its route
     * @param fromM where the stretch begins, metres along the route
     * @param toM where it ends
     * @return true if it is now locked for the owner
     */
    public boolean lock(DispatchedTrain owner, TrackRoute route, double fromM, double toM) {
        if (!lockedAgainst(owner, route, fromM, toM, null).isEmpty()) {
            return false;
        }
        Holder h = holder(owner);
        changes++;
        int firstLeg = route.legIndexAt(clampToRoute(route, fromM));
        for (int i = firstLeg; i < route.legCount(); i++) {
            TrackRoute.Leg leg = route.leg(i);
            if (leg.startM() >= toM - TOLERANCE_M) {
                break;
            }
            double a = Math.max(fromM, leg.startM());
            double b = Math.min(toM, leg.endM());
            if (b - a > TOLERANCE_M) {
                double lo = Math.max(0.0, Math.min(leg.offsetAt(a), leg.offsetAt(b)));
                double hi = Math.min(leg.length(), Math.max(leg.offsetAt(a), leg.offsetAt(b)));
                addPiece(h, leg.track(), lo, hi, leg.direction(), false, true);
            }
        }
        return true;
    }

    /**
     * The trains whose direction locks run against a stretch of a route (see {@link #lock}).
     *
     * @param owner the train asking (its own locks never count)
     * @param route its route
     * @param fromM where the stretch begins, metres along the route
     * @param toM where it ends
     * @param ignored a direction whose locks are not counted, as the track runs, or null: the locks of the owner's
     *     own direction never conflict; this asks the other way round (would it be free of trains of that direction)
     * @return the trains in the way, each once, in the order met along the route (empty if none)
     */
    public List<DispatchedTrain> lockedAgainst(DispatchedTrain owner, TrackRoute route, double fromM, double toM,
                                               List<DispatchedTrain> ignored) {
        List<DispatchedTrain> out = new ArrayList<>();
        if (!(toM > fromM)) {
            return out;
        }
        int firstLeg = route.legIndexAt(clampToRoute(route, fromM));
        for (int i = firstLeg; i < route.legCount(); i++) {
            TrackRoute.Leg leg = route.leg(i);
            if (leg.startM() >= toM - TOLERANCE_M) {
                break;
            }
            double a = Math.max(fromM, leg.startM());
            double b = Math.min(toM, leg.endM());
            TrackReservations on = byTrack.get(leg.track());
            if (on == null || !(b - a > TOLERANCE_M)) {
                continue;
            }
            double lo = Math.min(leg.offsetAt(a), leg.offsetAt(b));
            double hi = Math.max(leg.offsetAt(a), leg.offsetAt(b));
            SortedIntervals<Piece> against = leg.direction() == Direction.FORWARD ? on.lockedBackward : on.lockedForward;
            for (int k = against.firstThatMayReach(lo); k < against.size(); k++) {
                Piece p = against.get(k);
                if (p.lo >= hi) {
                    break;
                }
                DispatchedTrain o = p.holder.owner;
                if (o != owner && Math.min(hi, p.hi) - Math.max(lo, p.lo) > TOLERANCE_M && !containsIdentity(out, o)
                        && (ignored == null || !containsIdentity(ignored, o))) {
                    out.add(o);
                }
            }
        }
        return out;
    }

    /**
     * The directions other trains have locked a track in (see {@link #lock}), anywhere on it.
     *
     * @param track the track
     * @param except a train whose locks do not count, or null
     * @return 0 if none, 1 if some run towards its END (forward), 2 towards its START, 3 both
     */
    public int lockDirections(RailwayTrack track, DispatchedTrain except) {
        TrackReservations on = byTrack.get(track);
        if (on == null) {
            return 0;
        }
        return (hasOther(on.lockedForward, except) ? 1 : 0) | (hasOther(on.lockedBackward, except) ? 2 : 0);
    }

    private static boolean hasOther(SortedIntervals<Piece> list, DispatchedTrain except) {
        for (int i = 0; i < list.size(); i++) {
            if (list.get(i).holder.owner != except) {
                return true;
            }
        }
        return false;
    }

    /**
     * The trains holding direction locks on a track, for pictures and reports.
     *
     * @param track the track
     * @param owners receives the owner of each lock, in the same order
     * @return {lo, hi} offset pairs, m
     */
    public List<double[]> locksOn(RailwayTrack track, List<DispatchedTrain> owners) {
        List<double[]> out = new ArrayList<>();
        TrackReservations on = byTrack.get(track);
        if (on != null) {
            for (SortedIntervals<Piece> list : List.of(on.lockedForward, on.lockedBackward)) {
                for (int i = 0; i < list.size(); i++) {
                    out.add(new double[] {list.get(i).lo, list.get(i).hi});
                    owners.add(list.get(i).holder.owner);
                }
            }
        }
        return out;
    }

    /**
     * Records why dispatching refused an owner's request (a direction lock, a place to stand), so that its wait and
     * its blockers read as those of a refused reservation ({@link #refusalOf}, {@link #blockersOf}, deadlocks).
     *
     * @param owner the train
     * @param blockers the trains in the way, the first named first; at least one
     * @param what the refusal in words, e.g. {@code "line 2, locked the other way (train 'b')"}
     */
    public void noteRefusal(DispatchedTrain owner, List<DispatchedTrain> blockers, String what) {
        Holder h = holder(owner);
        h.clearRefusal();
        for (DispatchedTrain b : blockers) {
            note(h, b);
        }
        h.refusedText = what;
    }

    /**
     * Whether a stretch could be reserved now (nothing is reserved by asking).
     *
     * @param owner the train that would reserve it
     * @param route the route
     * @param fromM start, metres along the route
     * @param toM end
     * @param exclusive a block (true) or a moving-block stretch (false)
     * @return true if free for it
     */
    public boolean isFree(DispatchedTrain owner, TrackRoute route, double fromM, double toM, boolean exclusive) {
        Holder h = holders.get(owner);
        // Findings go to a probe, so that asking changes nothing of what the owner's last request met.
        probe.clearRefusal();
        return firstConflict(probe, route, fromM, toM, exclusive, h == null ? probe : h) >= toM - TOLERANCE_M;
    }

    /**
     * The first place of a stretch that conflicts with another owner's reservation, noting the
     * owners in the way; +∞ if none.
     */
    private double firstConflict(Holder h, TrackRoute route, double fromM, double toM, boolean exclusive) {
        return firstConflict(h, route, fromM, toM, exclusive, h);
    }

    /** As above, with the reservations of {@code self} counted as the requester's own and its findings noted in {@code h}. */
    private double firstConflict(Holder h, TrackRoute route, double fromM, double toM, boolean exclusive, Holder self) {
        double first = Double.POSITIVE_INFINITY;
        if (!exclusive && toM > fromM) {
            // Following on moving block: up to the rear of the train ahead, never beyond it.
            double from = clampToRoute(route, fromM);
            double free = occupancy.freeDistanceAhead(route, from, Math.max(0.0, toM - from), h.owner);
            if (free < Double.POSITIVE_INFINITY) {
                first = from + free;
                DispatchedTrain ahead = occupancy.lastOccupantAhead();
                if (note(h, ahead)) {
                    // Without a TrackPosition: each follower's request each period comes here.
                    double at = clampToRoute(route, first);
                    h.refusedTrack = route.trackAt(at);
                    h.refusedLo = route.offsetAt(at);
                    h.refusedHi = h.refusedLo;
                    h.refusedByTrainAhead = true;
                }
            }
        }
        // From the leg before a stretch that begins at a switch: that switch belongs to the stretch. A stretch that
        // begins within the rounding tolerance beyond a switch begins at it too: the last one may have ended there
        // (cut a micrometre beyond the switch by the rear of a train that has just left it) without its lock.
        int firstLeg = route.legIndexAt(clampToRoute(route, fromM - SWITCH_REACH_M));
        for (int i = firstLeg; i < route.legCount(); i++) {
            TrackRoute.Leg leg = route.leg(i);
            if (leg.startM() >= toM - TOLERANCE_M) {
                break;
            }
            double a = Math.max(fromM, leg.startM());
            double b = Math.min(toM, leg.endM());
            TrackReservations on = byTrack.get(leg.track());
            if (b - a > TOLERANCE_M && on != null) {
                double lo = Math.min(leg.offsetAt(a), leg.offsetAt(b));
                double hi = Math.max(leg.offsetAt(a), leg.offsetAt(b));
                // A block conflicts with every other reservation; a moving-block stretch with blocks and
                // with stretches of the other direction only.
                first = conflictIn(on.blocks, h, self, leg, lo, hi, fromM, first);
                boolean forward = leg.direction() == Direction.FORWARD;
                if (exclusive || !forward) {
                    first = conflictIn(on.forward, h, self, leg, lo, hi, fromM, first);
                }
                if (exclusive || forward) {
                    first = conflictIn(on.backward, h, self, leg, lo, hi, fromM, first);
                }
            }
            // The switch at this leg's far end, if the stretch runs on through it.
            if (i + 1 < route.legCount() && leg.endM() >= fromM - SWITCH_REACH_M && leg.endM() < toM - TOLERANCE_M) {
                TrackEndpoint out = leg.track().endpoint(leg.direction().exitEnd());
                RailwaySwitch sw = network.switchAt(out).orElse(null);
                TrackRoute.Leg next = route.leg(i + 1);
                TrackEndpoint in = next.track().endpoint(next.direction().entryEnd());
                List<Lock> held = sw == null ? null : locks.get(sw);
                for (int k = 0; held != null && k < held.size(); k++) {
                    Lock l = held.get(k);
                    if (l.holder != self && !l.sharableWith(exclusive, out, in)) {
                        first = Math.min(first, Math.max(leg.endM(), fromM));
                        noteSwitch(h, l.holder.owner, sw);
                    }
                }
            }
        }
        return first;
    }

    /** The conflicts of [lo, hi] on a leg with the reservations of one list: only those near it are looked at. */
    private static double conflictIn(SortedIntervals<Piece> list, Holder h, Holder self, TrackRoute.Leg leg, double lo,
                                     double hi, double fromM, double first) {
        for (int k = list.firstThatMayReach(lo); k < list.size(); k++) {
            Piece p = list.get(k);
            if (p.lo >= hi) {
                break;
            }
            if (p.holder == self || Math.min(hi, p.hi) - Math.max(lo, p.lo) <= TOLERANCE_M) {
                continue;
            }
            double at = leg.distanceAt(leg.direction() == Direction.FORWARD ? Math.max(lo, p.lo) : Math.min(hi, p.hi));
            first = Math.min(first, Math.max(at, fromM));
            noteTrack(h, p.holder.owner, leg.track(), Math.max(lo, p.lo), Math.min(hi, p.hi));
        }
        return first;
    }

    private static void noteTrack(Holder h, DispatchedTrain blocker, RailwayTrack track, double lo, double hi) {
        if (note(h, blocker)) {
            h.refusedTrack = track;
            h.refusedLo = lo;
            h.refusedHi = hi;
        }
    }

    private static void noteSwitch(Holder h, DispatchedTrain blocker, RailwaySwitch sw) {
        if (note(h, blocker)) {
            h.refusedSwitch = sw;
        }
    }

    /** Notes a blocker; true if it is the first thing the request met (the one its refusal names). */
    private static boolean note(Holder h, DispatchedTrain blocker) {
        if (h.refusedBy == null) {
            h.refusedBy = blocker;
            return true;
        }
        if (blocker != h.refusedBy) {
            if (h.moreBlockers == null) {
                h.moreBlockers = new ArrayList<>();
            }
            if (!containsIdentity(h.moreBlockers, blocker)) {
                h.moreBlockers.add(blocker);
            }
        }
        return false;
    }

    private void add(Holder h, TrackRoute route, double fromM, double toM, boolean exclusive) {
        changes++;
        int firstLeg = route.legIndexAt(clampToRoute(route, fromM - SWITCH_REACH_M));
        for (int i = firstLeg; i < route.legCount(); i++) {
            TrackRoute.Leg leg = route.leg(i);
            if (leg.startM() >= toM - TOLERANCE_M) {
                break;
            }
            double a = Math.max(fromM, leg.startM());
            double b = Math.min(toM, leg.endM());
            if (b - a > TOLERANCE_M) {
                double lo = Math.max(0.0, Math.min(leg.offsetAt(a), leg.offsetAt(b)));
                double hi = Math.min(leg.length(), Math.max(leg.offsetAt(a), leg.offsetAt(b)));
                addPiece(h, leg.track(), lo, hi, leg.direction(), exclusive, false);
            }
            if (i + 1 < route.legCount() && leg.endM() >= fromM - SWITCH_REACH_M && leg.endM() < toM - TOLERANCE_M) {
                TrackEndpoint out = leg.track().endpoint(leg.direction().exitEnd());
                RailwaySwitch sw = network.switchAt(out).orElse(null);
                if (sw != null && sw.kind() != RailwaySwitch.Kind.JOINT) {
                    TrackRoute.Leg next = route.leg(i + 1);
                    Lock l = new Lock(h, sw, out, next.track().endpoint(next.direction().entryEnd()), exclusive);
                    h.locks.add(l);
                    locks.computeIfAbsent(sw, x -> new ArrayList<>()).add(l);
                }
            }
        }
    }

    /**
     * Adds a stretch to an owner's reservations: it extends the owner's reservation that it touches
     * on the track (same direction and kind), so that a train reserving a little more every second
     * holds one stretch per track, not one per request.
     */
    private void addPiece(Holder h, RailwayTrack track, double lo, double hi, Direction direction, boolean exclusive,
                          boolean lock) {
        for (int k = 0; k < h.pieces.size(); k++) {
            Piece p = h.pieces.get(k);
            if (p.track == track && p.direction == direction && p.exclusive == exclusive && p.lock == lock
                    && p.lo <= hi + TOLERANCE_M && p.hi >= lo - TOLERANCE_M) {
                p.list.move(p, Math.min(p.lo, lo), Math.max(p.hi, hi));
                return;
            }
        }
        TrackReservations on = byTrack.computeIfAbsent(track, t -> new TrackReservations());
        SortedIntervals<Piece> list = on.listOf(exclusive, lock, direction);
        Piece p = new Piece(h, track, lo, hi, direction, exclusive, lock, list);
        h.pieces.add(p);
        list.add(p);
    }

    private static double clampToRoute(TrackRoute route, double d) {
        return Math.min(Math.max(d, 0.0), route.length());
    }

    // ---------------------------------------------------------------- releases

    /**
     * Keeps of an owner's reservations only what lies ahead of a point of its route (its rear) and
     * releases the rest: the track behind it and the switches it has passed.
     *
     * @param owner the train
     * @param route its route (it includes the tracks under the train)
     * @param rearM its rear, metres along the route
     * @return true if anything was released
     */
    public boolean retainAhead(DispatchedTrain owner, TrackRoute route, double rearM) {
        Holder h = holders.get(owner);
        if (h == null) {
            return false;
        }
        boolean released = false;
        int fromLeg = route.legIndexAt(clampToRoute(route, rearM));
        for (int k = h.pieces.size() - 1; k >= 0; k--) {
            Piece p = h.pieces.get(k);
            double keepLo = Double.POSITIVE_INFINITY;
            double keepHi = Double.NEGATIVE_INFINITY;
            // Only the legs on the piece's track, from the rear on: a long route has many others.
            for (int i : route.legsOn(p.track, fromLeg)) {
                if (i < fromLeg) {
                    continue;
                }
                TrackRoute.Leg leg = route.leg(i);
                double a = Math.max(rearM, leg.startM());
                double lo = Math.min(leg.offsetAt(a), leg.offsetAt(leg.endM()));
                double hi = Math.max(leg.offsetAt(a), leg.offsetAt(leg.endM()));
                keepLo = Math.min(keepLo, Math.max(lo, p.lo));
                keepHi = Math.max(keepHi, Math.min(hi, p.hi));
            }
            if (!(keepHi - keepLo > TOLERANCE_M)) {
                remove(h, k);
                released = true;
            } else if (keepLo > p.lo + TOLERANCE_M || keepHi < p.hi - TOLERANCE_M) {
                p.list.move(p, keepLo, keepHi);
                released = true;
            }
        }
        for (int k = h.locks.size() - 1; k >= 0; k--) {
            Lock l = h.locks.get(k);
            if (!stillAhead(l, route, rearM)) {
                h.locks.remove(k);
                locks.get(l.sw).remove(l);
                released = true;
            }
        }
        if (released) {
            changes++;
            releases++;
        }
        return released;
    }

    /**
     * A count of the releases: it grows whenever anything reserved is released (behind a rear, or all of an owner's),
     * so that a refused request asked again with the count unchanged is refused again.
     *
     * @return the number of releases so far
     */
    public long releases() {
        return releases;
    }

    /**
     * A count of the changes of the reservations: it grows whenever anything is reserved or released, so that a
     * query repeated with the count unchanged may reuse its answer.
     *
     * @return the number of changes so far
     */
    public long changes() {
        return changes;
    }

    /** Whether a locked passage through a switch lies ahead of the rear on the route. */
    private static boolean stillAhead(Lock l, TrackRoute route, double rearM) {
        for (int i = route.legIndexAt(clampToRoute(route, rearM)); i + 1 < route.legCount(); i++) {
            TrackRoute.Leg leg = route.leg(i);
            if (leg.track().endpoint(leg.direction().exitEnd()).equals(l.from) && leg.endM() > rearM) {
                return true;
            }
        }
        return false;
    }

    private void remove(Holder h, int k) {
        Piece p = h.pieces.remove(k);
        p.list.remove(p);
    }

    /**
     * Releases everything an owner holds (it has left the network).
     *
     * @param owner the train
     */
    public void releaseAll(DispatchedTrain owner) {
        Holder h = holders.remove(owner);
        if (h == null) {
            return;
        }
        changes++;
        releases++;
        for (int k = h.pieces.size() - 1; k >= 0; k--) {
            remove(h, k);
        }
        for (Lock l : h.locks) {
            locks.get(l.sw).remove(l);
        }
        h.locks.clear();
    }

    // ---------------------------------------------------------------- queries

    /**
     * How far an owner holds the route from a point on, without a gap.
     *
     * @param owner the train
     * @param route its route
     * @param fromM where to start, metres along the route
     * @return the end of the reserved stretch, metres along the route ({@code fromM} if nothing is)
     */
    public double reservedUpTo(DispatchedTrain owner, TrackRoute route, double fromM) {
        return heldUpTo(owner, route, fromM, false);
    }

    /**
     * How far an owner holds direction locks along the route from a point on, without a gap (see {@link #lock}).
     *
     * @param owner the train
     * @param route its route
     * @param fromM where to start, metres along the route
     * @return the end of the locked stretch, metres along the route ({@code fromM} if nothing is)
     */
    public double lockedUpTo(DispatchedTrain owner, TrackRoute route, double fromM) {
        return heldUpTo(owner, route, fromM, true);
    }

    private double heldUpTo(DispatchedTrain owner, TrackRoute route, double fromM, boolean locks) {
        Holder h = holders.get(owner);
        if (h == null) {
            return fromM;
        }
        double reach = fromM;
        for (int i = route.legIndexAt(clampToRoute(route, fromM)); i < route.legCount(); i++) {
            TrackRoute.Leg leg = route.leg(i);
            if (leg.endM() <= reach + TOLERANCE_M) {
                continue;
            }
            double best = reach;
            boolean grew = true;
            while (grew) {
                grew = false;
                for (Piece p : h.pieces) {
                    if (p.track != leg.track() || p.direction != leg.direction() || p.lock != locks) {
                        continue;
                    }
                    double a = leg.distanceAt(leg.direction() == Direction.FORWARD ? p.lo : p.hi);
                    double b = leg.distanceAt(leg.direction() == Direction.FORWARD ? p.hi : p.lo);
                    if (a <= best + TOLERANCE_M && b > best + TOLERANCE_M) {
                        best = b;
                        grew = true;
                    }
                }
            }
            if (best < leg.endM() - TOLERANCE_M) {
                return best;
            }
            reach = leg.endM();
        }
        return reach;
    }

    /**
     * The owners in the way of the last request an owner made that was refused (or cut short).
     *
     * @param owner the train
     * @param out receives them, each once
     */
    public void blockersOf(DispatchedTrain owner, Set<DispatchedTrain> out) {
        Holder h = holders.get(owner);
        if (h != null && h.refusedBy != null) {
            out.add(h.refusedBy);
            for (int i = 0; h.moreBlockers != null && i < h.moreBlockers.size(); i++) {
                out.add(h.moreBlockers.get(i));
            }
        }
    }

    /**
     * @param owner a train
     * @return how many owners were in the way of its last refused (or cut short) request, as {@link #blockersOf}
     */
    public int blockerCount(DispatchedTrain owner) {
        Holder h = holders.get(owner);
        return h == null || h.refusedBy == null ? 0 : 1 + (h.moreBlockers == null ? 0 : h.moreBlockers.size());
    }

    /**
     * @param owner a train
     * @param i     0 … {@link #blockerCount} − 1, in the order the request met them
     * @return the owner that was in the way
     */
    public DispatchedTrain blocker(DispatchedTrain owner, int i) {
        Holder h = holders.get(owner);
        if (h == null || i < 0 || i >= blockerCount(owner)) {
            throw new IndexOutOfBoundsException("blocker " + i + " of " + blockerCount(owner) + " of " + owner);
        }
        return i == 0 ? h.refusedBy : h.moreBlockers.get(i - 1);
    }

    /**
     * What was in the way of an owner's last refused request, for messages.
     *
     * @param owner the train
     * @return e.g. {@code "L1 200.0-500.0 m (train 'b')"}, or empty
     */
    public String refusalOf(DispatchedTrain owner) {
        Holder h = holders.get(owner);
        return h == null ? "" : h.refusal();
    }

    /**
     * Whether an owner holds anything.
     *
     * @param owner the train
     * @return true if it holds a reservation
     */
    public boolean holdsAny(DispatchedTrain owner) {
        Holder h = holders.get(owner);
        return h != null && !h.pieces.isEmpty();
    }

    /**
     * The reserved stretches of a track, for pictures and reports.
     *
     * @param track the track
     * @return {lo, hi} offset pairs, m, with their owners in {@code owners}
     * @param owners receives the owner of each stretch, in the same order
     */
    public List<double[]> reservationsOn(RailwayTrack track, List<DispatchedTrain> owners) {
        List<double[]> out = new ArrayList<>();
        TrackReservations on = byTrack.get(track);
        if (on != null) {
            for (SortedIntervals<Piece> list : List.of(on.blocks, on.forward, on.backward)) {
                for (int i = 0; i < list.size(); i++) {
                    out.add(new double[] {list.get(i).lo, list.get(i).hi});
                    owners.add(list.get(i).holder.owner);
                }
            }
        }
        return out;
    }

    private static boolean containsIdentity(List<DispatchedTrain> list, DispatchedTrain o) {
        // By index: an iterator here was the largest allocation of a steady state (the SUMO scenario with signals).
        for (int i = 0, n = list.size(); i < n; i++) {
            if (list.get(i) == o) {
                return true;
            }
        }
        return false;
    }
}
