package org.traindyn.network;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * A junction of two or more track ends. Every end is connected to every other (all-to-all): a train
 * may pass from any joined track to any other; there is no switch state. Immutable.
 */
public final class RailwaySwitch {

    private final String id;
    private final List<TrackEndpoint> endpoints;

    /**
     * Creates a switch.
     *
     * @param id a name, unique within its network
     * @param endpoints the track ends it joins, at least two, all different
     */
    public RailwaySwitch(String id, TrackEndpoint... endpoints) {
        this(id, endpoints == null ? null : List.of(endpoints));
    }

    /**
     * Creates a switch.
     *
     * @param id a name, unique within its network
     * @param endpoints the track ends it joins, at least two, all different
     */
    public RailwaySwitch(String id, List<TrackEndpoint> endpoints) {
        if (id == null || id.isBlank()) {
            throw new IllegalArgumentException("a switch needs a non-blank id, got " + (id == null ? "null" : "'" + id + "'"));
        }
        if (endpoints == null || endpoints.size() < 2) {
            throw new IllegalArgumentException("switch '" + id + "' joins " + (endpoints == null ? 0 : endpoints.size())
                    + " track end(s) " + (endpoints == null ? "[]" : endpoints) + "; a switch needs at least two");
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
        this.endpoints = Collections.unmodifiableList(list);
    }

    /** @return the id */
    public String id() {
        return id;
    }

    /** @return the joined track ends, in the order given */
    public List<TrackEndpoint> endpoints() {
        return endpoints;
    }

    /**
     * Whether a train can pass between two track ends through this switch.
     *
     * @param a one end
     * @param b another end
     * @return true if both are joined here and different
     */
    public boolean connects(TrackEndpoint a, TrackEndpoint b) {
        return !a.equals(b) && endpoints.contains(a) && endpoints.contains(b);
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
        return "switch '" + id + "' " + endpoints;
    }
}
