package org.traindyn.spark;

import java.util.List;

/**
 * What one replication sends back from its task: its place and seed, how it ended, and each train's log as plain
 * values. A mutable JavaBean because Spark's bean encoder needs one ({@code Encoders.bean}); it only carries the
 * values between {@link ReplicationRecords} on the executor and on the driver.
 */
public final class ReplicationRecord implements java.io.Serializable {

    private static final long serialVersionUID = 1L;

    private int index;
    private long seed;
    private String deadlock;
    private String cannotObey;
    private String failure;
    private String error;
    private double endS;
    private double runTimeS;
    private List<TrainRecord> trains;

    /** An empty record, for Spark's bean encoder. */
    public ReplicationRecord() {
    }

    /** @return its place among the replications, 0 for the first */
    public int getIndex() {
        return index;
    }

    /** @param index its place among the replications, 0 for the first */
    public void setIndex(int index) {
        this.index = index;
    }

    /** @return the seed it ran with */
    public long getSeed() {
        return seed;
    }

    /** @param seed the seed it ran with */
    public void setSeed(long seed) {
        this.seed = seed;
    }

    /** @return the deadlock that stopped it, or null */
    public String getDeadlock() {
        return deadlock;
    }

    /** @param deadlock the deadlock that stopped it, or null */
    public void setDeadlock(String deadlock) {
        this.deadlock = deadlock;
    }

    /** @return the train the physics did not let obey and that stopped it (a stall, weak brakes on a fall), or null */
    public String getCannotObey() {
        return cannotObey;
    }

    /** @param cannotObey the train that could not obey the physics and stopped it, or null */
    public void setCannotObey(String cannotObey) {
        this.cannotObey = cannotObey;
    }

    /** @return the error that stopped it, reported by the simulation, or null */
    public String getFailure() {
        return failure;
    }

    /** @param failure the error that stopped it, reported by the simulation, or null */
    public void setFailure(String failure) {
        this.failure = failure;
    }

    /** @return why it could not run at all (an exception in the task), or null */
    public String getError() {
        return error;
    }

    /** @param error why it could not run at all (an exception in the task), or null */
    public void setError(String error) {
        this.error = error;
    }

    /** @return the model time it ended at, s */
    public double getEndS() {
        return endS;
    }

    /** @param endS the model time it ended at, s */
    public void setEndS(double endS) {
        this.endS = endS;
    }

    /** @return the wall-clock time it took, s */
    public double getRunTimeS() {
        return runTimeS;
    }

    /** @param runTimeS the wall-clock time it took, s */
    public void setRunTimeS(double runTimeS) {
        this.runTimeS = runTimeS;
    }

    /** @return each train's log, in timetable order */
    public List<TrainRecord> getTrains() {
        return trains;
    }

    /** @param trains each train's log, in timetable order */
    public void setTrains(List<TrainRecord> trains) {
        this.trains = trains;
    }
}
