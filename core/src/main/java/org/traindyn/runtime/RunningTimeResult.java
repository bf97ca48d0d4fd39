package org.traindyn.runtime;

import java.util.Collections;
import java.util.List;

/** The outcome of a running-time calculation: totals, timed points and the trajectory. Immutable. */
public final class RunningTimeResult {

    private final double runningTimeS;
    private final double distanceM;
    private final double tractionEnergyJ;
    private final double maxSpeedMps;
    private final List<TimedPoint> points;
    private final Trajectory trajectory;

    RunningTimeResult(double runningTimeS, double distanceM, double tractionEnergyJ, double maxSpeedMps,
                      List<TimedPoint> points, Trajectory trajectory) {
        this.runningTimeS = runningTimeS;
        this.distanceM = distanceM;
        this.tractionEnergyJ = tractionEnergyJ;
        this.maxSpeedMps = maxSpeedMps;
        this.points = Collections.unmodifiableList(points);
        this.trajectory = trajectory;
    }

    /** @return time from departure at rest to the final halt, dwell times included, s */
    public double runningTimeS() {
        return runningTimeS;
    }

    /** @return distance run, m */
    public double distanceM() {
        return distanceM;
    }

    /** @return mechanical traction energy at the wheel, ∫F·ds, J */
    public double tractionEnergyJ() {
        return tractionEnergyJ;
    }

    /** @return mechanical traction energy at the wheel, kWh */
    public double tractionEnergyKWh() {
        return tractionEnergyJ / 3.6e6;
    }

    /** @return highest speed reached, m/s */
    public double maxSpeedMps() {
        return maxSpeedMps;
    }

    /** @return stops and points of interest in the order they are reached */
    public List<TimedPoint> points() {
        return points;
    }

    /** @return whether the calculation kept the sampled run ({@link RunningTimeCalculator#withTrajectory}) */
    public boolean hasTrajectory() {
        return trajectory.isKept();
    }

    /**
     * @return the sampled run
     * @throws IllegalStateException if the calculator was told not to keep it
     */
    public Trajectory trajectory() {
        if (!trajectory.isKept()) {
            throw new IllegalStateException("the trajectory was not kept: this result comes from a calculator"
                    + " made with withTrajectory(false)");
        }
        return trajectory;
    }
}
