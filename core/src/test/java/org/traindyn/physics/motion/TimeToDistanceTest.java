package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * The time to cover a distance: Halley's iteration on the closed-form s(t), its evaluations of s(t) counted over
 * random laws ({@link RandomTrainLaws}), so that a slower convergence shows; and the closed forms where it needs
 * none.
 */
class TimeToDistanceTest {

    @Test
    void halleysIterationConvergesInAFewEvaluationsOfTheClosedForm() {
        RandomTrainLaws draws = new RandomTrainLaws(104_729);
        int[] histogram = new int[61];
        int[] count = new int[1];
        double worst = 0.0;
        int solved = 0;
        for (int i = 0; solved < 20_000; i++) {
            RandomTrainLaws.Case c = draws.next(i);
            MotionPiece piece = c.law.from(c.v0);
            double end = Math.min(600.0, Math.min(piece.timeToLeaveBandS(), piece.haltTimeS()));
            if (!(end > 0.0) || end == Double.POSITIVE_INFINITY) {
                continue;
            }
            for (int k = 1; k <= 8; k++) {
                double t = end * k / 8.0;
                double s = piece.distanceAtM(t);
                double v = piece.speedAtMps(t);
                if (!(v > 0.0) || !(s > 0.0)) {
                    continue;
                }
                double found = piece.solveTimeToDistance(s, count);
                histogram[count[0]]++;
                solved++;
                // The time error as the distance it amounts to, in ulps of the distance.
                worst = Math.max(worst, v * Math.abs(found - t) / Math.ulp(s));
            }
        }
        int median = 0;
        for (int seen = 0; seen < solved / 2; median++) {
            seen += histogram[median];
        }
        int max = 0;
        for (int k = 0; k < histogram.length; k++) {
            if (histogram[k] > 0) {
                max = k;
            }
        }
        System.out.printf(Locale.ROOT, "t(s) on %d random pieces: evaluations of s(t) per solve %s (index = count),"
                + " median %d, max %d; largest error %.1f ulps of distance%n", solved,
                Arrays.toString(Arrays.copyOf(histogram, max + 1)), median - 1, max, worst);
        assertTrue(median - 1 <= 3, "median evaluations: " + (median - 1));
        assertTrue(max <= 12, "most evaluations: " + max);
        // s(t) itself is exact to a few tens of ulps where a piece sheds most of its speed (v0·t and the
        // distance lost cancel): t(s) is as exact as that.
        assertTrue(worst <= 64.0, "as exact as s(t): " + worst);
    }

    @Test
    void constantAccelerationAndConstantSpeedNeedNoIteration() {
        int[] count = new int[1];
        assertEquals(10.0, MotionLaw.constantAcceleration(0.4).from(3.0).solveTimeToDistance(50.0, count), 1e-14);
        assertEquals(0, count[0]);
        assertEquals(25.0, MotionLaw.holding().from(4.0).solveTimeToDistance(100.0, count), 0.0);
        assertEquals(0, count[0]);
        assertEquals(Double.POSITIVE_INFINITY, MotionLaw.holding().from(0.0).timeToDistanceS(1.0));
    }
}
