package org.traindyn.physics.integration;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Random;
import org.apache.commons.math3.analysis.UnivariateFunction;
import org.apache.commons.math3.analysis.solvers.BrentSolver;
import org.junit.jupiter.api.Test;

/** The allocation-free Brent's method gives Commons Math's BrentSolver's roots to the bit, with its evaluations. */
class BrentRootFinderTest {

    /** Counts evaluations. */
    private static final class Counted implements UnivariateFunction {
        private final UnivariateFunction f;
        int count;

        Counted(UnivariateFunction f) {
            this.f = f;
        }

        @Override
        public double value(double x) {
            count++;
            return f.value(x);
        }
    }

    private static void assertSame(UnivariateFunction f, double lo, double hi, double accuracy) {
        Counted theirs = new Counted(f);
        Counted ours = new Counted(f);
        double expected = new BrentSolver(accuracy).solve(200, theirs, lo, hi);
        double actual = new BrentRootFinder(accuracy).solve(200, ours, lo, hi);
        assertEquals(Double.doubleToLongBits(expected), Double.doubleToLongBits(actual),
                "root in [" + lo + ", " + hi + "]: " + expected + " against " + actual);
        assertEquals(theirs.count, ours.count, "evaluations");
    }

    @Test
    void givesTheSameRootsAsCommonsMath() {
        // Smooth, flat, steep, kinked and stepped functions, roots in either half or at the middle, on random
        // intervals; the accuracies of the event location (1e-10 s) and of the braking point (1e-10 m).
        Random random = new Random(20261221L);
        for (int i = 0; i < 20_000; i++) {
            double root = random.nextDouble() * 100.0 - 50.0;
            double lo = root - random.nextDouble() * 10.0 - 1e-9;
            double hi = root + random.nextDouble() * 10.0 + 1e-9;
            double k = Math.exp(random.nextGaussian() * 3.0);
            UnivariateFunction f;
            switch (i % 5) {
                case 0: f = x -> Math.atan(k * (x - root)); break;
                case 1: f = x -> (x - root) * (x - root) * (x - root) + k * (x - root); break;
                case 2: f = x -> Math.exp(k * (x - root)) - 1.0; break;
                case 3: f = x -> x < root ? -k : Math.sqrt(x - root); break;
                default: f = x -> Math.min(k * (x - root), 1e-3 * (x - root)); break;
            }
            assertSame(f, lo, hi, i % 2 == 0 ? 1e-10 : 1e-6);
        }
        assertSame(x -> x, -1.0, 1.0, 1e-10); // the root at the middle
        assertSame(x -> x - 3.0, 3.0, 5.0, 1e-10); // at the lower end
        assertSame(x -> x - 5.0, 3.0, 5.0, 1e-10); // at the upper end
    }

    @Test
    void refusesWhatCommonsMathRefuses() {
        BrentRootFinder finder = new BrentRootFinder(1e-10);
        assertThrows(IllegalArgumentException.class, () -> finder.solve(200, x -> x * x + 1.0, -1.0, 1.0));
        assertThrows(IllegalArgumentException.class, () -> finder.solve(200, x -> x, 1.0, 1.0));
        assertThrows(IllegalStateException.class, () -> finder.solve(3, x -> Math.atan(x - 0.3), -1.0, 1.0));
        assertThrows(IllegalArgumentException.class, () -> new BrentRootFinder(0.0));
    }
}
