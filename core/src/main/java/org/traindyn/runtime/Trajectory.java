package org.traindyn.runtime;

import java.util.Arrays;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.VehicleResistance;

/**
 * A run sampled at the end of every integration step and at every event: time, head position,
 * speed and driving mode, in primitive arrays; the acceleration and the forces at a sample are
 * computed when asked. Not modified once the calculation has returned it.
 */
public final class Trajectory {

    private static final DrivingMode[] MODES = DrivingMode.values();

    private final MotionEquation equation;
    private final VehicleResistance vehicleResistance;
    private int size;
    private double[] timeS;
    private double[] positionM;
    private double[] speedMps;
    private byte[] mode;

    /**
     * @param equation forces of the run, to compute accelerations and forces at samples when asked
     * @param expectedSamples room to reserve
     */
    Trajectory(MotionEquation equation, int expectedSamples) {
        this.equation = equation;
        this.vehicleResistance = equation.train().vehicleResistance();
        int n = Math.max(16, expectedSamples);
        timeS = new double[n];
        positionM = new double[n];
        speedMps = new double[n];
        mode = new byte[n];
    }

    void add(double t, double s, double v, DrivingMode m) {
        if (size == timeS.length) {
            grow();
        }
        timeS[size] = t;
        positionM[size] = s;
        speedMps[size] = v;
        mode[size] = (byte) m.ordinal();
        size++;
    }

    /** The mode of the interval that starts at the last sample, once the next step has chosen it. */
    void relabelLast(DrivingMode m) {
        mode[size - 1] = (byte) m.ordinal();
    }

    private void grow() {
        int n = size * 2;
        timeS = Arrays.copyOf(timeS, n);
        positionM = Arrays.copyOf(positionM, n);
        speedMps = Arrays.copyOf(speedMps, n);
        mode = Arrays.copyOf(mode, n);
    }

    /** @return the number of samples */
    public int size() {
        return size;
    }

    /**
     * @param i sample index
     * @return time since departure, s
     */
    public double timeS(int i) {
        return timeS[i];
    }

    /**
     * @param i sample index
     * @return head position, m
     */
    public double positionM(int i) {
        return positionM[i];
    }

    /**
     * @param i sample index
     * @return speed, m/s
     */
    public double speedMps(int i) {
        return speedMps[i];
    }

    /**
     * @param i sample index
     * @return driving mode from this sample on
     */
    public DrivingMode mode(int i) {
        return MODES[mode[i]];
    }

    /**
     * @param i sample index
     * @return acceleration in the sample's mode, m/s²
     */
    public double accelerationMps2(int i) {
        return equation.acceleration(mode(i), positionM[i], speedMps[i]);
    }

    /**
     * @param i sample index
     * @return tractive effort used, N
     */
    public double tractionN(int i) {
        return equation.tractionN(mode(i), positionM[i], speedMps[i]);
    }

    /**
     * @param i sample index
     * @return vehicle resistance, N
     */
    public double vehicleResistanceN(int i) {
        return vehicleResistance.forceN(speedMps[i]);
    }

    /**
     * @param i sample index
     * @return track resistance (gradient, curve, tunnel), N
     */
    public double trackResistanceN(int i) {
        return equation.resistanceN(positionM[i], speedMps[i]) - vehicleResistanceN(i);
    }

    /**
     * @param i sample index
     * @return braking force, N
     */
    public double brakingN(int i) {
        return equation.brakingN(mode(i), positionM[i], speedMps[i]);
    }
}
