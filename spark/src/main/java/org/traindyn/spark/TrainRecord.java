package org.traindyn.spark;

import java.util.List;

/**
 * One train's log in a {@link ReplicationRecord}: its events and, in the first replication, its trajectory
 * samples (six values each, one after the other). A JavaBean for Spark's bean encoder.
 */
public final class TrainRecord implements java.io.Serializable {

    private static final long serialVersionUID = 1L;

    private String train;
    private double entryDelayS;
    private List<EventRecord> events;
    private double[] samples;
    private List<String> sampleTracks;
    private List<String> sampleModes;
    private List<String> sampleTraction;

    /** An empty record, for Spark's bean encoder. */
    public TrainRecord() {
    }

    /** @return the train's id */
    public String getTrain() {
        return train;
    }

    /** @param train the train's id */
    public void setTrain(String train) {
        this.train = train;
    }

    /** @return the entry delay drawn or given for it, s */
    public double getEntryDelayS() {
        return entryDelayS;
    }

    /** @param entryDelayS the entry delay drawn or given for it, s */
    public void setEntryDelayS(double entryDelayS) {
        this.entryDelayS = entryDelayS;
    }

    /** @return its events, in running order */
    public List<EventRecord> getEvents() {
        return events;
    }

    /** @param events its events, in running order */
    public void setEvents(List<EventRecord> events) {
        this.events = events;
    }

    /** @return its trajectory samples, six values each: time s, journey m, chainage m, offset m, speed m/s, acceleration m/s² */
    public double[] getSamples() {
        return samples;
    }

    /** @param samples its trajectory samples, six values each: time s, journey m, chainage m, offset m, speed m/s, acceleration m/s² */
    public void setSamples(double[] samples) {
        this.samples = samples;
    }

    /** @return the track under the head at each sample */
    public List<String> getSampleTracks() {
        return sampleTracks;
    }

    /** @param sampleTracks the track under the head at each sample */
    public void setSampleTracks(List<String> sampleTracks) {
        this.sampleTracks = sampleTracks;
    }

    /** @return the driving mode at each sample */
    public List<String> getSampleModes() {
        return sampleModes;
    }

    /** @param sampleModes the driving mode at each sample */
    public void setSampleModes(List<String> sampleModes) {
        this.sampleModes = sampleModes;
    }

    /** @return the traction mode at each sample */
    public List<String> getSampleTraction() {
        return sampleTraction;
    }

    /** @param sampleTraction the traction mode at each sample */
    public void setSampleTraction(List<String> sampleTraction) {
        this.sampleTraction = sampleTraction;
    }
}
