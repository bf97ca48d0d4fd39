package org.traindyn.operations;

import java.util.Objects;
import org.traindyn.network.Direction;

/**
 * One point of a train's path: a station with the platform the train uses there, whether it stops,
 * its planned arrival and departure (equal for a pass) and, for a stop, its minimum dwell. Immutable.
 */
public final class TimetablePoint {

    private final Station station;
    private final Platform platform;
    private final Direction direction;
    private final boolean stops;
    private final double plannedArrivalS;
    private final double plannedDepartureS;
    private final double minDwellS;
    private final double extraDwellS;

    /**
     * Creates a point of a path.
     *
     * @param station the station
     * @param platform its platform the train uses
     * @param direction the train's direction of travel on the platform track
     * @param stops true for a stop, false for a pass
     * @param plannedArrivalS planned arrival (or pass), model time s
     * @param plannedDepartureS planned departure, model time s, &gt;= the arrival (equal for a pass)
     * @param minDwellS the shortest dwell, s (0 for a pass)
     * @param extraDwellS a dwell extension given to this stop in the timetable (a primary delay), s
     */
    public TimetablePoint(Station station, Platform platform, Direction direction, boolean stops, double plannedArrivalS,
                          double plannedDepartureS, double minDwellS, double extraDwellS) {
        this.station = Objects.requireNonNull(station, "station");
        this.platform = Objects.requireNonNull(platform, "platform");
        this.direction = Objects.requireNonNull(direction, "direction");
        if (!(plannedDepartureS >= plannedArrivalS)) {
            throw new IllegalArgumentException(station + ": departure before arrival");
        }
        if (!stops && (plannedDepartureS != plannedArrivalS || minDwellS != 0.0 || extraDwellS != 0.0)) {
            throw new IllegalArgumentException(station + ": a pass has no dwell");
        }
        this.stops = stops;
        this.plannedArrivalS = plannedArrivalS;
        this.plannedDepartureS = plannedDepartureS;
        this.minDwellS = minDwellS;
        this.extraDwellS = extraDwellS;
    }

    /** @return the station */
    public Station station() {
        return station;
    }

    /** @return the platform used */
    public Platform platform() {
        return platform;
    }

    /** @return the direction of travel on the platform track */
    public Direction direction() {
        return direction;
    }

    /** @return where the head stops or is taken as passing, m from the platform track's START */
    public double stopOffsetM() {
        return platform.stopOffsetM(direction);
    }

    /** @return true for a stop, false for a pass */
    public boolean stops() {
        return stops;
    }

    /** @return planned arrival (for a pass: the planned pass), model time s */
    public double plannedArrivalS() {
        return plannedArrivalS;
    }

    /** @return planned departure (for a pass: the planned pass), model time s */
    public double plannedDepartureS() {
        return plannedDepartureS;
    }

    /** @return the shortest dwell, s */
    public double minDwellS() {
        return minDwellS;
    }

    /** @return the dwell extension the timetable gives this stop, s */
    public double extraDwellS() {
        return extraDwellS;
    }
}
