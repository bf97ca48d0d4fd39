package org.traindyn;

import java.util.Arrays;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.TrackResistance;

/**
 * The track resistance around one train for one calculation period, in coordinates relative to
 * the head at the start of the period: a few stretches (one per track) refilled in place at every
 * calculation, so that moving thousands of trains allocates nothing.
 */
final class WindowTrack implements TrackResistance {

    private double[] start = new double[2];
    private double[] end = new double[2];
    private double[] gradient = new double[2];
    private double[] curve = new double[2];
    private double[] tunnel = new double[2];
    private int count;
    /** Sorted places where the resistance changes, built on first use after a refill (-1: not yet). */
    private double[] breakpoints = new double[4];
    private int breakpointCount = -1;
    private int breakpointCursor;
    private MassModel massModel = MassModel.POINT_MASS;
    private double lengthM = 1.0;
    /** Positions at or beyond this read the value just before it (see the runtime's one-sided track). */
    private double limitM = Double.POSITIVE_INFINITY;

    void reset(MassModel model, double trainLengthM) {
        count = 0;
        breakpointCount = -1;
        massModel = model;
        lengthM = trainLengthM;
        limitM = Double.POSITIVE_INFINITY;
    }

    void add(double fromM, double toM, double gradientPermille, double curvePermille, double tunnelPermille) {
        breakpointCount = -1;
        if (count == start.length) {
            int n = count * 2;
            start = Arrays.copyOf(start, n);
            end = Arrays.copyOf(end, n);
            gradient = Arrays.copyOf(gradient, n);
            curve = Arrays.copyOf(curve, n);
            tunnel = Arrays.copyOf(tunnel, n);
        }
        start[count] = fromM;
        end[count] = toM;
        gradient[count] = gradientPermille;
        curve[count] = curvePermille;
        tunnel[count] = tunnelPermille;
        count++;
    }

    /** @return the first place after a position where the resistance changes (a stretch boundary, or for the strip where the rear passes one), m, or +∞ */
    double nextBreakpointAfter(double positionM) {
        if (breakpointCount < 0) {
            sortBreakpoints();
        }
        // Positions only grow within one plan, so the answer is at or after the last one.
        int i = breakpointCursor;
        while (i > 0 && breakpoints[i - 1] > positionM + 1e-9) {
            i--;
        }
        while (i < breakpointCount && breakpoints[i] <= positionM + 1e-9) {
            i++;
        }
        breakpointCursor = i;
        return i < breakpointCount ? breakpoints[i] : Double.POSITIVE_INFINITY;
    }

    private void sortBreakpoints() {
        int n = massModel == MassModel.POINT_MASS ? 2 * count : 4 * count;
        if (breakpoints.length < n) {
            breakpoints = new double[n];
        }
        int k = 0;
        for (int i = 0; i < count; i++) {
            breakpoints[k++] = start[i];
            breakpoints[k++] = end[i];
            if (massModel != MassModel.POINT_MASS) {
                breakpoints[k++] = start[i] + lengthM;
                breakpoints[k++] = end[i] + lengthM;
            }
        }
        Arrays.sort(breakpoints, 0, k);
        breakpointCount = k;
        breakpointCursor = 0;
    }

    void limitTo(double breakpointM) {
        limitM = Double.isInfinite(breakpointM) ? breakpointM
                : breakpointM - 1e-9 * Math.max(1.0, Math.abs(breakpointM));
    }

    private int find(double x) {
        for (int i = 0; i < count; i++) {
            if (x >= start[i] && x < end[i]) {
                return i;
            }
        }
        return -1;
    }

    private double pointValue(double x) {
        int i = find(x);
        return i < 0 ? 0.0 : gradient[i] + curve[i] + tunnel[i];
    }

    /** Integral of the total specific resistance from −∞ to x, N/kN·m. */
    private double integral(double x) {
        double sum = 0.0;
        for (int i = 0; i < count && start[i] < x; i++) {
            sum += (gradient[i] + curve[i] + tunnel[i]) * (Math.min(x, end[i]) - start[i]);
        }
        return sum;
    }

    @Override
    public double specificResistance(double headPositionM) {
        double x = Math.min(headPositionM, limitM);
        if (massModel == MassModel.POINT_MASS) {
            return pointValue(x);
        }
        return (integral(x) - integral(x - lengthM)) / lengthM;
    }

    @Override
    public void components(double headPositionM, double[] permille) {
        double x = Math.min(headPositionM, limitM);
        if (massModel == MassModel.POINT_MASS) {
            int i = find(x);
            permille[0] = i < 0 ? 0.0 : gradient[i];
            permille[1] = i < 0 ? 0.0 : curve[i];
            permille[2] = i < 0 ? 0.0 : tunnel[i];
            return;
        }
        double g = 0.0;
        double c = 0.0;
        double t = 0.0;
        double from = x - lengthM;
        for (int i = 0; i < count; i++) {
            double overlap = Math.min(x, end[i]) - Math.max(from, start[i]);
            if (overlap > 0.0) {
                g += gradient[i] * overlap;
                c += curve[i] * overlap;
                t += tunnel[i] * overlap;
            }
        }
        permille[0] = g / lengthM;
        permille[1] = c / lengthM;
        permille[2] = t / lengthM;
    }
}
