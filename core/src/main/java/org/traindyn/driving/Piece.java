package org.traindyn.driving;

import java.util.Arrays;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.motion.MotionPiece;

/**
 * One piece of a drive: a stretch of time in one driving mode, from one state to the next, and
 * what ended it. The {@link Driver} reuses one object for every piece; read it before the next drive.
 *
 * <p>A piece the driver followed in closed form (with {@link org.traindyn.physics.integration.ClosedFormIntegrator},
 * where the forces have one) says so: it is a chain of {@link MotionPiece}s, one per segment of the tractive-effort
 * table it ran through ({@link #closedFormParts}), so that its state at any time within it is known exactly
 * ({@link #speedAtMps}, {@link #positionAtM}) without cutting it into steps.
 *
 * <p>It serves the engine; model authors use {@code TrainDynamics} or {@code RunningTimeCalculator}.
 */
public final class Piece {

    /** What ended a piece, for the engine. */
    public enum Ending {
        /** The piece ran as long as it was allowed to (one integration step, or the time left). */
        TIME,
        /** The head reached a change of track resistance, of limit, or a given breakpoint. */
        BREAKPOINT,
        /** The train reached the allowed speed, accelerating or braking to it. */
        LIMIT_REACHED,
        /** The train met the braking curve of a lower limit or of the stop point. */
        BRAKING_POINT,
        /** Braking for a lower limit, the head reached its start. */
        TARGET_REACHED,
        /** The train came to rest exactly at the stop point. */
        STOPPED_AT_STOP,
        /** The train came to rest elsewhere (told to, or at the end of an overrun). */
        HALT,
        /** The train stood still for the whole piece. */
        STANDING,
        /**
         * Full traction cannot move the train on, or start it: it stands on a climb, or creeps there slower than
         * {@link Driver#CRAWL_MPS}.
         */
        STALL,
        /** The brakes cannot hold the limit on a fall: the speed would rise above it. */
        LIMIT_NOT_HELD,
        /**
         * Under traction, the speed reached a point of the tractive-effort table, where the effort's
         * slope changes (steps end there so that the integration keeps its order).
         */
        EFFORT_CORNER
    }

    DrivingMode mode;
    Ending ending;
    double durationS;
    double startPositionM;
    double startSpeedMps;
    double endPositionM;
    double endSpeedMps;
    boolean constantAcceleration;
    boolean atBalancingSpeed;
    private MotionPiece[] parts = new MotionPiece[8];
    /** Each part's start, s from the piece's start; its start position, m; its duration, s. */
    private double[] partStartS = new double[8];
    private double[] partStartM = new double[8];
    private double[] partDurationS = new double[8];
    private int partCount;

    void begin(double positionM, double speedMps) {
        startPositionM = positionM;
        startSpeedMps = speedMps;
        constantAcceleration = false;
        atBalancingSpeed = false;
        ending = Ending.TIME;
        clearParts();
    }

    /** Forgets the closed-form parts (a piece driven again another way). */
    void clearParts() {
        Arrays.fill(parts, 0, partCount, null);
        partCount = 0;
    }

    /** Adds a part the piece followed in closed form, after those added before. */
    void addPart(MotionPiece motion, double startS, double startM, double durationS) {
        if (partCount == parts.length) {
            int n = 2 * partCount;
            parts = Arrays.copyOf(parts, n);
            partStartS = Arrays.copyOf(partStartS, n);
            partStartM = Arrays.copyOf(partStartM, n);
            partDurationS = Arrays.copyOf(partDurationS, n);
        }
        parts[partCount] = motion;
        partStartS[partCount] = startS;
        partStartM[partCount] = startM;
        partDurationS[partCount] = durationS;
        partCount++;
    }

    /**
     * How many closed-form parts the piece followed: one per segment of the tractive-effort table under full power,
     * one braking, none where it was integrated or driven at a constant acceleration.
     *
     * @return the number of parts (0: the piece is not in closed form)
     */
    public int closedFormParts() {
        return partCount;
    }

    /**
     * A part of the piece in closed form: the motion from its own start (time 0, distance 0).
     *
     * @param i the part, 0 to {@link #closedFormParts} − 1, in the order followed
     * @return its motion
     */
    public MotionPiece closedFormPart(int i) {
        return parts[checkPart(i)];
    }

    /**
     * When a part begins.
     *
     * @param i the part
     * @return its start, s after the piece's start
     */
    public double closedFormPartStartS(int i) {
        return partStartS[checkPart(i)];
    }

    /**
     * Where a part begins.
     *
     * @param i the part
     * @return head position at its start, m
     */
    public double closedFormPartStartM(int i) {
        return partStartM[checkPart(i)];
    }

    /**
     * How long a part lasts.
     *
     * @param i the part
     * @return its duration, s
     */
    public double closedFormPartDurationS(int i) {
        return partDurationS[checkPart(i)];
    }

    private int checkPart(int i) {
        if (i < 0 || i >= partCount) {
            throw new IndexOutOfBoundsException("part " + i + " of " + partCount);
        }
        return i;
    }

    /** The part in which a time from the piece's start lies (the last if beyond), for a piece with parts. */
    private int partAt(double timeS) {
        int i = partCount - 1;
        while (i > 0 && partStartS[i] > timeS) {
            i--;
        }
        return i;
    }

    /**
     * The speed at a time within the piece, for a piece in closed form ({@link #closedFormParts} &gt; 0) or at a
     * constant acceleration.
     *
     * @param timeS time from the piece's start, s, 0 to {@link #durationS}
     * @return speed, m/s; NaN for a piece that was integrated
     */
    public double speedAtMps(double timeS) {
        if (partCount > 0) {
            int i = partAt(timeS);
            return parts[i].speedAtMps(Math.max(0.0, Math.min(timeS - partStartS[i], partDurationS[i])));
        }
        if (constantAcceleration && durationS > 0.0 && durationS < Double.POSITIVE_INFINITY) {
            return startSpeedMps + (endSpeedMps - startSpeedMps) * (timeS / durationS);
        }
        return constantAcceleration ? startSpeedMps : Double.NaN;
    }

    /**
     * The head position at a time within the piece, as {@link #speedAtMps}.
     *
     * @param timeS time from the piece's start, s, 0 to {@link #durationS}
     * @return head position, m; NaN for a piece that was integrated
     */
    public double positionAtM(double timeS) {
        if (partCount > 0) {
            int i = partAt(timeS);
            return partStartM[i] + parts[i].distanceAtM(Math.max(0.0, Math.min(timeS - partStartS[i],
                    partDurationS[i])));
        }
        if (constantAcceleration && durationS > 0.0 && durationS < Double.POSITIVE_INFINITY) {
            double v = speedAtMps(timeS);
            return startPositionM + 0.5 * (startSpeedMps + v) * timeS;
        }
        return constantAcceleration ? startPositionM + startSpeedMps * timeS : Double.NaN;
    }

    /**
     * The head position and the speed at a time within the piece, each exactly what {@link #positionAtM} and
     * {@link #speedAtMps} give, for the cost of about one.
     *
     * @param timeS time from the piece's start, s, 0 to {@link #durationS}
     * @param speed an array of at least one element: the speed then, m/s, in its first
     * @return head position, m; NaN for a piece that was integrated
     */
    public double positionAtM(double timeS, double[] speed) {
        if (partCount > 0) {
            int i = partAt(timeS);
            return partStartM[i] + parts[i].distanceAtM(Math.max(0.0, Math.min(timeS - partStartS[i],
                    partDurationS[i])), speed);
        }
        speed[0] = speedAtMps(timeS);
        return positionAtM(timeS);
    }

    /**
     * The driving mode held over the piece.
     *
     * @return what the driver did
     */
    public DrivingMode mode() {
        return mode;
    }

    /**
     * What ended the piece.
     *
     * @return the ending
     */
    public Ending ending() {
        return ending;
    }

    /**
     * How long the piece lasted.
     *
     * @return the duration, s (+∞ for a cruise that nothing ends)
     */
    public double durationS() {
        return durationS;
    }

    /**
     * Where the head was when the piece began.
     *
     * @return head position at the start, m
     */
    public double startPositionM() {
        return startPositionM;
    }

    /**
     * The speed the piece began at (a speed put onto a limit or a braking curve at the start is that one).
     *
     * @return speed at the start, m/s
     */
    public double startSpeedMps() {
        return startSpeedMps;
    }

    /**
     * Where the head is when the piece ends.
     *
     * @return head position at the end, m
     */
    public double endPositionM() {
        return endPositionM;
    }

    /**
     * The speed the piece ends at.
     *
     * @return speed at the end, m/s
     */
    public double endSpeedMps() {
        return endSpeedMps;
    }

    /**
     * Whether the speed changed at a constant rate over the piece, so that its states in between follow from its ends
     * without integration.
     *
     * @return true for a cruise, a landing, or braking along a settled curve
     */
    public boolean isConstantAcceleration() {
        return constantAcceleration;
    }

    /**
     * Whether the piece was a creep at the balancing speed.
     *
     * @return true if the train ran at full traction at its balancing speed all along, that speed changing with
     *         the strip's gradient (a creep whose speed settles far faster than the gradient changes): the time
     *         is the integral of 1/v over the distance, not the result of integrating in time
     */
    public boolean isAtBalancingSpeed() {
        return atBalancingSpeed;
    }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "%s %.6f s: %.6f m %.6f m/s -> %.6f m %.6f m/s (%s)", mode,
                durationS, startPositionM, startSpeedMps, endPositionM, endSpeedMps, ending);
    }
}
