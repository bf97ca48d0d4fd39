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
    /** Flag in a mode byte: the interval runs at a constant acceleration. */
    private static final int CONSTANT = 0x40;
    private static final int BALANCED = 0x20;

    private final MotionEquation equation;
    private final VehicleResistance vehicleResistance;
    /** False for a calculation whose outputs need no samples: nothing is stored, the work and memory stay bounded. */
    private final boolean kept;
    private int size;
    private double[] timeS;
    private double[] positionM;
    private double[] speedMps;
    private byte[] mode;

    /**
     * @param equation forces of the run, to compute accelerations and forces at samples when asked
     * @param expectedSamples room to reserve
     * @param kept whether samples are stored at all
     */
    Trajectory(MotionEquation equation, int expectedSamples, boolean kept) {
        this.equation = equation;
        this.vehicleResistance = equation.train().vehicleResistance();
        this.kept = kept;
        int n = kept ? Math.max(16, expectedSamples) : 0;
        timeS = new double[n];
        positionM = new double[n];
        speedMps = new double[n];
        mode = new byte[n];
    }

    /** @return whether the samples were kept (see {@link RunningTimeCalculator#withTrajectory}) */
    boolean isKept() {
        return kept;
    }

    void add(double t, double s, double v, DrivingMode m) {
        if (!kept) {
            return;
        }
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
        if (kept) {
            mode[size - 1] = (byte) m.ordinal();
        }
    }

    /**
     * The mode of the interval that starts at the last sample, whether the speed changes at a constant
     * rate over it (a cruise, a crawl at the balancing speed, the last piece to a stop), and whether the train
     * follows its balancing speed under the strip over it (see {@link #isAtBalancingSpeed}).
     */
    void relabelLast(DrivingMode m, boolean constantAcceleration, boolean atBalancingSpeed) {
        if (kept) {
            mode[size - 1] = (byte) (m.ordinal() | (constantAcceleration ? CONSTANT : 0)
                    | (atBalancingSpeed ? BALANCED : 0));
        }
    }

    private void grow() {
        int n = Math.max(16, size * 2);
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
        return MODES[mode[i] & ~(CONSTANT | BALANCED)];
    }

    /**
     * Whether the speed changes at a constant rate from this sample to the next: a cruise, a crawl at full
     * traction at the balancing speed, or the last piece to a stop (at the constant deceleration that stands
     * the train exactly there). Such an interval's distance is exactly its mean speed times its time.
     *
     * @param i sample index
     * @return true for an interval of constant acceleration
     */
    public boolean isConstantAcceleration(int i) {
        return (mode[i] & CONSTANT) != 0;
    }

    /**
     * Whether the train runs at full traction at its balancing speed from this sample to the next, that speed
     * following the strip's gradient (a creep whose speed settles far faster than the gradient changes): the
     * interval's time is the integral of 1/v over its distance.
     *
     * @param i sample index
     * @return true for such an interval
     */
    public boolean isAtBalancingSpeed(int i) {
        return (mode[i] & BALANCED) != 0;
    }

    /**
     * @param i sample index
     * @return acceleration from the sample on, m/s²: the forces' in the sample's mode, or the constant rate of
     *         an interval of {@link #isConstantAcceleration constant acceleration}
     */
    public double accelerationMps2(int i) {
        if (isConstantAcceleration(i) && i + 1 < size && timeS[i + 1] > timeS[i]) {
            return (speedMps[i + 1] - speedMps[i]) / (timeS[i + 1] - timeS[i]);
        }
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
