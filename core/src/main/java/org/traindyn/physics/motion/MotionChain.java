package org.traindyn.physics.motion;

import java.util.Arrays;

/**
 * A train's motion as a chain of {@link MotionPiece}s run one after the other (full power through the segments of
 * the tractive-effort table and the stretches of track it crosses): its distance, speed and acceleration at any time
 * and the time at any distance, each from the part it falls in. Times and distances count from the chain's start;
 * after its end the chain holds its end speed. Immutable.
 */
public final class MotionChain {

    private final MotionPiece[] parts;
    /** Each part's start, s and m from the chain's start, and its duration, s. */
    private final double[] startS;
    private final double[] startM;
    private final double[] durationS;
    private final double endS;
    private final double endM;
    private final double endSpeedMps;

    private MotionChain(MotionPiece[] parts, double[] startS, double[] startM, double[] durationS, double endM,
                        double endSpeedMps) {
        this.parts = parts;
        this.startS = startS;
        this.startM = startM;
        this.durationS = durationS;
        int last = parts.length - 1;
        this.endS = startS[last] + durationS[last];
        this.endM = endM;
        this.endSpeedMps = endSpeedMps;
    }

    /**
     * A chain of parts given as a drive found them.
     *
     * @param parts the parts, each from its own start (time 0, distance 0), in the order run
     * @param partStartS when each begins, s (any origin: the first part's start is the chain's)
     * @param partStartM where each begins, m (any origin, as the times)
     * @param partDurationS how long each lasts, s, not negative
     * @param count how many of the arrays' elements are parts, &gt; 0
     * @return the chain (the arrays are copied), ending where and at the speed its last part's closed form says
     * @throws IllegalArgumentException if there is no part, or a part's start or duration is not a number
     */
    public static MotionChain of(MotionPiece[] parts, double[] partStartS, double[] partStartM,
                                 double[] partDurationS, int count) {
        return of(parts, partStartS, partStartM, partDurationS, count, Double.NaN, Double.NaN);
    }

    /**
     * A chain of parts given as a drive found them, with its end as the drive found it (at a breakpoint, the
     * breakpoint itself rather than the last part's closed form there, which agrees to rounding).
     *
     * @param parts the parts, each from its own start (time 0, distance 0), in the order run
     * @param partStartS when each begins, s (any origin: the first part's start is the chain's)
     * @param partStartM where each begins, m (any origin, as the times)
     * @param partDurationS how long each lasts, s, not negative
     * @param count how many of the arrays' elements are parts, &gt; 0
     * @param endM where the chain ends, m in the origin of {@code partStartM}; NaN for the last part's own
     * @param endSpeedMps the speed at its end, m/s; NaN for the last part's own
     * @return the chain (the arrays are copied)
     * @throws IllegalArgumentException if there is no part, or a part's start or duration is not a number
     */
    public static MotionChain of(MotionPiece[] parts, double[] partStartS, double[] partStartM,
                                 double[] partDurationS, int count, double endM, double endSpeedMps) {
        if (count < 1) {
            throw new IllegalArgumentException("a chain needs a part, was given " + count);
        }
        double[] s = new double[count];
        double[] m = new double[count];
        double[] d = new double[count];
        for (int i = 0; i < count; i++) {
            s[i] = partStartS[i] - partStartS[0];
            m[i] = partStartM[i] - partStartM[0];
            d[i] = partDurationS[i];
            if (!(d[i] >= 0.0) || Double.isNaN(s[i]) || Double.isNaN(m[i]) || parts[i] == null) {
                throw new IllegalArgumentException("part " + i + ": start " + s[i] + " s, " + m[i] + " m, duration "
                        + d[i] + " s");
            }
        }
        int last = count - 1;
        double end = Double.isNaN(endM) ? m[last] + parts[last].distanceAtM(d[last]) : endM - partStartM[0];
        double speed = Double.isNaN(endSpeedMps) ? parts[last].speedAtMps(d[last]) : endSpeedMps;
        return new MotionChain(Arrays.copyOf(parts, count), s, m, d, end, speed);
    }

    /** @return how many parts the chain has */
    public int parts() {
        return parts.length;
    }

    /** @return the speed at the start, m/s */
    public double initialSpeedMps() {
        return parts[0].initialSpeedMps();
    }

    /** @return how long the chain runs, s */
    public double durationS() {
        return endS;
    }

    /** @return how far it runs, m */
    public double lengthM() {
        return endM;
    }

    /** @return the speed at its end, m/s */
    public double endSpeedMps() {
        return endSpeedMps;
    }

    /**
     * @param timeS time from the start, s, not negative
     * @return the distance run by then, m (at the end speed after the end)
     */
    public double distanceAtM(double timeS) {
        if (timeS >= endS) {
            return endM + endSpeedMps * (timeS - endS);
        }
        int i = partAtTime(timeS);
        return startM[i] + parts[i].distanceAtM(Math.min(durationS[i], Math.max(0.0, timeS - startS[i])));
    }

    /**
     * The distance run by a time and the speed then, as {@link #distanceAtM(double)} and {@link #speedAtMps(double)}
     * give them, for the cost of about one.
     *
     * @param timeS time from the start, s, not negative
     * @param speed an array of at least one element: the speed then, m/s, in its first
     * @return the distance run by then, m
     */
    public double distanceAtM(double timeS, double[] speed) {
        if (timeS >= endS) {
            speed[0] = endSpeedMps;
            return endM + endSpeedMps * (timeS - endS);
        }
        int i = partAtTime(timeS);
        return startM[i] + parts[i].distanceAtM(Math.min(durationS[i], Math.max(0.0, timeS - startS[i])), speed);
    }

    /**
     * @param timeS time from the start, s, not negative
     * @return the speed then, m/s (the end speed after the end)
     */
    public double speedAtMps(double timeS) {
        if (timeS >= endS) {
            return endSpeedMps;
        }
        int i = partAtTime(timeS);
        return parts[i].speedAtMps(Math.min(durationS[i], Math.max(0.0, timeS - startS[i])));
    }

    /**
     * @param timeS time from the start, s, not negative
     * @return the acceleration then, m/s² (0 after the end)
     */
    public double accelerationAtMps2(double timeS) {
        if (timeS >= endS) {
            return 0.0;
        }
        int i = partAtTime(timeS);
        return parts[i].accelerationAtMps2(Math.min(durationS[i], Math.max(0.0, timeS - startS[i])));
    }

    /**
     * @param distanceM distance from the start, m, not negative
     * @return when the chain has run that far, s from its start (+∞ if never: it stands at its end)
     */
    public double timeToDistanceS(double distanceM) {
        return timeToDistanceS(distanceM, new double[2]);
    }

    /**
     * As {@link #timeToDistanceS(double)}, with the caller's scratch for the part's iteration (no allocation).
     *
     * @param distanceM distance from the start, m, not negative
     * @param scratch an array of at least two elements, overwritten
     * @return when the chain has run that far, s from its start (+∞ if never)
     */
    public double timeToDistanceS(double distanceM, double[] scratch) {
        if (distanceM >= endM) {
            return endSpeedMps > 0.0 ? endS + (distanceM - endM) / endSpeedMps
                    : distanceM == endM ? endS : Double.POSITIVE_INFINITY;
        }
        int i = parts.length - 1;
        while (i > 0 && startM[i] > distanceM) {
            i--;
        }
        return startS[i] + Math.min(durationS[i],
                parts[i].timeToDistanceS(Math.max(0.0, distanceM - startM[i]), scratch));
    }

    /**
     * Whether the chain's speed never falls between two times: each part's acceleration keeps one sign or crosses
     * zero once along it (its law depends on the speed alone, which runs one way), so the parts met are read at the
     * ends of their stretch.
     *
     * @param fromS time from the start, s, not negative
     * @param toS a later time from the start, s
     * @return true if the acceleration is at least zero throughout (0 after the end)
     */
    public boolean speedsUpOrHoldsBetween(double fromS, double toS) {
        double to = Math.min(toS, endS);
        for (int i = partAtTime(Math.min(fromS, endS)); i < parts.length && startS[i] < to; i++) {
            double a = Math.max(0.0, fromS - startS[i]);
            double b = Math.min(durationS[i], to - startS[i]);
            if (parts[i].accelerationAtMps2(a) < 0.0 || parts[i].accelerationAtMps2(Math.max(a, b)) < 0.0) {
                return false;
            }
        }
        return true;
    }

    /** The part a time falls in: the last that starts no later (a chain has few parts; walked from the end). */
    private int partAtTime(double timeS) {
        int i = parts.length - 1;
        while (i > 0 && startS[i] > timeS) {
            i--;
        }
        return i;
    }
}
