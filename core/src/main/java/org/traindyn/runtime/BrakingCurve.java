package org.traindyn.runtime;

import java.util.Arrays;
import org.traindyn.physics.ConstantDecelerationBraking;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;

/**
 * The highest speed at which a train can be at a position and still brake to a target speed at the
 * target position: the braking curve, computed backwards from the target.
 */
abstract class BrakingCurve {

    final double targetM;
    final double targetSpeedMps;

    BrakingCurve(double targetM, double targetSpeedMps) {
        this.targetM = targetM;
        this.targetSpeedMps = targetSpeedMps;
    }

    /**
     * @param positionM a position at or before the target, m
     * @return the braking curve's speed there, m/s (+∞ where the curve lies above every speed of interest)
     */
    abstract double speedAt(double positionM);

    /**
     * The braking curve for a target, analytic under constant deceleration, numeric otherwise.
     *
     * @param eq the train's equation of motion (for numeric curves)
     * @param targetM target position, m
     * @param targetSpeedMps speed to have at the target, m/s
     * @param fromM where the curve may start at the earliest, m
     * @param capMps speed above which the curve is of no interest, m/s
     * @param breakpointsM positions where the track resistance changes, m, sorted
     * @return the curve
     */
    static BrakingCurve of(MotionEquation eq, double targetM, double targetSpeedMps, double fromM, double capMps,
                           double[] breakpointsM) {
        if (eq.train().braking() instanceof ConstantDecelerationBraking) {
            double b = ((ConstantDecelerationBraking) eq.train().braking()).decelerationMps2();
            return new Analytic(targetM, targetSpeedMps, b);
        }
        return new Numeric(eq, targetM, targetSpeedMps, fromM, capMps, breakpointsM);
    }

    /** v(s) = sqrt(v_t² + 2·b·(x_t − s)) under constant deceleration b (Wende 2003, p. 37). */
    static final class Analytic extends BrakingCurve {
        private final double twoB;
        private final double v2;

        Analytic(double targetM, double targetSpeedMps, double decelerationMps2) {
            super(targetM, targetSpeedMps);
            this.twoB = 2.0 * decelerationMps2;
            this.v2 = targetSpeedMps * targetSpeedMps;
        }

        @Override
        double speedAt(double positionM) {
            return Math.sqrt(v2 + twoB * (targetM - positionM));
        }
    }

    /**
     * Integrated backwards in distance with RK4 on E = v²/2 (dE/ds = a while braking), sampled on a
     * grid that includes every change of track resistance, and interpolated by cubic Hermite
     * polynomials using the known slopes dE/ds.
     */
    static final class Numeric extends BrakingCurve {
        private static final double GRID_M = 5.0;
        private final double[] s;
        private final double[] e;
        private final double[] slope;
        private final int n;

        Numeric(MotionEquation eq, double targetM, double targetSpeedMps, double fromM, double capMps,
                double[] breakpointsM) {
            super(targetM, targetSpeedMps);
            int cap = 64;
            double[] ss = new double[cap];
            double[] ee = new double[cap];
            double[] dd = new double[cap];
            double pos = targetM;
            double energy = 0.5 * targetSpeedMps * targetSpeedMps;
            int k = 0;
            int bp = Arrays.binarySearch(breakpointsM, targetM);
            bp = bp >= 0 ? bp - 1 : -bp - 2;
            double capE = 0.5 * capMps * capMps;
            while (true) {
                if (k == cap) {
                    cap *= 2;
                    ss = Arrays.copyOf(ss, cap);
                    ee = Arrays.copyOf(ee, cap);
                    dd = Arrays.copyOf(dd, cap);
                }
                ss[k] = pos;
                ee[k] = energy;
                // Slope from the side before the position: the curve is followed towards it.
                dd[k] = deriv(eq, pos - 1e-9, energy);
                k++;
                if (pos <= fromM || energy > capE) {
                    break;
                }
                double next = Math.max(pos - GRID_M, fromM);
                while (bp >= 0 && breakpointsM[bp] >= pos) {
                    bp--;
                }
                if (bp >= 0 && breakpointsM[bp] > next) {
                    next = breakpointsM[bp];
                }
                energy = rk4Back(eq, pos, energy, pos - next);
                pos = next;
            }
            this.s = ss;
            this.e = ee;
            this.slope = dd;
            this.n = k;
        }

        /** dE/ds = a(s, v) while braking; positive slope backwards means E grows as s falls. */
        private static double deriv(MotionEquation eq, double pos, double energy) {
            double v = Math.sqrt(Math.max(0.0, 2.0 * energy));
            return eq.acceleration(DrivingMode.BRAKING, pos, v);
        }

        private static double rk4Back(MotionEquation eq, double pos, double energy, double ds) {
            // Integrate dE/ds from pos down to pos - ds; evaluate just inside the interval.
            double p0 = pos - 1e-9;
            double p1 = pos - 0.5 * ds;
            double p2 = pos - ds + 1e-9;
            double k1 = deriv(eq, p0, energy);
            double k2 = deriv(eq, p1, energy - 0.5 * ds * k1);
            double k3 = deriv(eq, p1, energy - 0.5 * ds * k2);
            double k4 = deriv(eq, p2, energy - ds * k3);
            return energy - ds / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
        }

        @Override
        double speedAt(double positionM) {
            if (positionM >= targetM) {
                return targetSpeedMps;
            }
            if (positionM < s[n - 1]) {
                return Double.POSITIVE_INFINITY;
            }
            // Samples run backwards from the target: find i with s[i+1] <= pos < s[i].
            int lo = 0;
            int hi = n - 1;
            while (hi - lo > 1) {
                int mid = (lo + hi) >>> 1;
                if (s[mid] > positionM) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            double h = s[lo] - s[hi];
            double u = (positionM - s[hi]) / h;
            double h00 = (1 + 2 * u) * (1 - u) * (1 - u);
            double h10 = u * (1 - u) * (1 - u);
            double h01 = u * u * (3 - 2 * u);
            double h11 = u * u * (u - 1);
            double energy = h00 * e[hi] + h10 * h * slope[hi] + h01 * e[lo] + h11 * h * slope[lo];
            return Math.sqrt(Math.max(0.0, 2.0 * energy));
        }
    }
}
