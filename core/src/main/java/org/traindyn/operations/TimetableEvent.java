package org.traindyn.operations;

import java.util.Collections;
import java.util.Map;
import java.util.TreeMap;

/**
 * One recorded event of a train: what it was, where, when it was planned and when it happened, the delay
 * and how much of it is primary (the train's own perturbations) and how much caught from other trains,
 * with the trains it was caught from. Immutable.
 *
 * <p>The delay is the lateness {@code max(0, actual − planned)}: an early arrival or pass counts as on time
 * (a departure is never early). The primary part is the delay the train would have had alone on the network
 * with its own perturbations (its unhindered running times, its dwells and planned departures), at most the
 * delay; the caught part is the rest (less than 10 ms of it counts as rounding, primary).
 */
public final class TimetableEvent {

    /** The kinds of event. */
    public enum Kind {
        /** The train entered the network. */
        ENTRY,
        /** It stood at a stop. */
        ARRIVAL,
        /** It started from a stop. */
        DEPARTURE,
        /** Its head passed a station it does not stop at. */
        PASS,
        /** It left the network. */
        EXIT
    }

    private final String train;
    private final Kind kind;
    private final Station station;
    private final Platform platform;
    private final double plannedS;
    private final double actualS;
    private final double primaryS;
    private final double journeyM;
    private final double chainageM;
    private final double speedMps;
    private final Map<String, Double> caughtFromS;

    TimetableEvent(String train, Kind kind, Station station, Platform platform, double plannedS, double actualS,
                   double primaryS, double journeyM, double chainageM, double speedMps, Map<String, Double> caughtFromS) {
        this.train = train;
        this.kind = kind;
        this.station = station;
        this.platform = platform;
        this.plannedS = plannedS;
        this.actualS = actualS;
        this.primaryS = primaryS;
        this.journeyM = journeyM;
        this.chainageM = chainageM;
        this.speedMps = speedMps;
        this.caughtFromS = Collections.unmodifiableMap(new TreeMap<>(caughtFromS));
    }

    /**
     * An event as recorded, rebuilt from its parts: for a replication run in another process, whose record
     * comes back as plain values (the station and platform looked up again in the timetable's network).
     *
     * @param train the train's id
     * @param kind what happened
     * @param station the station, or null for an entry or exit
     * @param platform the platform, or null for an entry or exit
     * @param plannedS the planned time, model time s (NaN if none)
     * @param actualS when it happened, model time s (NaN if the train never got there)
     * @param unhinderedS when it would have happened had the train been alone, model time s
     *     ({@link #unhinderedS()})
     * @param journeyM the head's distance run since the entry, m
     * @param chainageM the place on the line, m
     * @param speedMps the speed then, m/s
     * @param caughtFromS the trains the caught delay grew from, with the seconds each added
     * @return the event
     */
    public static TimetableEvent of(String train, Kind kind, Station station, Platform platform, double plannedS,
                                    double actualS, double unhinderedS, double journeyM, double chainageM,
                                    double speedMps, Map<String, Double> caughtFromS) {
        return new TimetableEvent(train, kind, station, platform, plannedS, actualS, unhinderedS, journeyM, chainageM,
                speedMps, caughtFromS);
    }

    /** @return the train's id */
    public String train() {
        return train;
    }

    /** @return what happened */
    public Kind kind() {
        return kind;
    }

    /** @return the station, or null for an entry or exit */
    public Station station() {
        return station;
    }

    /** @return the platform, or null for an entry or exit */
    public Platform platform() {
        return platform;
    }

    /** @return the planned time, model time s (NaN if the timetable gives none) */
    public double plannedS() {
        return plannedS;
    }

    /** @return when it happened, model time s (NaN if the train never got there) */
    public double actualS() {
        return actualS;
    }

    /** @return actual − planned, s (negative: early; NaN without plan or actual) */
    public double deviationS() {
        return actualS - plannedS;
    }

    /** @return the delay, {@code max(0, actual − planned)}, s (NaN without plan or actual) */
    public double delayS() {
        double d = deviationS();
        return Double.isNaN(d) ? d : Math.max(0.0, d);
    }

    /** @return the primary part of the delay, s */
    public double primaryDelayS() {
        double d = delayS();
        if (Double.isNaN(d)) {
            return d;
        }
        double p = Math.max(0.0, Math.min(d, primaryS - plannedS));
        // A train alone and among others runs on the calculation grid at other phases: milliseconds apart.
        return d - p < TimetableSimulation.ROUNDING_S ? d : p;
    }

    /** @return the part of the delay caught from other trains, s */
    public double caughtDelayS() {
        double d = delayS();
        return Double.isNaN(d) ? d : d - primaryDelayS();
    }

    /** @return when it would have happened had the train been alone (its own perturbations only), model time s */
    public double unhinderedS() {
        return primaryS;
    }

    /** @return the head's distance run since the entry, m */
    public double journeyM() {
        return journeyM;
    }

    /** @return the place on the line, m (the station's chainage, or extrapolated for entry and exit) */
    public double chainageM() {
        return chainageM;
    }

    /** @return the speed then, m/s */
    public double speedMps() {
        return speedMps;
    }

    /**
     * The trains that the caught delay grew from since the previous event, with the seconds each added
     * (shared out by the time this train waited for routes they held; "?" where no train was seen).
     *
     * @return train id to seconds, sorted by id
     */
    public Map<String, Double> caughtFromS() {
        return caughtFromS;
    }
}
