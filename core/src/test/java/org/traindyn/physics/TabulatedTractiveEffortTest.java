package org.traindyn.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.traindyn.testing.Tolerances.FORCE_N;
import static org.traindyn.testing.Tolerances.FORCE_ROUNDING_N;

import java.util.Random;
import org.junit.jupiter.api.Test;

/** Linear interpolation in the tractive-effort table, on uniform and irregular speed grids. */
class TabulatedTractiveEffortTest {

    /** Straightforward interpolation by scanning, to compare the fast lookups with. */
    private static double reference(double[] v, double[] f, double speed) {
        if (speed <= v[0]) {
            return f[0];
        }
        for (int i = 0; i + 1 < v.length; i++) {
            if (speed <= v[i + 1]) {
                return f[i] + (speed - v[i]) / (v[i + 1] - v[i]) * (f[i + 1] - f[i]);
            }
        }
        return f[v.length - 1];
    }

    private static void assertMatchesReference(double[] v, double[] f) {
        TabulatedTractiveEffort table = TabulatedTractiveEffort.ofMpsNewtons(v, f);
        Random random = new Random(42);
        for (int k = 0; k < 20_000; k++) {
            double speed = -1.0 + random.nextDouble() * (v[v.length - 1] + 2.0);
            assertEquals(reference(v, f, speed), table.maxForceN(speed), FORCE_N, "at " + speed + " m/s");
        }
        for (int i = 0; i < v.length; i++) {
            assertEquals(f[i], table.maxForceN(v[i]), FORCE_N, "on grid point " + i);
            assertEquals(reference(v, f, Math.nextUp(v[i])), table.maxForceN(Math.nextUp(v[i])), FORCE_N);
            assertEquals(reference(v, f, Math.nextDown(v[i])), table.maxForceN(Math.nextDown(v[i])), FORCE_N);
        }
    }

    @Test
    void uniformGridWithAnAwkwardStepInterpolatesLinearly() {
        // OSRD-like: 450 kN at rest falling to 180 kN at 83.33 m/s, on 100 steps of 0.8333 m/s (not exact
        // in binary, so rounding can put a speed in the neighbour segment).
        int n = 101;
        double[] v = new double[n];
        double[] f = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = 83.33 * i / (n - 1);
            f[i] = 450_000.0 - 270_000.0 * i / (n - 1) + (i % 3) * 1_000.0;
        }
        assertMatchesReference(v, f);
    }

    @Test
    void irregularGridInterpolatesLinearly() {
        assertMatchesReference(new double[] {0.0, 2.5, 3.0, 10.0, 27.7, 44.4},
                new double[] {300_000, 300_000, 290_000, 200_000, 90_000, 40_000});
    }

    @Test
    void singlePointAndEndsAreClamped() {
        TabulatedTractiveEffort one = TabulatedTractiveEffort.ofMpsNewtons(new double[] {5.0}, new double[] {1e5});
        assertEquals(1e5, one.maxForceN(0.0), 0.0);
        assertEquals(1e5, one.maxForceN(50.0), 0.0);
        TabulatedTractiveEffort kmh = TabulatedTractiveEffort.ofKmhKilonewtons(new double[] {0, 36, 72},
                new double[] {300, 250, 100});
        // 36 km/h = 10 m/s, 72 km/h = 20 m/s; kN to N.
        assertEquals(175_000.0, kmh.maxForceN(15.0), FORCE_ROUNDING_N);
        assertEquals(100_000.0, kmh.maxForceN(30.0), 0.0);
        assertEquals(300_000.0, kmh.maxForceN(-1.0), 0.0);
    }

    @Test
    void theTableSpeedsAroundASpeedAreTheNeighbouringCornersOfTheTable() {
        TabulatedTractiveEffort table = TabulatedTractiveEffort.ofMpsNewtons(new double[] {0.0, 2.5, 10.0, 44.4},
                new double[] {300_000, 300_000, 200_000, 40_000});
        assertEquals(2.5, table.tableSpeedBelowMps(10.0), 0.0);
        assertEquals(44.4, table.tableSpeedAboveMps(10.0), 0.0);
        assertEquals(10.0, table.tableSpeedBelowMps(Math.nextUp(10.0)), 0.0);
        assertEquals(10.0, table.tableSpeedAboveMps(Math.nextDown(10.0)), 0.0);
        assertEquals(Double.NEGATIVE_INFINITY, table.tableSpeedBelowMps(0.0), 0.0);
        assertEquals(0.0, table.tableSpeedBelowMps(1.0), 0.0);
        assertEquals(Double.POSITIVE_INFINITY, table.tableSpeedAboveMps(44.4), 0.0);
        assertEquals(0.0, table.tableSpeedAboveMps(-1.0), 0.0);
    }
}
