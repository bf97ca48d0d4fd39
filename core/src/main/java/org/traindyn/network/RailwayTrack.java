package org.traindyn.network;

import java.util.Objects;
import java.util.Optional;
import org.traindyn.units.Speed;

/**
 * A piece of track: an id and a polyline whose first point is the {@link TrackEnd#START} and last
 * point the {@link TrackEnd#END}. Offsets on the track are metres from START along the polyline.
 * Immutable; two tracks are equal only if they are the same object.
 */
public final class RailwayTrack {

    private final String id;
    private final ShapePolyLine shape;
    private final TrackEndpoint start;
    private final TrackEndpoint end;
    private final Speed speedLimit;

    /**
     * Creates a track without a speed limit of its own.
     *
     * @param id a name, unique within its network
     * @param shape its geometry, points in metres
     */
    public RailwayTrack(String id, ShapePolyLine shape) {
        this(id, shape, null);
    }

    /**
     * Creates a track with a line speed limit, which every train on it obeys until its rear has left it.
     *
     * @param id a name, unique within its network
     * @param shape its geometry, points in metres
     * @param speedLimit the limit, &gt; 0, or null for none
     */
    public RailwayTrack(String id, ShapePolyLine shape, Speed speedLimit) {
        if (id == null || id.isBlank()) {
            throw new IllegalArgumentException("a track needs a non-blank id, got " + (id == null ? "null" : "'" + id + "'"));
        }
        if (shape == null) {
            throw new IllegalArgumentException("track '" + id + "' has no geometry: its ShapePolyLine is null");
        }
        if (speedLimit != null && !(speedLimit.toMps() > 0.0)) {
            throw new IllegalArgumentException("track '" + id + "': speed limit must be > 0 km/h, was " + speedLimit);
        }
        this.id = id;
        this.shape = shape;
        this.speedLimit = speedLimit;
        this.start = new TrackEndpoint(this, TrackEnd.START);
        this.end = new TrackEndpoint(this, TrackEnd.END);
    }

    /** @return the id */
    public String id() {
        return id;
    }

    /** @return the line speed limit on this track, or empty if it has none of its own */
    public Optional<Speed> speedLimit() {
        return Optional.ofNullable(speedLimit);
    }

    /** @return the line speed limit, m/s, +∞ if none */
    public double speedLimitMps() {
        return speedLimit == null ? Double.POSITIVE_INFINITY : speedLimit.toMps();
    }

    /** @return the geometry */
    public ShapePolyLine shape() {
        return shape;
    }

    /**
     * The length along the polyline.
     *
     * @return the length in metres
     */
    public double length() {
        return shape.length();
    }

    /** @return the START end of this track, for joining it with a switch */
    public TrackEndpoint start() {
        return start;
    }

    /** @return the END end of this track, for joining it with a switch */
    public TrackEndpoint end() {
        return end;
    }

    /**
     * One of the two ends.
     *
     * @param which START or END
     * @return that end of this track
     */
    public TrackEndpoint endpoint(TrackEnd which) {
        return Objects.requireNonNull(which, "which") == TrackEnd.START ? start : end;
    }

    /**
     * The point at an offset from START.
     *
     * @param offsetM the offset in metres, 0 … {@link #length()}
     * @return the point
     */
    public ShapePolyLine.Point pointAt(double offsetM) {
        return shape.pointAt(offsetM);
    }

    @Override
    public String toString() {
        return "track '" + id + "'";
    }
}
