package com.anylogic.libraries.rail;

import com.anylogic.engine.Agent;
import com.anylogic.engine.markup.RailwayTrack;

/** Test stand-in of AnyLogic's rail car (test code only): where its front is, set by the test. */
public class RailCar extends Agent {
    /** The track under the front, set by the test. */
    public RailwayTrack track;
    /** The front's offset on it, pixels, set by the test. */
    public double offsetPx;

    /**
     * @param front true for the front side (the only one the template asks for)
     * @return the track under that side
     */
    public RailwayTrack getTrack(boolean front) {
        return track;
    }

    /**
     * @param front true for the front side
     * @return the offset of that side from the track's start, pixels
     */
    public double getOffset(boolean front) {
        return offsetPx;
    }
}
