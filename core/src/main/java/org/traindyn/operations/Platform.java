package org.traindyn.operations;

import java.util.Locale;
import java.util.Objects;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayTrack;

/**
 * A platform of a station: a track and, for each direction of travel it serves, the place where a
 * stopping train's head stands (its stop marker). A train passing the station without stopping is
 * recorded as passing when its head passes the same place. Immutable.
 */
public final class Platform {

    private final String id;
    private final RailwayTrack track;
    private final double forwardStopM;
    private final double backwardStopM;

    /**
     * Creates a platform.
     *
     * @param id the platform's name within its station
     * @param track the platform track
     * @param forwardStopM where the head of a train running forward (START to END) stops, m from the
     *                     track's START, or NaN if the platform does not serve that direction
     * @param backwardStopM the same for trains running backward (END to START), or NaN
     */
    public Platform(String id, RailwayTrack track, double forwardStopM, double backwardStopM) {
        this.id = Objects.requireNonNull(id, "id");
        this.track = Objects.requireNonNull(track, "track");
        if (Double.isNaN(forwardStopM) && Double.isNaN(backwardStopM)) {
            throw new IllegalArgumentException("platform '" + id + "' needs a stop for at least one direction");
        }
        for (double s : new double[] {forwardStopM, backwardStopM}) {
            if (!Double.isNaN(s) && !(s >= 0.0 && s <= track.length())) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "platform '%s': stop at %s m is off %s (0 … %s m)", id, s, track, track.length()));
            }
        }
        this.forwardStopM = forwardStopM;
        this.backwardStopM = backwardStopM;
    }

    /** @return the platform's name within its station */
    public String id() {
        return id;
    }

    /** @return the platform track */
    public RailwayTrack track() {
        return track;
    }

    /**
     * Whether trains running one way stop here.
     *
     * @param direction the direction of travel on the platform track
     * @return true if the platform has a stop for it
     */
    public boolean serves(Direction direction) {
        return !Double.isNaN(stopOffsetM(direction));
    }

    /**
     * Where a train's head stops.
     *
     * @param direction the direction of travel on the platform track
     * @return m from the track's START, NaN if the platform does not serve that direction
     */
    public double stopOffsetM(Direction direction) {
        return direction == Direction.FORWARD ? forwardStopM : backwardStopM;
    }

    /**
     * How much of the platform track lies behind the stop, where the train stands.
     *
     * @param direction the direction of travel
     * @return metres from the stop back to the track's end behind it
     */
    public double lengthBehindStopM(Direction direction) {
        double s = stopOffsetM(direction);
        return direction == Direction.FORWARD ? s : track.length() - s;
    }

    @Override
    public String toString() {
        return "platform '" + id + "' (" + track.id() + ")";
    }
}
