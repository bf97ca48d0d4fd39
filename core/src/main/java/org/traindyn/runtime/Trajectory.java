package org.traindyn.runtime;

import java.util.Arrays;
import org.traindyn.driving.Piece;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.VehicleResistance;
import org.traindyn.physics.motion.MotionPiece;

/**
 * A run sampled at the end of every piece and every integration step, and at every event: time, head position, speed
 * and driving mode, in primitive arrays; the acceleration and the forces at a sample are computed when asked. A piece
 * the driver followed in closed form ({@link Piece#closedFormParts}) is kept as its parts, and sampled when the
 * trajectory is first read: at the end of each part and every step from the piece's start, each sample evaluated on
 * the part's closed form, so that the calculation does not cut the motion into steps and a calculation whose samples
 * nobody reads does not pay for them. Not modified once the calculation has returned it (the samples of the parts are
 * made once, on first reading, by whichever thread reads first).
 */
public final class Trajectory {

    private static final DrivingMode[] MODES = DrivingMode.values();
    /** Flag in a mode byte: the interval runs at a constant acceleration. */
    private static final int CONSTANT = 0x40;
    private static final int BALANCED = 0x20;
    /** A step sample this close to a part's end (a share of the step) is left out: the end is a sample. */
    private static final double STEP_SLACK = 1e-6;

    private final MotionEquation equation;
    private final VehicleResistance vehicleResistance;
    /** False for a calculation whose outputs need no samples: nothing is stored, the work and memory stay bounded. */
    private final boolean kept;
    /** The step at which the parts are sampled, s. */
    private final double stepS;
    private int size;
    private double[] timeS;
    private double[] positionM;
    private double[] speedMps;
    private byte[] mode;
    /** The closed-form parts: the sample whose interval each is in, its motion, start time (s), start (m), length (s). */
    private int parts;
    private int[] partSample;
    private MotionPiece[] partMotion;
    private double[] partStartS;
    private double[] partStartM;
    private double[] partDurationS;
    /** Whether the parts have been sampled into the arrays (then they are the whole trajectory). */
    private volatile boolean sampled;

    /**
     * @param equation forces of the run, to compute accelerations and forces at samples when asked
     * @param expectedSamples room to reserve for the samples at the ends of pieces and steps
     * @param expectedParts room to reserve for closed-form parts
     * @param stepS the step at which closed-form parts are sampled, s
     * @param kept whether samples are stored at all
     */
    Trajectory(MotionEquation equation, int expectedSamples, int expectedParts, double stepS, boolean kept) {
        this.equation = equation;
        this.vehicleResistance = equation.train().vehicleResistance();
        this.kept = kept;
        this.stepS = stepS;
        int n = kept ? Math.max(16, expectedSamples) : 0;
        timeS = new double[n];
        positionM = new double[n];
        speedMps = new double[n];
        mode = new byte[n];
        int m = kept ? expectedParts : 0;
        partSample = new int[m];
        partMotion = new MotionPiece[m];
        partStartS = new double[m];
        partStartM = new double[m];
        partDurationS = new double[m];
        sampled = !kept;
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
            grow(Math.max(16, size * 2));
        }
        timeS[size] = t;
        positionM[size] = s;
        speedMps[size] = v;
        mode[size] = (byte) m.ordinal();
        size++;
    }

    /**
     * The closed-form parts of a piece that begins at the last sample: sampled when the trajectory is read.
     *
     * @param p the piece, read before the next drive
     * @param startS when it began, s
     */
    void addParts(Piece p, double startS) {
        int n = p.closedFormParts();
        if (!kept || n == 0) {
            return;
        }
        if (parts + n > partMotion.length) {
            int cap = Math.max(64, Math.max(parts + n, 2 * partMotion.length));
            partSample = Arrays.copyOf(partSample, cap);
            partMotion = Arrays.copyOf(partMotion, cap);
            partStartS = Arrays.copyOf(partStartS, cap);
            partStartM = Arrays.copyOf(partStartM, cap);
            partDurationS = Arrays.copyOf(partDurationS, cap);
        }
        for (int i = 0; i < n; i++) {
            partSample[parts] = size - 1;
            partMotion[parts] = p.closedFormPart(i);
            partStartS[parts] = startS + p.closedFormPartStartS(i);
            partStartM[parts] = p.closedFormPartStartM(i);
            partDurationS[parts] = p.closedFormPartDurationS(i);
            parts++;
        }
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

    private void grow(int n) {
        timeS = Arrays.copyOf(timeS, n);
        positionM = Arrays.copyOf(positionM, n);
        speedMps = Arrays.copyOf(speedMps, n);
        mode = Arrays.copyOf(mode, n);
    }

    /** Samples the closed-form parts into the arrays, once, before the first reading. */
    private void sample() {
        if (!sampled) {
            synchronized (this) {
                if (!sampled) {
                    sampleParts();
                    sampled = true;
                }
            }
        }
    }

    private void sampleParts() {
        if (parts == 0) {
            return;
        }
        int extra = 0;
        for (int j = 0; j < parts; j++) {
            extra += 2 + (int) Math.min(1 << 24, Math.ceil(partDurationS[j] / stepS));
        }
        double[] t = new double[size + extra];
        double[] s = new double[t.length];
        double[] v = new double[t.length];
        byte[] m = new byte[t.length];
        int out = 0;
        int j = 0;
        for (int k = 0; k < size; k++) {
            t[out] = timeS[k];
            s[out] = positionM[k];
            v[out] = speedMps[k];
            m[out] = mode[k];
            out++;
            if (j >= parts || partSample[j] != k || k + 1 >= size) {
                continue;
            }
            // The interval from sample k to k + 1 followed these parts: a sample at each part's end (where the next
            // part begins, its state as the driver had it) and, where the speed changes other than at a constant
            // rate, every step from the piece's start, each between its part's end speeds (a part is one law on one
            // band of speeds: monotone).
            double start = timeS[k];
            double end = timeS[k + 1];
            boolean steps = (mode[k] & CONSTANT) == 0;
            int step = 1;
            for (; j < parts && partSample[j] == k; j++) {
                boolean last = j + 1 == parts || partSample[j + 1] != k;
                double partEnd = partStartS[j] + partDurationS[j];
                double fromMps = partMotion[j].initialSpeedMps();
                double toMps = last ? speedMps[k + 1] : partMotion[j + 1].initialSpeedMps();
                double toM = last ? positionM[k + 1] : partStartM[j + 1];
                if (steps) {
                    for (double at = start + step * stepS; at < partEnd - STEP_SLACK * stepS; at = start + ++step * stepS) {
                        out = put(t, s, v, m, out, at, j, mode[k], Math.min(fromMps, toMps), Math.max(fromMps, toMps),
                                toM);
                    }
                    while (start + step * stepS <= partEnd + STEP_SLACK * stepS) {
                        step++;
                    }
                }
                if (!last && partEnd < end - STEP_SLACK * stepS) {
                    t[out] = partEnd;
                    s[out] = Math.min(positionM[k + 1], Math.max(s[out - 1], toM));
                    v[out] = toMps;
                    m[out] = mode[k];
                    out++;
                }
            }
        }
        timeS = Arrays.copyOf(t, out);
        positionM = Arrays.copyOf(s, out);
        speedMps = Arrays.copyOf(v, out);
        mode = Arrays.copyOf(m, out);
        size = out;
        partMotion = new MotionPiece[0];
        parts = 0;
    }

    /** A sample within part j at a time, between the part's end speeds, never behind the sample before it. */
    private int put(double[] t, double[] s, double[] v, byte[] m, int out, double atS, int j, byte modeByte,
                    double lowMps, double highMps, double endM) {
        double dt = Math.max(0.0, Math.min(atS - partStartS[j], partDurationS[j]));
        MotionPiece motion = partMotion[j];
        t[out] = atS;
        s[out] = Math.min(endM, Math.max(s[out - 1], partStartM[j] + motion.distanceAtM(dt)));
        v[out] = Math.min(highMps, Math.max(lowMps, motion.speedAtMps(dt)));
        m[out] = modeByte;
        return out + 1;
    }

    /** @return the number of samples */
    public int size() {
        sample();
        return size;
    }

    /**
     * @param i sample index
     * @return time since departure, s
     */
    public double timeS(int i) {
        sample();
        return timeS[i];
    }

    /**
     * @param i sample index
     * @return head position, m
     */
    public double positionM(int i) {
        sample();
        return positionM[i];
    }

    /**
     * @param i sample index
     * @return speed, m/s
     */
    public double speedMps(int i) {
        sample();
        return speedMps[i];
    }

    /**
     * @param i sample index
     * @return driving mode from this sample on
     */
    public DrivingMode mode(int i) {
        sample();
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
        sample();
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
        sample();
        return (mode[i] & BALANCED) != 0;
    }

    /**
     * @param i sample index
     * @return acceleration from the sample on, m/s²: the forces' in the sample's mode, or the constant rate of
     *         an interval of {@link #isConstantAcceleration constant acceleration}
     */
    public double accelerationMps2(int i) {
        sample();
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
        sample();
        return equation.tractionN(mode(i), positionM[i], speedMps[i]);
    }

    /**
     * @param i sample index
     * @return vehicle resistance, N
     */
    public double vehicleResistanceN(int i) {
        sample();
        return vehicleResistance.forceN(speedMps[i]);
    }

    /**
     * @param i sample index
     * @return track resistance (gradient, curve, tunnel), N
     */
    public double trackResistanceN(int i) {
        sample();
        return equation.resistanceN(positionM[i], speedMps[i]) - vehicleResistanceN(i);
    }

    /**
     * @param i sample index
     * @return braking force, N
     */
    public double brakingN(int i) {
        sample();
        return equation.brakingN(mode(i), positionM[i], speedMps[i]);
    }
}
