package org.traindyn.operations;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * What one train did in one replication: its events with plan and actual, and its trajectory samples
 * (time, distance run since the entry, place on the line, track, offset, speed, acceleration, driving mode,
 * traction mode).
 * Immutable.
 */
public final class TrainLog {

    private final TimetableTrain train;
    private final double entryDelayS;
    private final List<TimetableEvent> events;
    private final double[][] samples;
    private final List<String> sampleTracks;
    private final List<String> sampleModes;
    private final List<String> sampleTraction;

    TrainLog(TimetableTrain train, double entryDelayS, List<TimetableEvent> events, double[][] samples,
             List<String> sampleTracks, List<String> sampleModes, List<String> sampleTraction) {
        this.train = train;
        this.entryDelayS = entryDelayS;
        this.events = Collections.unmodifiableList(new ArrayList<>(events));
        this.samples = samples;
        this.sampleTracks = Collections.unmodifiableList(new ArrayList<>(sampleTracks));
        this.sampleModes = Collections.unmodifiableList(new ArrayList<>(sampleModes));
        this.sampleTraction = Collections.unmodifiableList(new ArrayList<>(sampleTraction));
    }

    /**
     * A train's log rebuilt from its parts: for a replication run in another process, whose record comes back as
     * plain values.
     *
     * @param train the timetable's train
     * @param entryDelayS the entry delay drawn or given for it, s
     * @param events its events in running order
     * @param samples its trajectory samples, each {time s, journey m, chainage m, offset on its track m, speed m/s,
     *     acceleration m/s²} (copied)
     * @param sampleTracks the track under the head at each sample
     * @param sampleModes the driving mode at each sample
     * @param sampleTraction the traction mode at each sample (empty for a train with one characteristic)
     * @return the log
     * @throws IllegalArgumentException if the sample lists differ in length or a sample has not six values
     */
    public static TrainLog of(TimetableTrain train, double entryDelayS, List<TimetableEvent> events,
                              double[][] samples, List<String> sampleTracks, List<String> sampleModes,
                              List<String> sampleTraction) {
        double[][] copy = new double[samples.length][];
        for (int i = 0; i < samples.length; i++) {
            if (samples[i].length != 6) {
                throw new IllegalArgumentException("a trajectory sample has six values, sample " + i + " has "
                        + samples[i].length);
            }
            copy[i] = samples[i].clone();
        }
        if (sampleTracks.size() != copy.length || sampleModes.size() != copy.length
                || sampleTraction.size() != copy.length) {
            throw new IllegalArgumentException("one track, mode and traction per sample: " + copy.length + " samples, "
                    + sampleTracks.size() + " tracks, " + sampleModes.size() + " modes, " + sampleTraction.size()
                    + " traction modes");
        }
        return new TrainLog(train, entryDelayS, events, copy, sampleTracks, sampleModes, sampleTraction);
    }

    /** @return the timetable's train */
    public TimetableTrain train() {
        return train;
    }

    /** @return the entry delay drawn or given for it, s */
    public double entryDelayS() {
        return entryDelayS;
    }

    /** @return its events in running order (actual NaN where it never got) */
    public List<TimetableEvent> events() {
        return events;
    }

    /** @return whether it left the network */
    public boolean finished() {
        return !Double.isNaN(events.get(events.size() - 1).actualS());
    }

    /** @return the number of trajectory samples */
    public int sampleCount() {
        return samples.length;
    }

    /**
     * @param i a sample index
     * @return {time s, journey m, chainage m, offset on its track m, speed m/s, acceleration m/s²}
     */
    public double[] sample(int i) {
        return samples[i].clone();
    }

    /**
     * @param i a sample index
     * @return the id of the track under the head then
     */
    public String sampleTrack(int i) {
        return sampleTracks.get(i);
    }

    /**
     * @param i a sample index
     * @return the driving mode then
     */
    public String sampleMode(int i) {
        return sampleModes.get(i);
    }

    /**
     * The traction mode at a sample, for a train with several ({@link TimetableTrain#traction()}).
     *
     * @param i the sample's index
     * @return the mode ({@code "25000V"}, {@code "thermal"}), or empty for a train with one characteristic
     */
    public String sampleTraction(int i) {
        return sampleTraction.get(i);
    }
}
