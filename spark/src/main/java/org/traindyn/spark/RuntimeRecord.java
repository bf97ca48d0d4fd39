package org.traindyn.spark;

import java.util.List;

/**
 * The result of one pair of a running-time batch: the pair as listed, the running time, distance, traction energy
 * and top speed, and the time at each stop and point of interest; or why it could not be computed. A mutable
 * JavaBean because Spark's bean encoder needs one; the figures are those of {@code traindyn runtime}, unrounded.
 */
public final class RuntimeRecord implements java.io.Serializable {

    private static final long serialVersionUID = 1L;

    private int pair;
    private int line;
    private String train;
    private String path;
    private String trainName;
    private String pathName;
    private double runningTimeS;
    private double distanceM;
    private double energyKWh;
    private double maxSpeedMps;
    private String error;
    private List<PointRecord> points;

    /** An empty record, for Spark's bean encoder. */
    public RuntimeRecord() {
    }

    /** @return its place in the batch, 1 for the first pair */
    public int getPair() {
        return pair;
    }

    /** @param pair its place in the batch, 1 for the first pair */
    public void setPair(int pair) {
        this.pair = pair;
    }

    /** @return its line in the batch file */
    public int getLine() {
        return line;
    }

    /** @param line its line in the batch file */
    public void setLine(int line) {
        this.line = line;
    }

    /** @return the train as listed */
    public String getTrain() {
        return train;
    }

    /** @param train the train as listed */
    public void setTrain(String train) {
        this.train = train;
    }

    /** @return the path as listed */
    public String getPath() {
        return path;
    }

    /** @param path the path as listed */
    public void setPath(String path) {
        this.path = path;
    }

    /** @return the train's name */
    public String getTrainName() {
        return trainName;
    }

    /** @param trainName the train's name */
    public void setTrainName(String trainName) {
        this.trainName = trainName;
    }

    /** @return the path's name */
    public String getPathName() {
        return pathName;
    }

    /** @param pathName the path's name */
    public void setPathName(String pathName) {
        this.pathName = pathName;
    }

    /** @return the running time, s (NaN if not computed) */
    public double getRunningTimeS() {
        return runningTimeS;
    }

    /** @param runningTimeS the running time, s (NaN if not computed) */
    public void setRunningTimeS(double runningTimeS) {
        this.runningTimeS = runningTimeS;
    }

    /** @return the distance run, m (NaN if not computed) */
    public double getDistanceM() {
        return distanceM;
    }

    /** @param distanceM the distance run, m (NaN if not computed) */
    public void setDistanceM(double distanceM) {
        this.distanceM = distanceM;
    }

    /** @return the traction energy, kWh (NaN if not computed) */
    public double getEnergyKWh() {
        return energyKWh;
    }

    /** @param energyKWh the traction energy, kWh (NaN if not computed) */
    public void setEnergyKWh(double energyKWh) {
        this.energyKWh = energyKWh;
    }

    /** @return the highest speed, m/s (NaN if not computed) */
    public double getMaxSpeedMps() {
        return maxSpeedMps;
    }

    /** @param maxSpeedMps the highest speed, m/s (NaN if not computed) */
    public void setMaxSpeedMps(double maxSpeedMps) {
        this.maxSpeedMps = maxSpeedMps;
    }

    /** @return why it could not be computed, or null */
    public String getError() {
        return error;
    }

    /** @param error why it could not be computed, or null */
    public void setError(String error) {
        this.error = error;
    }

    /** @return the stops and points of interest, in running order */
    public List<PointRecord> getPoints() {
        return points;
    }

    /** @param points the stops and points of interest, in running order */
    public void setPoints(List<PointRecord> points) {
        this.points = points;
    }
}
