package org.traindyn.spark;

import java.util.Map;

/**
 * One event in a {@link TrainRecord}: its kind, station and platform by id, and its times and place. A JavaBean
 * for Spark's bean encoder.
 */
public final class EventRecord implements java.io.Serializable {

    private static final long serialVersionUID = 1L;

    private String kind;
    private String station;
    private String platform;
    private double plannedS;
    private double actualS;
    private double unhinderedS;
    private double journeyM;
    private double chainageM;
    private double speedMps;
    private Map<String, Double> caughtFromS;

    /** An empty record, for Spark's bean encoder. */
    public EventRecord() {
    }

    /** @return what happened: the name of a TimetableEvent.Kind */
    public String getKind() {
        return kind;
    }

    /** @param kind what happened: the name of a TimetableEvent.Kind */
    public void setKind(String kind) {
        this.kind = kind;
    }

    /** @return the station's id, or null for an entry or exit */
    public String getStation() {
        return station;
    }

    /** @param station the station's id, or null for an entry or exit */
    public void setStation(String station) {
        this.station = station;
    }

    /** @return the platform's id, or null for an entry or exit */
    public String getPlatform() {
        return platform;
    }

    /** @param platform the platform's id, or null for an entry or exit */
    public void setPlatform(String platform) {
        this.platform = platform;
    }

    /** @return the planned time, model time s (NaN if none) */
    public double getPlannedS() {
        return plannedS;
    }

    /** @param plannedS the planned time, model time s (NaN if none) */
    public void setPlannedS(double plannedS) {
        this.plannedS = plannedS;
    }

    /** @return when it happened, model time s (NaN if never) */
    public double getActualS() {
        return actualS;
    }

    /** @param actualS when it happened, model time s (NaN if never) */
    public void setActualS(double actualS) {
        this.actualS = actualS;
    }

    /** @return when it would have happened had the train been alone, model time s */
    public double getUnhinderedS() {
        return unhinderedS;
    }

    /** @param unhinderedS when it would have happened had the train been alone, model time s */
    public void setUnhinderedS(double unhinderedS) {
        this.unhinderedS = unhinderedS;
    }

    /** @return the head's distance run since the entry, m */
    public double getJourneyM() {
        return journeyM;
    }

    /** @param journeyM the head's distance run since the entry, m */
    public void setJourneyM(double journeyM) {
        this.journeyM = journeyM;
    }

    /** @return the place on the line, m */
    public double getChainageM() {
        return chainageM;
    }

    /** @param chainageM the place on the line, m */
    public void setChainageM(double chainageM) {
        this.chainageM = chainageM;
    }

    /** @return the speed then, m/s */
    public double getSpeedMps() {
        return speedMps;
    }

    /** @param speedMps the speed then, m/s */
    public void setSpeedMps(double speedMps) {
        this.speedMps = speedMps;
    }

    /** @return the trains the caught delay grew from, with the seconds each added */
    public Map<String, Double> getCaughtFromS() {
        return caughtFromS;
    }

    /** @param caughtFromS the trains the caught delay grew from, with the seconds each added */
    public void setCaughtFromS(Map<String, Double> caughtFromS) {
        this.caughtFromS = caughtFromS;
    }
}
