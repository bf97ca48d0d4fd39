package org.traindyn.physics;

import java.util.Arrays;

/**
 * A tractive-effort characteristic given as a table of (speed, force) points, interpolated linearly
 * between points and clamped to the first and last force outside the table.
 *
 * <p>Lookups are O(1) for tables on a uniform speed grid (the usual 1 km/h tables) and a binary
 * search otherwise; they never scan from the start and never allocate.
 */
public final class TabulatedTractiveEffort implements TractiveEffort {

    private final double[] speedsMps;
    private final double[] forcesN;
    private final double uniformStepMps;

    private TabulatedTractiveEffort(double[] speedsMps, double[] forcesN) {
        this.speedsMps = speedsMps;
        this.forcesN = forcesN;
        this.uniformStepMps = uniformStep(speedsMps);
    }

    /**
     * A table in SI units.
     *
     * @param speedsMps speeds, m/s, strictly increasing, not negative
     * @param forcesN tractive efforts, N, not negative, one per speed
     * @return the characteristic
     * @throws IllegalArgumentException naming the offending field and value
     */
    public static TabulatedTractiveEffort ofMpsNewtons(double[] speedsMps, double[] forcesN) {
        if (speedsMps == null || forcesN == null || speedsMps.length == 0) {
            throw new IllegalArgumentException("tractiveEffort table must have at least one point");
        }
        if (speedsMps.length != forcesN.length) {
            throw new IllegalArgumentException("tractiveEffort table has " + speedsMps.length
                    + " speeds but " + forcesN.length + " forces");
        }
        double[] v = speedsMps.clone();
        double[] f = forcesN.clone();
        for (int i = 0; i < v.length; i++) {
            Checks.notNegative("tractiveEffort[" + i + "].speed (m/s)", v[i]);
            Checks.notNegative("tractiveEffort[" + i + "].force (N)", f[i]);
            if (i > 0 && !(v[i] > v[i - 1])) {
                throw new IllegalArgumentException("tractiveEffort table speeds must increase strictly: point " + i
                        + " has speed " + v[i] + " m/s after " + v[i - 1] + " m/s");
            }
        }
        return new TabulatedTractiveEffort(v, f);
    }

    /**
     * A table in the units of most published characteristics.
     *
     * @param speedsKmh speeds, km/h, strictly increasing, not negative
     * @param forcesKn tractive efforts, kN, not negative
     * @return the characteristic
     */
    public static TabulatedTractiveEffort ofKmhKilonewtons(double[] speedsKmh, double[] forcesKn) {
        return ofMpsNewtons(scale(speedsKmh, 1.0 / PhysicalConstants.KMH_PER_MPS), scale(forcesKn, 1000.0));
    }

    /**
     * A table with speeds in km/h and forces in N (railtoolkit's layout).
     *
     * @param speedsKmh speeds, km/h, strictly increasing, not negative
     * @param forcesN tractive efforts, N, not negative
     * @return the characteristic
     */
    public static TabulatedTractiveEffort ofKmhNewtons(double[] speedsKmh, double[] forcesN) {
        return ofMpsNewtons(scale(speedsKmh, 1.0 / PhysicalConstants.KMH_PER_MPS), forcesN);
    }

    private static double[] scale(double[] values, double factor) {
        if (values == null) {
            return null;
        }
        double[] out = new double[values.length];
        for (int i = 0; i < values.length; i++) {
            out[i] = values[i] * factor;
        }
        return out;
    }

    private static double uniformStep(double[] v) {
        if (v.length < 3) {
            return v.length == 2 ? v[1] - v[0] : 0.0;
        }
        double step = (v[v.length - 1] - v[0]) / (v.length - 1);
        for (int i = 1; i < v.length; i++) {
            if (Math.abs(v[i] - (v[0] + i * step)) > 1e-9 * Math.max(1.0, v[i])) {
                return 0.0;
            }
        }
        return step;
    }

    @Override
    public double maxForceN(double speedMps) {
        if (Double.isNaN(speedMps)) {
            throw new IllegalArgumentException("speed must be a number of m/s, was NaN");
        }
        int last = speedsMps.length - 1;
        if (speedMps <= speedsMps[0]) {
            return forcesN[0];
        }
        if (speedMps >= speedsMps[last]) {
            return forcesN[last];
        }
        int i = segmentIndex(speedMps);
        double w = (speedMps - speedsMps[i]) / (speedsMps[i + 1] - speedsMps[i]);
        return forcesN[i] + w * (forcesN[i + 1] - forcesN[i]);
    }

    private int segmentIndex(double speedMps) {
        int last = speedsMps.length - 1;
        if (uniformStepMps > 0.0) {
            int i = (int) ((speedMps - speedsMps[0]) / uniformStepMps);
            // Rounding can put a speed just past a grid point into the neighbour segment.
            if (i >= last) {
                i = last - 1;
            }
            if (speedMps < speedsMps[i]) {
                i--;
            } else if (speedMps >= speedsMps[i + 1] && i + 1 < last) {
                i++;
            }
            return i;
        }
        int k = Arrays.binarySearch(speedsMps, speedMps);
        return k >= 0 ? Math.min(k, last - 1) : -k - 2;
    }

    /**
     * @param speedMps a speed, m/s
     * @return the highest speed of the table below it, m/s (−∞ if none)
     */
    public double tableSpeedBelowMps(double speedMps) {
        int i = Arrays.binarySearch(speedsMps, speedMps);
        i = i >= 0 ? i - 1 : -i - 2;
        return i >= 0 ? speedsMps[i] : Double.NEGATIVE_INFINITY;
    }

    /**
     * @param speedMps a speed, m/s
     * @return the lowest speed of the table above it, m/s (+∞ if none)
     */
    public double tableSpeedAboveMps(double speedMps) {
        int i = Arrays.binarySearch(speedsMps, speedMps);
        i = i >= 0 ? i + 1 : -i - 1;
        return i < speedsMps.length ? speedsMps[i] : Double.POSITIVE_INFINITY;
    }

    /** @return the table's speeds, m/s (a copy) */
    public double[] speedsMps() {
        return speedsMps.clone();
    }

    /** @return the table's forces, N (a copy) */
    public double[] forcesN() {
        return forcesN.clone();
    }
}
