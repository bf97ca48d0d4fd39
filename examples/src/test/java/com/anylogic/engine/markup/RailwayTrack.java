package com.anylogic.engine.markup;

import com.anylogic.engine.LengthUnits;

/** Test stand-in of AnyLogic's railway track (test code only): a name and a length. */
public class RailwayTrack {
    private final String name;
    private final double lengthM;

    /**
     * @param name for messages
     * @param lengthM length, m
     */
    public RailwayTrack(String name, double lengthM) {
        this.name = name;
        this.lengthM = lengthM;
    }

    /**
     * @param units METER
     * @return the length in those units
     */
    public double length(LengthUnits units) {
        return lengthM;
    }

    @Override
    public String toString() {
        return name;
    }
}
