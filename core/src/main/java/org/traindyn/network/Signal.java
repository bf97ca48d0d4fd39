package org.traindyn.network;

import java.util.Locale;
import java.util.Objects;

/**
 * A signal at a position on a track, for one direction of travel: a train running that way may pass
 * it only once the route beyond it, to the next signal, is set for it. The track between
 * consecutive signals of a route is a block section. Immutable; made by {@link RailwayNetwork#addSignal}.
 */
public final class Signal {

    private final String id;
    private final RailwayTrack track;
    private final double offsetM;
    private final Direction direction;

    Signal(String id, RailwayTrack track, double offsetM, Direction direction) {
        this.id = id;
        this.track = Objects.requireNonNull(track, "track");
        this.offsetM = offsetM;
        this.direction = Objects.requireNonNull(direction, "direction");
    }

    /** @return the id */
    public String id() {
        return id;
    }

    /** @return the track it stands at */
    public RailwayTrack track() {
        return track;
    }

    /** @return its place on the track, m from the track's START */
    public double offsetM() {
        return offsetM;
    }

    /** @return the direction of travel it is for */
    public Direction direction() {
        return direction;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "signal '%s' (%s at %.1f m, %s)", id, track.id(), offsetM, direction);
    }
}
