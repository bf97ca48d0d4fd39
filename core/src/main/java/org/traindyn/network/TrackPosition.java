package org.traindyn.network;

import java.util.Locale;
import java.util.Objects;

/** An immutable place on a track with a direction of travel: track, offset in metres from START, direction. */
public final class TrackPosition {

    private final RailwayTrack track;
    private final double offsetM;
    private final Direction direction;

    private TrackPosition(RailwayTrack track, double offsetM, Direction direction) {
        this.track = Objects.requireNonNull(track, "track");
        this.direction = Objects.requireNonNull(direction, "direction");
        if (!(offsetM >= 0.0 && offsetM <= track.length())) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "offset %s m is not on %s (0 … %s m)", offsetM, track, track.length()));
        }
        this.offsetM = offsetM;
    }

    /**
     * A position on a track.
     *
     * @param track the track
     * @param offsetM metres from its START, 0 … length
     * @param direction the direction of travel
     * @return the position
     */
    public static TrackPosition of(RailwayTrack track, double offsetM, Direction direction) {
        return new TrackPosition(track, offsetM, direction);
    }

    /** @return the track */
    public RailwayTrack track() {
        return track;
    }

    /** @return the offset from the track's START in metres */
    public double offsetM() {
        return offsetM;
    }

    /** @return the direction of travel */
    public Direction direction() {
        return direction;
    }

    /**
     * The distance left to the end the position is heading for.
     *
     * @return metres to the exit end
     */
    public double distanceToExitM() {
        return direction == Direction.FORWARD ? track.length() - offsetM : offsetM;
    }

    /**
     * The same place, facing the other way.
     *
     * @return the reversed position
     */
    public TrackPosition reversed() {
        return new TrackPosition(track, offsetM, direction.opposite());
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof TrackPosition)) {
            return false;
        }
        TrackPosition p = (TrackPosition) o;
        return p.track == track && Double.compare(p.offsetM, offsetM) == 0 && p.direction == direction;
    }

    @Override
    public int hashCode() {
        return Objects.hash(System.identityHashCode(track), offsetM, direction);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%s at %s m %s", track, offsetM, direction);
    }
}
