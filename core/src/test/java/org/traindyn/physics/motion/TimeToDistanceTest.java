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
        long evaluations = 0;
        for (int k = 0; k < histogram.length; k++) {
            evaluations += (long) k * histogram[k];
        }
        double mean = evaluations / (double) solved;
        int max = 0;
        for (int k = 0; k < histogram.length; k++) {
            if (histogram[k] > 0) {
                max = k;
            }
        }
        System.out.printf(Locale.ROOT, "t(s) on %d random pieces: evaluations of s(t) per solve %s (index = count),"
                + " median %d, mean %.3f, max %d; largest error %.1f ulps of distance%n", solved,
                Arrays.toString(Arrays.copyOf(histogram, max + 1)), median - 1, mean, max, worst);
        // From the third-order start one step is often the last (its error left far below an ulp): 1.56 a solve
        // (two a solve when every solve ended on a step below 1e-9 of the time).
        assertTrue(median - 1 <= 1, "median evaluations: " + (median - 1));
        assertTrue(mean <= 1.6, "mean evaluations: " + mean);
        assertTrue(max <= 12, "most evaluations: " + max);
        // s(t) itself is exact to a few tens of ulps where a piece sheds most of its speed (v0·t and the
        // distance lost cancel): t(s) is as exact as that.
        assertTrue(worst <= 64.0, "as exact as s(t): " + worst);
    }

    /**
     * The speed that comes with the time (from the last evaluation's Taylor polynomial over the last step) is the
     * speed at that time as exactly as the closed form v(t) gives it: against the double-double Taylor reference
     * ({@link TaylorReference}) at the time found, in ulps of the larger of the start and end speeds (the measure of
     * {@code MotionPieceRandomLawsTest}); measured 4.0 (v(t) itself 2.8 there).
     */
    @Test
    void theSpeedFoundWithTheTimeIsAsExactAsTheClosedFormSpeedThere() {
        RandomTrainLaws draws = new RandomTrainLaws(7_919);
        double[] speed = new double[2];
        double worst = 0.0;
        double worstClosed = 0.0;
        int solved = 0;
        for (int i = 0; solved < 3_000; i++) {
            RandomTrainLaws.Case c = draws.next(i);
            MotionPiece piece = c.law.from(c.v0);
            double end = Math.min(600.0, Math.min(piece.timeToLeaveBandS(), piece.haltTimeS()));
            if (!(end > 0.0) || end == Double.POSITIVE_INFINITY) {
                continue;
            }
            TaylorReference reference = new TaylorReference(c.law);
            for (int k = 1; k <= 4; k++) {
                double s = piece.distanceAtM(end * k / 4.0);
                if (!(s > 0.0) || !(piece.speedAtMps(end * k / 4.0) > 0.01)) {
                    continue;
                }
                double t = piece.timeToDistanceS(s, speed);
                assertEquals(piece.timeToDistanceS(s), t, 0.0, "the same time with or without the speed");
                double exact = reference.at(c.v0, t)[1];
                double unit = Math.ulp(Math.max(c.v0, exact));
                worst = Math.max(worst, Math.abs(speed[0] - exact) / unit);
                worstClosed = Math.max(worstClosed, Math.abs(piece.speedAtMps(t) - exact) / unit);
                solved++;
            }
        }
        System.out.printf(Locale.ROOT, "speed with t(s) on %d random pieces: largest error %.1f ulps of speed"
                + " (v(t) at the same times %.1f)%n", solved, worst, worstClosed);
        assertTrue(worst <= 5.0, "as exact as v(t): " + worst);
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
