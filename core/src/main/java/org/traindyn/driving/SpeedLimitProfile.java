package org.traindyn.driving;

import java.util.Arrays;
import java.util.Locale;

/**
 * The speed a train's head may run at each position of its way: the line's limits capped by the
 * train's own maximum, where a restriction holds until the train's rear has cleared it (the limit at
 * head position s is the lowest limit over [s − L, s]). Piecewise constant; immutable.
 *
 * <p>It serves the engine (the running-time calculation, the dynamics and the routes they read); model authors use
 * {@code TrainDynamics} or {@code RunningTimeCalculator}.
 */
public final class SpeedLimitProfile {

    private final double[] x;
    private final double[] limitMps;

    private SpeedLimitProfile(double[] x, double[] limitMps) {
        this.x = x;
        this.limitMps = limitMps;
    }

    /**
     * The effective limits for a train over consecutive stretches of line, for the engine.
     *
     * @param startsM where each stretch starts, m, increasing
     * @param endsM where each ends, m: {@code endsM[i] == startsM[i + 1]}
     * @param limitsMps the line limit on each, m/s, &gt; 0 (+∞ where the line sets none)
     * @param trainMaxSpeedMps the train's own limit, m/s, &gt; 0
     * @param trainLengthM the train's length, m; the rear must clear a restriction before the head may speed up
     * @return the profile
     * @throws IllegalArgumentException if the stretches are empty, not consecutive or a limit is not positive
     */
    public static SpeedLimitProfile of(double[] startsM, double[] endsM, double[] limitsMps, double trainMaxSpeedMps,
                                       double trainLengthM) {
        int n = startsM.length;
        if (n == 0 || endsM.length != n || limitsMps.length != n) {
            throw new IllegalArgumentException("a speed limit profile needs one or more stretches, each with a start,"
                    + " an end and a limit");
        }
        double[] a = startsM.clone();
        double[] b = endsM.clone();
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            if (!(b[i] > a[i]) || (i > 0 && a[i] != b[i - 1]) || !(limitsMps[i] > 0.0)) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "speed limit stretch %d (%s … %s m, %s m/s) must follow the previous one, be longer than"
                                + " 0 m and have a limit > 0", i, a[i], b[i], limitsMps[i]));
            }
            v[i] = Math.min(limitsMps[i], trainMaxSpeedMps);
        }
        double end = b[n - 1];
        // A restriction's end moves by the train's length; cut the line wherever a stretch starts or
        // a restriction's end plus the length falls, then take the lowest limit under the train.
        double[] cuts = new double[2 * n + 1];
        int k = 0;
        for (int i = 0; i < n; i++) {
            cuts[k++] = a[i];
            if (b[i] + trainLengthM < end) {
                cuts[k++] = b[i] + trainLengthM;
            }
        }
        cuts[k++] = end;
        double[] c = Course.sortedDistinct(cuts, k);
        double[] xs = new double[c.length];
        double[] vs = new double[c.length];
        int m = 0;
        int first = 0;
        for (int j = 0; j + 1 < c.length; j++) {
            double mid = 0.5 * (c[j] + c[j + 1]);
            double tail = mid - trainLengthM;
            while (first < n && b[first] <= tail) {
                first++;
            }
            double lim = trainMaxSpeedMps;
            for (int i = first; i < n && a[i] < mid; i++) {
                lim = Math.min(lim, v[i]);
            }
            if (m == 0 || vs[m - 1] != lim) {
                xs[m] = c[j];
                vs[m] = lim;
                m++;
            }
        }
        xs[m] = end;
        return new SpeedLimitProfile(Arrays.copyOf(xs, m + 1), Arrays.copyOf(vs, m));
    }

    /**
     * The number of intervals of constant limit.
     *
     * @return the count, at least 1
     */
    public int size() {
        return limitMps.length;
    }

    /**
     * Where an interval of constant limit starts.
     *
     * @param i interval index
     * @return where interval i starts, m
     */
    public double startM(int i) {
        return x[i];
    }

    /**
     * Where an interval of constant limit ends (where the next starts).
     *
     * @param i interval index
     * @return where interval i ends, m
     */
    public double endM(int i) {
        return x[i + 1];
    }

    /**
     * The limit the head may run at over an interval.
     *
     * @param i interval index
     * @return the limit over interval i, m/s
     */
    public double limitMps(int i) {
        return limitMps[i];
    }

    /** @return the highest limit anywhere, m/s */
    double maxLimitMps() {
        double max = 0.0;
        for (double v : limitMps) {
            max = Math.max(max, v);
        }
        return max;
    }

    /**
     * The interval holding a position, searching from a hint in either direction.
     *
     * @param positionM position, m
     * @param hint an interval index near the answer
     * @return the interval index (the first before the start, the last at or beyond the end)
     */
    public int indexAt(double positionM, int hint) {
        int i = Math.min(Math.max(0, hint), limitMps.length - 1);
        while (i + 1 < limitMps.length && positionM >= x[i + 1]) {
            i++;
        }
        while (i > 0 && positionM < x[i]) {
            i--;
        }
        return i;
    }
}
