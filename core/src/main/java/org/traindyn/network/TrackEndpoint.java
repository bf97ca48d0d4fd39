package org.traindyn.network;

import java.util.Objects;

/** One end of one track, as joined by a switch. Obtain it with {@link RailwayTrack#start()} or {@link RailwayTrack#end()}. */
public final class TrackEndpoint {

    private final RailwayTrack track;
    private final TrackEnd end;

    TrackEndpoint(RailwayTrack track, TrackEnd end) {
        this.track = track;
        this.end = end;
    }

    /** @return the track */
    public RailwayTrack track() {
        return track;
    }

    /** @return which of its ends */
    public TrackEnd end() {
        return end;
    }

    /**
     * The offset of this end on its track.
     *
     * @return 0 m for START, the track length in metres for END
     */
    public double offsetM() {
        return end == TrackEnd.START ? 0.0 : track.length();
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof TrackEndpoint)) {
            return false;
        }
        TrackEndpoint e = (TrackEndpoint) o;
        return e.track == track && e.end == end;
    }

    @Override
    public int hashCode() {
        return Objects.hash(System.identityHashCode(track), end);
    }

    @Override
    public String toString() {
        return track.id() + " " + end;
    }
}
