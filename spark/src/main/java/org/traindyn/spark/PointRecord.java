package org.traindyn.spark;

/**
 * A stop or point of interest of a {@link RuntimeRecord}: when the train got there and how fast it ran. A JavaBean
 * for Spark's bean encoder.
 */
public final class PointRecord implements java.io.Serializable {

    private static final long serialVersionUID = 1L;

    private int pair;
    private int index;
    private String name;
    private String kind;
    private double positionM;
    private double timeS;
    private double speedMps;
    private double departureS;

    /** An empty record, for Spark's bean encoder. */
    public PointRecord() {
    }

    /** @return the pair it belongs to, 1 for the first */
    public int getPair() {
        return pair;
    }

    /** @param pair the pair it belongs to, 1 for the first */
    public void setPair(int pair) {
        this.pair = pair;
    }

    /** @return its place along the path, 1 for the first */
    public int getIndex() {
        return index;
    }

    /** @param index its place along the path, 1 for the first */
    public void setIndex(int index) {
        this.index = index;
    }

    /** @return its name */
    public String getName() {
        return name;
    }

    /** @param name its name */
    public void setName(String name) {
        this.name = name;
    }

    /** @return stop or point_of_interest */
    public String getKind() {
        return kind;
    }

    /** @param kind stop or point_of_interest */
    public void setKind(String kind) {
        this.kind = kind;
    }

    /** @return its position along the path, m */
    public double getPositionM() {
        return positionM;
    }

    /** @param positionM its position along the path, m */
    public void setPositionM(double positionM) {
        this.positionM = positionM;
    }

    /** @return when the train got there (a stop: its arrival), s from the start */
    public double getTimeS() {
        return timeS;
    }

    /** @param timeS when the train got there (a stop: its arrival), s from the start */
    public void setTimeS(double timeS) {
        this.timeS = timeS;
    }

    /** @return the speed there, m/s */
    public double getSpeedMps() {
        return speedMps;
    }

    /** @param speedMps the speed there, m/s */
    public void setSpeedMps(double speedMps) {
        this.speedMps = speedMps;
    }

    /** @return a stop: when the train left, s from the start; NaN for a point of interest */
    public double getDepartureS() {
        return departureS;
    }

    /** @param departureS a stop: when the train left, s from the start; NaN for a point of interest */
    public void setDepartureS(double departureS) {
        this.departureS = departureS;
    }
}
