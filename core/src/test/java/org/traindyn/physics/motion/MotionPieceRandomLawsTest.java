package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * Every closed form on thousands of random laws from the documented input ranges ({@link RandomTrainLaws}):
 * against Runge–Kutta 4 at h = 0.01 s to the bar of 1e-9 m and 1e-9 m/s, and against a double-double
 * Taylor reference ({@link TaylorReference}) in ulps. Each piece runs until it leaves its speed band (the table
 * segment's corner, 600 km/h), halts, or for 300 s.
 */
class MotionPieceRandomLawsTest {

    private static final double STEP_S = 0.01;
    private static final double LONGEST_S = 300.0;
    /** RK4 at h is converged far below 1e-9 only where h·(rate of the law) is below this. */
    private static final double RK4_STIFFNESS = 0.02;

    private static double horizon(MotionPiece piece) {
        double end = Math.min(LONGEST_S, Math.min(piece.timeToLeaveBandS(), piece.haltTimeS()));
        // Stay clear of the halt, where RK4 runs on to negative speeds and the closed form stops.
        return Math.min(end, piece.haltTimeS() * (1.0 - 1e-6));
    }

    /** The largest rate at which the law makes speeds diverge or turn, 1/s, over its band. */
    private static double rate(MotionLaw law, double v0, double horizonS) {
        double high = Math.min(law.highSpeedMps(), RandomTrainLaws.TOP_MPS);
        double slope = Math.max(Math.abs(law.halfSlopePerS(law.lowSpeedMps())), Math.abs(law.halfSlopePerS(high)));
        return 2.0 * slope + Math.sqrt(Math.abs(law.invariantPerS2()));
    }

    @Test
    void everyFormAgreesWithRk4AtOneHundredthOfASecondWithinANanometreAndANanometrePerSecond() {
        RandomTrainLaws draws = new RandomTrainLaws(20_251);
        double worstV = 0.0;
        double worstS = 0.0;
        double worstTv = 0.0;
        double worstSv = 0.0;
        double worstTs = 0.0;
        String worstCase = "";
        int laws = 0;
        int stiff = 0;
        int checkpoints = 0;
        for (int i = 0; laws < 2_000; i++) {
            RandomTrainLaws.Case c = draws.next(i);
            MotionPiece piece = c.law.from(c.v0);
            double end = horizon(piece);
            if (!(end > 0.05)) {
                continue;
            }
            if (STEP_S * rate(c.law, c.v0, end) > RK4_STIFFNESS) {
                // RK4 at 0.01 s is not itself within 1e-9 here: the Taylor reference below covers these laws.
                stiff++;
                continue;
            }
            laws++;
            CompensatedRk4 rk4 = new CompensatedRk4(c.law, c.v0, STEP_S);
            long n = (long) Math.floor(end / STEP_S);
            for (long k = 1; k <= n; k++) {
                rk4.step();
                if (k % 10 != 0 && k != n) {
                    continue;
                }
                double t = rk4.timeS();
                double v = rk4.speedMps();
                double s = rk4.distanceM();
                double ev = Math.abs(piece.speedAtMps(t) - v);
                double es = Math.abs(piece.distanceAtM(t) - s);
                checkpoints++;
                if (ev > worstV || es > worstS) {
                    worstCase = c + " at t = " + t + " s";
                }
                worstV = Math.max(worstV, ev);
                worstS = Math.max(worstS, es);
                if (k % 100 == 0 || k == n) {
                    // The inverse forms at RK4's speed and distance, each error as the speed or distance it
                    // amounts to: a time error δt is f·δt of speed and v·δt of distance.
                    double f = Math.abs(c.law.accelerationMps2(v));
                    double tv = piece.timeToSpeedS(v);
                    if (tv < Double.POSITIVE_INFINITY) {
                        worstTv = Math.max(worstTv, f * Math.abs(tv - t));
                        // s(v) may differ by what the uncertainty of the speed itself (its difference from the
                        // closed form, and the closed form's own rounding, 16 ulps) is worth in distance, ds/dv = v/f; at a balancing speed
                        // reached to the last bit (f no more than its own rounding), a speed fixes no distance.
                        double uncertainMps = ev + 16.0 * Math.ulp(v);
                        double sv = piece.distanceToSpeedM(v);
                        if (f > 1e-12) {
                            worstSv = Math.max(worstSv, Math.abs(sv - s) / (1.0 + 1e9 * uncertainMps * v / f));
                        }
                    }
                    if (v > 0.0) {
                        worstTs = Math.max(worstTs, v * Math.abs(piece.timeToDistanceS(s) - t));
                    }
                }
            }
        }
        System.out.printf(Locale.ROOT, "closed form vs RK4 (h = 0.01 s, compensated sums), %d laws, %d checkpoints"
                + " (%d stiff laws left to the reference): largest |v − v_rk4| %.3g m/s, |s − s_rk4| %.3g m;"
                + " t(v) %.3g m/s, s(v) %.3g m, t(s) %.3g m equivalent; worst at %s%n", laws, checkpoints, stiff,
                worstV, worstS, worstTv, worstSv, worstTs, worstCase);
        assertTrue(worstV <= 1e-9, "speed within 1e-9 m/s of RK4: " + worstV);
        assertTrue(worstS <= 1e-9, "distance within 1e-9 m of RK4: " + worstS);
        assertTrue(worstTv <= 1e-9, "t(v) within what 1e-9 m/s is worth: " + worstTv);
        assertTrue(worstSv <= 1e-9, "s(v) within 1e-9 m beyond what the speed's own error is worth: " + worstSv);
        assertTrue(worstTs <= 1e-9, "t(s) within what 1e-9 m is worth: " + worstTs);
    }

    private static double ulps(double error, double scale) {
        return error / Math.ulp(Math.max(Math.abs(scale), Double.MIN_NORMAL));
    }

    @Test
    void everyFormAgreesWithADoubleDoubleTaylorReferenceToAFewUlps() {
        RandomTrainLaws draws = new RandomTrainLaws(7_919);
        double worstV = 0.0;
        double worstS = 0.0;
        double worstTv = 0.0;
        double worstSv = 0.0;
        double worstTs = 0.0;
        String worstCase = "";
        int laws = 0;
        for (int i = 0; laws < 1_000; i++) {
            RandomTrainLaws.Case c = draws.next(i);
            // Every other law run backwards too (γ ≥ 0): how a braking curve is computed from its target.
            MotionLaw law = i % 2 == 0 ? c.law : c.law.reversed();
            MotionPiece piece = law.from(c.v0);
            double end = horizon(piece);
            if (!(end > 0.0)) {
                continue;
            }
            laws++;
            // The reference takes steps of 1/20 of the law's time scale: keep to a few hundred of them.
            end = Math.min(end, 20.0 / Math.max(rate(law, c.v0, end), 1e-3));
            TaylorReference reference = new TaylorReference(law);
            for (int k = 1; k <= 6; k++) {
                double t = end * k / 6.0;
                double[] sv = reference.at(c.v0, t);
                double s = sv[0];
                double v = sv[1];
                double ev = ulps(Math.abs(piece.speedAtMps(t) - v), Math.max(c.v0, v));
                double es = ulps(Math.abs(piece.distanceAtM(t) - s), s);
                if (ev > worstV || es > worstS) {
                    worstCase = c + (law == c.law ? "" : " backwards") + " at t = " + t + " s";
                }
                worstV = Math.max(worstV, ev);
                worstS = Math.max(worstS, es);
                // The inverse forms, their errors as the speed and distance they amount to, in ulps of those.
                double f = Math.abs(law.accelerationMps2(v));
                double tv = piece.timeToSpeedS(v);
                if (tv < Double.POSITIVE_INFINITY && f > 1e-12) {
                    worstTv = Math.max(worstTv, ulps(f * Math.abs(tv - t), Math.max(c.v0, v)));
                    double allowance = (16.0 * Math.ulp(v)) * v / f;
                    worstSv = Math.max(worstSv, ulps(Math.max(0.0, Math.abs(piece.distanceToSpeedM(v) - s)
                            - allowance), s));
                }
                if (v > 0.0) {
                    worstTs = Math.max(worstTs, ulps(v * Math.abs(piece.timeToDistanceS(s) - t), s));
                }
            }
        }
        System.out.printf(Locale.ROOT, "closed form vs double-double Taylor reference, %d laws x 6 times: largest"
                + " error of v(t) %.1f ulps of the speed, s(t) %.1f ulps of the distance; t(v) %.1f ulps of speed,"
                + " s(v) %.1f ulps of distance (beyond 16 ulps of speed), t(s) %.1f ulps of distance equivalent;"
                + " worst at %s%n", laws, worstV, worstS, worstTv, worstSv, worstTs, worstCase);
        assertTrue(worstV <= 8.0, "v(t) within 8 ulps: " + worstV);
        assertTrue(worstS <= 32.0, "s(t) within 32 ulps: " + worstS);
        assertTrue(worstTv <= 16.0, "t(v) within 16 ulps of speed: " + worstTv);
        assertTrue(worstSv <= 32.0, "s(v) within 32 ulps: " + worstSv);
        assertTrue(worstTs <= 32.0, "t(s) within 32 ulps of distance: " + worstTs);
    }

    /**
     * The distance and time to a speed found together are the two methods' own numbers, to the bit, for speeds
     * reached, approached only asymptotically, never reached, at rest and at the start.
     */
    @Test
    void theDistanceAndTimeToASpeedFoundTogetherAreTheSeparateAnswersToTheBit() {
        RandomTrainLaws draws = new RandomTrainLaws(20_261);
        double[] time = new double[1];
        int finite = 0;
        int infinite = 0;
        for (int i = 0; i < 20_000; i++) {
            RandomTrainLaws.Case c = draws.next(i);
            MotionPiece piece = c.law.from(c.v0);
            double high = Math.min(c.law.highSpeedMps(), RandomTrainLaws.TOP_MPS);
            double[] speeds = {0.0, c.v0, 0.5 * c.v0, c.v0 + 0.5 * (high - c.v0), high, piece.limitSpeedMps(),
                2.0 * high + 1.0};
            for (double v : speeds) {
                if (!(v >= 0.0) || Double.isInfinite(v)) {
                    continue;
                }
                double d = piece.distanceToSpeedM(v, time);
                double expectedD = piece.distanceToSpeedM(v);
                double expectedT = piece.timeToSpeedS(v);
                assertTrue(Double.compare(d, expectedD) == 0 && Double.compare(time[0], expectedT) == 0,
                        String.format(Locale.ROOT, "%s to %.17g m/s: %.17g m %.17g s together, %.17g m %.17g s apart",
                                c, v, d, time[0], expectedD, expectedT));
                if (expectedT < Double.POSITIVE_INFINITY) {
                    finite++;
                } else {
                    infinite++;
                }
            }
        }
        assertTrue(finite > 20_000 && infinite > 20_000, "both kinds met: " + finite + " reached, " + infinite
                + " not");
    }

    /**
     * The distance and speed found together (one exponential for both) are the distance and the speed found apart,
     * to the bit: at random times within each piece, past its halt, and at its start.
     */
    @Test
    void theDistanceAndSpeedFoundTogetherAreEachFoundApartToTheBit() {
        RandomTrainLaws draws = new RandomTrainLaws(1_224);
        double[] speed = new double[1];
        java.util.Random times = new java.util.Random(7);
        int compared = 0;
        for (int i = 0; i < 20_000; i++) {
            RandomTrainLaws.Case c = draws.next(i);
            MotionPiece piece = c.law.from(c.v0);
            double end = Math.min(LONGEST_S, piece.timeToLeaveBandS());
            double[] at = {0.0, end * times.nextDouble(), end * times.nextDouble(), end,
                piece.haltTimeS() < Double.POSITIVE_INFINITY ? piece.haltTimeS() * 1.5 : 3_600.0};
            for (double t : at) {
                if (!(t < Double.POSITIVE_INFINITY)) {
                    continue;
                }
                double s = piece.distanceAtM(t, speed);
                assertEquals(Double.doubleToLongBits(piece.distanceAtM(t)), Double.doubleToLongBits(s), c + " t " + t);
                assertEquals(Double.doubleToLongBits(piece.speedAtMps(t)), Double.doubleToLongBits(speed[0]),
                        c + " t " + t);
                compared++;
            }
        }
        assertTrue(compared > 90_000, "compared " + compared);
    }
}
