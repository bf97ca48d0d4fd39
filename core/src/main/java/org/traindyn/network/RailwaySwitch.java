package org.traindyn.network;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * A junction of track ends that says which ends connect, as real ones do (the kinds AnyLogic's rail
 * library has): a joint of two ends; a turnout joining one end (the toe) to two or more on its other
 * side (a ladder of turnouts drawn as one, for a station throat); a crossing (diamond) joining two
 * pairs straight across; single and double slips, a crossing with one or two turning legs. A train
 * passes a switch only along a leg, so it never turns back through it. Immutable.
 */
public final class RailwaySwitch {

    /** What kind of junction a switch is, and so which legs it has. */
    public enum Kind {
        /** Two track ends joined end to end. */
        JOINT,
        /** One end (the toe) to each of two or more on the other side. */
        TURNOUT,
        /** Two pairs of ends straight across: a1–b1 and a2–b2. */
        CROSSING,
        /** A crossing with one turning leg: a1–b1, a2–b2 and a1–b2. */
        SINGLE_SLIP,
        /** A crossing with both turning legs: a1–b1, a2–b2, a1–b2 and a2–b1. */
        DOUBLE_SLIP
    }

    private final String id;
    private final Kind kind;
    private final List<TrackEndpoint> endpoints;
    /** Pairs of indices into {@link #endpoints}: the legs a train may run along, in either direction. */
    private final int[][] legs;

    /**
     * Creates a joint of two track ends (kept for models written before switches had legs).
     *
     * @param id a name, unique within its network
     * @param endpoints exactly two different track ends
     * @throws IllegalArgumentException for more ends: say which connect with {@link #turnout},
     *     {@link #crossing}, {@link #singleSlip} or {@link #doubleSlip}
     */
    public RailwaySwitch(String id, TrackEndpoint... endpoints) {
        this(id, endpoints == null ? null : List.of(endpoints));
    }

    /**
     * Creates a joint of two track ends.
     *
     * @param id a name, unique within its network
     * @param endpoints exactly two different track ends
     */
    public RailwaySwitch(String id, List<TrackEndpoint> endpoints) {
        this(id, Kind.JOINT, checkedJoint(id, endpoints), new int[][] {{0, 1}});
    }

    private RailwaySwitch(String id, Kind kind, List<TrackEndpoint> endpoints, int[][] legs) {
        if (id == null || id.isBlank()) {
            throw new IllegalArgumentException("a switch needs a non-blank id, got " + (id == null ? "null" : "'" + id + "'"));
        }
        List<TrackEndpoint> list = new ArrayList<>(endpoints.size());
        for (TrackEndpoint e : endpoints) {
            Objects.requireNonNull(e, "switch '" + id + "': track end");
            if (list.contains(e)) {
                throw new IllegalArgumentException("switch '" + id + "' lists track end " + e + " twice");
            }
            list.add(e);
        }
        this.id = id;
        this.kind = kind;
        this.endpoints = Collections.unmodifiableList(list);
        this.legs = legs;
    }

    private static List<TrackEndpoint> checkedJoint(String id, List<TrackEndpoint> endpoints) {
        int n = endpoints == null ? 0 : endpoints.size();
        if (n == 2) {
            return endpoints;
        }
        if (n > 2) {
            throw new IllegalArgumentException("switch '" + id + "' joins " + n + " track ends " + endpoints
                    + "; say which connect: RailwaySwitch.turnout (one end to several), crossing, singleSlip or"
                    + " doubleSlip (RailwayNetwork.addTurnout and so on)");
        }
        throw new IllegalArgumentException("switch '" + id + "' joins " + n + " track end(s) "
                + (endpoints == null ? "[]" : endpoints) + "; a switch needs at least two");
    }

    /**
     * A joint: two track ends joined end to end.
     *
     * @param id a name, unique within its network
     * @param a one end
     * @param b the other
     * @return the switch
     */
    public static RailwaySwitch joint(String id, TrackEndpoint a, TrackEndpoint b) {
        return new RailwaySwitch(id, List.of(a, b));
    }

    /**
     * A turnout: a train entering at the toe leaves by any branch, and from any branch by the toe;
     * never from one branch to another. More than two branches stand for a ladder of turnouts.
     *
     * @param id a name, unique within its network
     * @param toe the end on the switch's own side
     * @param branches the ends on its other side, two or more
     * @return the switch
     */
    public static RailwaySwitch turnout(String id, TrackEndpoint toe, TrackEndpoint... branches) {
        if (branches == null || branches.length < 2) {
            throw new IllegalArgumentException("turnout '" + id + "' needs two or more branches besides its toe "
                    + toe + ", got " + (branches == null ? 0 : branches.length));
        }
        List<TrackEndpoint> ends = new ArrayList<>();
        ends.add(toe);
        ends.addAll(java.util.Arrays.asList(branches));
        int[][] legs = new int[branches.length][];
        for (int i = 0; i < branches.length; i++) {
            legs[i] = new int[] {0, i + 1};
        }
        return new RailwaySwitch(id, Kind.TURNOUT, ends, legs);
    }

    /**
     * A crossing (diamond): a1 straight across to b1, a2 straight across to b2.
     *
     * @param id a name, unique within its network
     * @param a1 first line, one side
     * @param b1 first line, other side
     * @param a2 second line, one side
     * @param b2 second line, other side
     * @return the switch
     */
    public static RailwaySwitch crossing(String id, TrackEndpoint a1, TrackEndpoint b1, TrackEndpoint a2,
                                         TrackEndpoint b2) {
        return new RailwaySwitch(id, Kind.CROSSING, List.of(a1, b1, a2, b2), new int[][] {{0, 1}, {2, 3}});
    }

    /**
     * A single slip: a crossing whose trains may also turn from a1 to b2 (and back).
     *
     * @param id a name, unique within its network
     * @param a1 first line, one side
     * @param b1 first line, other side
     * @param a2 second line, one side
     * @param b2 second line, other side
     * @return the switch
     */
    public static RailwaySwitch singleSlip(String id, TrackEndpoint a1, TrackEndpoint b1, TrackEndpoint a2,
                                           TrackEndpoint b2) {
        return new RailwaySwitch(id, Kind.SINGLE_SLIP, List.of(a1, b1, a2, b2), new int[][] {{0, 1}, {2, 3}, {0, 3}});
    }

    /**
     * A double slip: a crossing whose trains may also turn from a1 to b2 and from a2 to b1.
     *
     * @param id a name, unique within its network
     * @param a1 first line, one side
     * @param b1 first line, other side
     * @param a2 second line, one side
     * @param b2 second line, other side
     * @return the switch
     */
    public static RailwaySwitch doubleSlip(String id, TrackEndpoint a1, TrackEndpoint b1, TrackEndpoint a2,
                                           TrackEndpoint b2) {
        return new RailwaySwitch(id, Kind.DOUBLE_SLIP, List.of(a1, b1, a2, b2),
                new int[][] {{0, 1}, {2, 3}, {0, 3}, {2, 1}});
    }

    /** @return the id */
    public String id() {
        return id;
    }

    /** @return what kind of junction it is */
    public Kind kind() {
        return kind;
    }

    /** @return the joined track ends, in the order given (the toe first for a turnout) */
    public List<TrackEndpoint> endpoints() {
        return endpoints;
    }

    /**
     * Whether a train can pass between two track ends through this switch: along one of its legs.
     *
     * @param a one end
     * @param b another end
     * @return true if a leg joins them
     */
    public boolean connects(TrackEndpoint a, TrackEndpoint b) {
        int i = endpoints.indexOf(a);
        int j = endpoints.indexOf(b);
        if (i < 0 || j < 0 || i == j) {
            return false;
        }
        for (int[] leg : legs) {
            if ((leg[0] == i && leg[1] == j) || (leg[0] == j && leg[1] == i)) {
                return true;
            }
        }
        return false;
    }

    /**
     * The ends a train that comes in at one end can leave by.
     *
     * @param entry the end it comes in at
     * @return the ends at the other side of its legs, in the order of the legs (empty if not joined here)
     */
    public List<TrackEndpoint> connectedTo(TrackEndpoint entry) {
        int i = endpoints.indexOf(entry);
        List<TrackEndpoint> out = new ArrayList<>(2);
        if (i < 0) {
            return out;
        }
        for (int[] leg : legs) {
            if (leg[0] == i) {
                out.add(endpoints.get(leg[1]));
            } else if (leg[1] == i) {
                out.add(endpoints.get(leg[0]));
            }
        }
        return out;
    }

    /**
     * Whether this switch joins an end of the track.
     *
     * @param track the track
     * @return true if one of its ends is joined here
     */
    public boolean joins(RailwayTrack track) {
        for (TrackEndpoint e : endpoints) {
            if (e.track() == track) {
                return true;
            }
        }
        return false;
    }

    @Override
    public String toString() {
        return kind.name().toLowerCase(java.util.Locale.ROOT).replace('_', ' ') + " '" + id + "' " + endpoints;
    }
}
