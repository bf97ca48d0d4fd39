package org.traindyn.physics;

import java.util.ArrayList;
import java.util.List;
import java.util.Arrays;

/**
 * The line's geometry along a train's way: gradients (‰, uphill positive), curves (radius) and
 * tunnels, each over a stretch of positions. Immutable; ask {@link #resistance} for the track
 * resistance a train of a given length feels under a {@link MassModel}.
 *
 * <p>Positions outside every stretch are level, straight and open.
 */
public final class TrackProfile {

    private static final int GRADIENT = 0;
    private static final int CURVE = 1;
    private static final int TUNNEL = 2;

    /** Breakpoints, m, strictly increasing; interval i is [x[i], x[i+1]). */
    private final double[] x;
    /** Specific resistance per interval and part, N/kN: [part][interval]. */
    private final double[][] part;
    /** Sum of the parts per interval, N/kN. */
    private final double[] total;
    /** Integral of each part from x[0] to x[i], N/kN·m: [part][breakpoint]. */
    private final double[][] cumulative;

    /** The level profile: immutable, so every train on level track shares it. */
    private static final TrackProfile LEVEL = new TrackProfile(new double[0], new double[3][0]);

    private TrackProfile(double[] x, double[][] part) {
        this.x = x;
        this.part = part;
        int n = x.length - 1;
        this.total = new double[Math.max(n, 0)];
        this.cumulative = new double[3][x.length];
        for (int i = 0; i < n; i++) {
            total[i] = part[GRADIENT][i] + part[CURVE][i] + part[TUNNEL][i];
            for (int p = 0; p < 3; p++) {
                cumulative[p][i + 1] = cumulative[p][i] + part[p][i] * (x[i + 1] - x[i]);
            }
        }
    }

    /** @return a profile with no gradient, curve or tunnel anywhere */
    public static TrackProfile level() {
        return LEVEL;
    }

    /**
     * A builder whose curves use Röckl's standard-gauge formula.
     *
     * @return a new builder
     */
    public static Builder builder() {
        return new Builder(RocklCurveResistance.standardGauge());
    }

    /**
     * A builder whose curves use the given formula.
     *
     * @param curveFormula specific curve resistance as a function of radius
     * @return a new builder
     */
    public static Builder builder(CurveResistanceFormula curveFormula) {
        return new Builder(Checks.notNull("curveFormula", curveFormula));
    }

    /**
     * The track resistance that a train feels.
     *
     * @param massModel point mass at the head, or homogeneous strip over the length
     * @param trainLengthM train length, m, > 0 (used by the strip model)
     * @return a view that is cheap to query and not thread-safe (it remembers the last interval)
     */
    public TrackResistance resistance(MassModel massModel, double trainLengthM) {
        Checks.notNull("massModel", massModel);
        Checks.positive("train length (m)", trainLengthM);
        return massModel == MassModel.POINT_MASS ? new PointMassView() : new StripView(trainLengthM);
    }

    /** @return the positions where the track resistance changes, m (a copy) */
    public double[] breakpointsM() {
        return x.clone();
    }

    /**
     * Specific gradient at a position (no averaging).
     *
     * @param positionM position, m
     * @return gradient, ‰ (uphill positive)
     */
    public double gradientPermilleAt(double positionM) {
        int i = find(positionM, 0);
        return i < 0 ? 0.0 : part[GRADIENT][i];
    }

    /**
     * The lowest specific resistance at any point of a stretch (the steepest fall there, less any
     * curve or tunnel), e.g. for a braking distance that must hold wherever the train is on it.
     *
     * @param fromM start of the stretch, m
     * @param toM end of the stretch, m, not before the start
     * @return the lowest point value, N/kN (0 where the stretch leaves the profile)
     */
    public double minSpecificResistance(double fromM, double toM) {
        int n = x.length - 1;
        if (n <= 0 || toM < x[0] || fromM >= x[n]) {
            return 0.0;
        }
        double min = fromM < x[0] || toM >= x[n] ? 0.0 : Double.POSITIVE_INFINITY;
        int i = Arrays.binarySearch(x, Math.max(fromM, x[0]));
        i = i >= 0 ? i : -i - 2;
        for (; i < n && x[i] <= toM; i++) {
            min = Math.min(min, total[i]);
        }
        return min;
    }

    /** Interval index holding the position, or -1 outside; starts looking from {@code hint}. */
    int find(double positionM, int hint) {
        int n = x.length - 1;
        if (n <= 0 || positionM < x[0] || positionM >= x[n]) {
            return -1;
        }
        int i = Math.min(Math.max(hint, 0), n - 1);
        // Trains move forward a little each step, so the next interval is usually the same or adjacent.
        while (positionM >= x[i + 1]) {
            i++;
        }
        while (positionM < x[i]) {
            i--;
        }
        return i;
    }

    /** Integral of one part from −∞ to the position, N/kN·m; {@code i} is find()'s answer. */
    private double integral(int p, double positionM, int i) {
        int n = x.length - 1;
        if (n <= 0 || positionM <= x[0]) {
            return 0.0;
        }
        if (i < 0) {
            return cumulative[p][n];
        }
        return cumulative[p][i] + part[p][i] * (positionM - x[i]);
    }

    private final class PointMassView implements TrackResistance {
        private int hint;

        @Override
        public double specificResistance(double headPositionM) {
            int i = find(headPositionM, hint);
            if (i < 0) {
                return 0.0;
            }
            hint = i;
            return total[i];
        }

        @Override
        public void components(double headPositionM, double[] permille) {
            int i = find(headPositionM, hint);
            for (int p = 0; p < 3; p++) {
                permille[p] = i < 0 ? 0.0 : part[p][i];
            }
        }
    }

    private final class StripView implements TrackResistance {
        private final double lengthM;
        private int headHint;
        private int tailHint;

        StripView(double lengthM) {
            this.lengthM = lengthM;
        }

        @Override
        public double specificResistance(double headPositionM) {
            double tail = headPositionM - lengthM;
            int h = find(headPositionM, headHint);
            int t = find(tail, tailHint);
            if (h >= 0) {
                headHint = h;
            }
            if (t >= 0) {
                tailHint = t;
            }
            double sum = 0.0;
            for (int p = 0; p < 3; p++) {
                sum += integral(p, headPositionM, h) - integral(p, tail, t);
            }
            return sum / lengthM;
        }

        @Override
        public void components(double headPositionM, double[] permille) {
            double tail = headPositionM - lengthM;
            int h = find(headPositionM, headHint);
            int t = find(tail, tailHint);
            for (int p = 0; p < 3; p++) {
                permille[p] = (integral(p, headPositionM, h) - integral(p, tail, t)) / lengthM;
            }
        }
    }

    /** Collects stretches of gradient, curve and tunnel; overlapping stretches of one kind add up. */
    public static final class Builder {
        private final CurveResistanceFormula curveFormula;
        private final List<double[]> stretches = new ArrayList<>();

        private Builder(CurveResistanceFormula curveFormula) {
            this.curveFormula = curveFormula;
        }

        /**
         * A gradient between two positions.
         *
         * @param fromM start, m
         * @param toM end, m, > start
         * @param permille gradient, ‰ (uphill positive, downhill negative)
         * @return this builder
         */
        public Builder gradient(double fromM, double toM, double permille) {
            return add(GRADIENT, fromM, toM, Checks.finite("gradient (permille)", permille));
        }

        /**
         * A curve between two positions.
         *
         * @param fromM start, m
         * @param toM end, m, > start
         * @param radiusM radius, m, above the formula's b
         * @return this builder
         */
        public Builder curve(double fromM, double toM, double radiusM) {
            curveFormula.checkRadius(radiusM);
            return add(CURVE, fromM, toM, curveFormula.specificResistance(radiusM));
        }

        /**
         * A tunnel between two positions.
         *
         * @param fromM start, m
         * @param toM end, m, > start
         * @param type single- or double-track tunnel
         * @return this builder
         */
        public Builder tunnel(double fromM, double toM, TunnelType type) {
            return add(TUNNEL, fromM, toM, Checks.notNull("tunnel type", type).specificResistance());
        }

        private Builder add(int kind, double fromM, double toM, double permille) {
            Checks.finite("stretch start (m)", fromM);
            Checks.finite("stretch end (m)", toM);
            if (!(toM > fromM)) {
                throw new IllegalArgumentException("stretch end must be after its start: from " + fromM
                        + " m to " + toM + " m");
            }
            stretches.add(new double[] {kind, fromM, toM, permille});
            return this;
        }

        /** @return the immutable profile */
        public TrackProfile build() {
            if (stretches.isEmpty()) {
                return LEVEL;
            }
            double[] all = new double[2 * stretches.size()];
            int k = 0;
            for (double[] s : stretches) {
                all[k++] = s[1];
                all[k++] = s[2];
            }
            double[] x = Arrays.stream(all).sorted().distinct().toArray();
            int n = Math.max(x.length - 1, 0);
            double[][] part = new double[3][n];
            for (double[] s : stretches) {
                // Breakpoints include every stretch's ends, so a stretch covers whole intervals.
                for (int i = Arrays.binarySearch(x, s[1]); i < n && x[i + 1] <= s[2]; i++) {
                    part[(int) s[0]][i] += s[3];
                }
            }
            return new TrackProfile(x, part);
        }
    }
}
