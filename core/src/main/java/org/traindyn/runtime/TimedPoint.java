package org.traindyn.runtime;

/** When the train passes a point of interest or stands at a stop, and how fast. Immutable. */
public final class TimedPoint {

    /** What kind of point it is. */
    public enum Kind {
        /** A scheduled stop (arrival time; the train leaves after its dwell). */
        STOP,
        /** A point of interest passed by the head or the rear. */
        POINT_OF_INTEREST
    }

    private final String name;
    private final Kind kind;
    private final double positionM;
    private final double timeS;
    private final double speedMps;
    private final double departureS;

    TimedPoint(String name, Kind kind, double positionM, double timeS, double speedMps, double departureS) {
        this.name = name;
        this.kind = kind;
        this.positionM = positionM;
        this.timeS = timeS;
        this.speedMps = speedMps;
        this.departureS = departureS;
    }

    /** @return the point's name */
    public String name() {
        return name;
    }

    /** @return stop or point of interest */
    public Kind kind() {
        return kind;
    }

    /** @return the point's position on the route, m */
    public double positionM() {
        return positionM;
    }

    /** @return passing or arrival time since departure, s */
    public double timeS() {
        return timeS;
    }

    /** @return speed when passing, m/s (0 at a stop) */
    public double speedMps() {
        return speedMps;
    }

    /** @return departure time after the dwell for a stop, s; equal to {@link #timeS()} otherwise */
    public double departureS() {
        return departureS;
    }
}
