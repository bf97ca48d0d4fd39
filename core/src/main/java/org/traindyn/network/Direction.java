package org.traindyn.network;

/** The direction of travel on a track: towards increasing offsets (FORWARD) or decreasing ones. */
public enum Direction {
    /** From START to END, offsets increasing. */
    FORWARD,
    /** From END to START, offsets decreasing. */
    BACKWARD;

    /**
     * The reverse direction.
     *
     * @return the other direction
     */
    public Direction opposite() {
        return this == FORWARD ? BACKWARD : FORWARD;
    }

    /**
     * The end a train travelling this way leaves the track by.
     *
     * @return END for FORWARD, START for BACKWARD
     */
    public TrackEnd exitEnd() {
        return this == FORWARD ? TrackEnd.END : TrackEnd.START;
    }

    /**
     * The end a train travelling this way enters the track by.
     *
     * @return START for FORWARD, END for BACKWARD
     */
    public TrackEnd entryEnd() {
        return this == FORWARD ? TrackEnd.START : TrackEnd.END;
    }

    /**
     * The direction of a train that has entered a track by the given end.
     *
     * @param entered the end it came in by
     * @return FORWARD after entering at START, BACKWARD after entering at END
     */
    public static Direction entering(TrackEnd entered) {
        return entered == TrackEnd.START ? FORWARD : BACKWARD;
    }

    /**
     * +1 for FORWARD, −1 for BACKWARD: the sign of the offset change per metre travelled.
     *
     * @return the sign
     */
    public int sign() {
        return this == FORWARD ? 1 : -1;
    }
}
