package org.traindyn.examples.peers;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import org.traindyn.network.Direction;

/**
 * One train of a peer's scenario, as the peer's input gives it: where and when it enters, how fast, where it stops and
 * for how long, where it ends, the tracks its route is given through (if any), and what train it is (a type of our
 * catalogue, or constant rates as SUMO's default rail vehicle and MATSim railsim's trains move). Immutable.
 */
public final class PeerTrain {

    /** A stop on the way: the head at an offset of a track, for a dwell. */
    public static final class Stop {
        final String track;
        final double offsetM;
        final double dwellS;

        Stop(String track, double offsetM, double dwellS) {
            this.track = track;
            this.offsetM = offsetM;
            this.dwellS = dwellS;
        }
    }

    final String name;
    final String entryTrack;
    final double entryOffsetM;
    final Direction direction;
    final double entrySpeedMps;
    final double departS;
    final String endTrack;
    final double endOffsetM;
    final boolean stopsAtEnd;
    final List<Stop> stops;
    final List<String> via;
    /** Our catalogue's type, or null for constant rates. */
    final String catalogueType;
    final double lengthM;
    final double accelerationMps2;
    final double decelerationMps2;
    final double maxSpeedMps;

    private PeerTrain(Builder b) {
        this.name = b.name;
        this.entryTrack = b.entryTrack;
        this.entryOffsetM = b.entryOffsetM;
        this.direction = b.direction;
        this.entrySpeedMps = b.entrySpeedMps;
        this.departS = b.departS;
        this.endTrack = b.endTrack;
        this.endOffsetM = b.endOffsetM;
        this.stopsAtEnd = b.stopsAtEnd;
        this.stops = Collections.unmodifiableList(new ArrayList<>(b.stops));
        this.via = b.via == null ? null : List.copyOf(b.via);
        this.catalogueType = b.catalogueType;
        this.lengthM = b.lengthM;
        this.accelerationMps2 = b.accelerationMps2;
        this.decelerationMps2 = b.decelerationMps2;
        this.maxSpeedMps = b.maxSpeedMps;
    }

    /** @return its name, the peer's */
    public String name() {
        return name;
    }

    /**
     * A train entering at a place.
     *
     * @param name its name
     * @param departS when it enters, s
     * @param track the entry track
     * @param offsetM where its head is, m from the track's START
     * @param direction its direction of travel there
     * @return a builder
     */
    static Builder at(String name, double departS, String track, double offsetM, Direction direction) {
        return new Builder(name, departS, track, offsetM, direction);
    }

    /** Builds a train. */
    static final class Builder {
        private final String name;
        private final double departS;
        private final String entryTrack;
        private final double entryOffsetM;
        private final Direction direction;
        private double entrySpeedMps;
        private String endTrack;
        private double endOffsetM = Double.NaN;
        private boolean stopsAtEnd;
        private final List<Stop> stops = new ArrayList<>();
        private List<String> via;
        private String catalogueType;
        private double lengthM;
        private double accelerationMps2;
        private double decelerationMps2;
        private double maxSpeedMps;

        private Builder(String name, double departS, String track, double offsetM, Direction direction) {
            this.name = name;
            this.departS = departS;
            this.entryTrack = track;
            this.entryOffsetM = offsetM;
            this.direction = direction;
        }

        Builder speed(double mps) {
            this.entrySpeedMps = mps;
            return this;
        }

        Builder stop(String track, double offsetM, double dwellS) {
            stops.add(new Stop(track, offsetM, dwellS));
            return this;
        }

        /** Leaves at the far end of a track (running on, as a SUMO trip ends). */
        Builder leavesAt(String track) {
            this.endTrack = track;
            return this;
        }

        /** Ends standing at an offset of a track (as a MATSim transit line's last stop). */
        Builder endsAt(String track, double offsetM) {
            this.endTrack = track;
            this.endOffsetM = offsetM;
            this.stopsAtEnd = true;
            return this;
        }

        /** Its route is given through these tracks (SUMO's via, railsim's route). */
        Builder via(List<String> tracks) {
            this.via = tracks;
            return this;
        }

        Builder type(String catalogue) {
            this.catalogueType = catalogue;
            return this;
        }

        Builder rates(double lengthM, double accelerationMps2, double decelerationMps2, double maxSpeedMps) {
            this.lengthM = lengthM;
            this.accelerationMps2 = accelerationMps2;
            this.decelerationMps2 = decelerationMps2;
            this.maxSpeedMps = maxSpeedMps;
            return this;
        }

        PeerTrain build() {
            Objects.requireNonNull(endTrack, "end");
            return new PeerTrain(this);
        }
    }
}
