package org.traindyn.runtime;

import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;

/**
 * The speed a train's head may run at each position of a route: the sections' limits capped by the
 * train's own maximum, where a restriction holds until the train's rear has cleared it (the limit at
 * head position s is the lowest limit over [s − L, s]). Piecewise constant; immutable.
 */
public final class SpeedLimitProfile {

    private final double[] x;
    private final double[] limitMps;

    private SpeedLimitProfile(double[] x, double[] limitMps) {
        this.x = x;
        this.limitMps = limitMps;
    }

    /**
     * The effective limits for a train on a route.
     *
     * @param route the route
     * @param trainMaxSpeedMps the train's own limit, m/s
     * @param trainLengthM the train's length, m; the rear must clear a restriction before the head may speed up
     * @return the profile
     */
    public static SpeedLimitProfile of(Route route, double trainMaxSpeedMps, double trainLengthM) {
        List<Route.Section> sections = route.sections();
        int n = sections.size();
        double[] a = new double[n];
        double[] b = new double[n];
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            Route.Section s = sections.get(i);
            a[i] = s.startM();
            b[i] = s.endM();
            v[i] = Math.min(s.speedLimit().toMps(), trainMaxSpeedMps);
        }
        double start = a[0];
        double end = b[n - 1];
        TreeSet<Double> cuts = new TreeSet<>();
        cuts.add(start);
        cuts.add(end);
        for (int i = 0; i < n; i++) {
            cuts.add(a[i]);
            if (b[i] + trainLengthM < end) {
                cuts.add(b[i] + trainLengthM);
            }
        }
        List<Double> xs = new ArrayList<>();
        List<Double> vs = new ArrayList<>();
        Double[] c = cuts.toArray(new Double[0]);
        int first = 0;
        for (int k = 0; k + 1 < c.length; k++) {
            double mid = 0.5 * (c[k] + c[k + 1]);
            double tail = mid - trainLengthM;
            while (first < n && b[first] <= tail) {
                first++;
            }
            double lim = Double.POSITIVE_INFINITY;
            for (int i = first; i < n && a[i] < mid; i++) {
                lim = Math.min(lim, v[i]);
            }
            if (vs.isEmpty() || vs.get(vs.size() - 1) != lim) {
                xs.add(c[k]);
                vs.add(lim);
            }
        }
        xs.add(end);
        double[] xa = new double[xs.size()];
        double[] va = new double[vs.size()];
        for (int i = 0; i < xa.length; i++) {
            xa[i] = xs.get(i);
        }
        for (int i = 0; i < va.length; i++) {
            va[i] = vs.get(i);
        }
        return new SpeedLimitProfile(xa, va);
    }

    /** @return the number of intervals of constant limit */
    public int size() {
        return limitMps.length;
    }

    /**
     * @param i interval index
     * @return where interval i starts, m
     */
    public double startM(int i) {
        return x[i];
    }

    /**
     * @param i interval index
     * @return where interval i ends, m
     */
    public double endM(int i) {
        return x[i + 1];
    }

    /**
     * @param i interval index
     * @return the limit over interval i, m/s
     */
    public double limitMps(int i) {
        return limitMps[i];
    }

    /**
     * The interval holding a position, searching forward from a hint.
     *
     * @param positionM position, m
     * @param hint an interval index at or before the answer
     * @return the interval index (the last one at or beyond the end)
     */
    public int indexAt(double positionM, int hint) {
        int i = Math.max(0, hint);
        while (i + 1 < limitMps.length && positionM >= x[i + 1]) {
            i++;
        }
        return i;
    }
}
