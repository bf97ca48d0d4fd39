package org.traindyn.network;

/** One of the two ends of a track: where its polyline starts (offset 0) or ends (offset = length). */
public enum TrackEnd {
    /** The first point of the polyline, offset 0 m. */
    START,
    /** The last point of the polyline, offset = track length. */
    END;

    /**
     * The other end.
     *
     * @return END for START and START for END
     */
    public TrackEnd opposite() {
        return this == START ? END : START;
    }
}
