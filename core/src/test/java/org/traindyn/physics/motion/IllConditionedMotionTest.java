package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * The places where closed forms of dv/dt = α + βv + γv² usually lose their accuracy, against the double-double
 * Taylor reference ({@link TaylorReference}): the approach to a balancing speed, where t(v) → ∞; the switch
 * between real and complex roots (K = αγ − β²/4 ≈ 0); γ ≈ 0 (the quadratic's far root runs off to infinity);
 * β ≈ 0 with γ = 0 (the exponential becomes a constant acceleration); very short times from rest. Each case is
 * held to a few ulps of the speed and of the distance.
 */
class IllConditionedMotionTest {

    private double worst;

    /** Speed and distance at the times against the reference, in ulps; returns the larger. */
    private double againstReference(MotionLaw law, double v0, double... timesS) {
        MotionPiece piece = law.from(v0);
        TaylorReference reference = new TaylorReference(law);
        double largest = 0.0;
        for (double t : timesS) {
            if (t >= piece.haltTimeS()) {
                continue;
            }
            double[] sv = reference.at(v0, t);
            double ev = Math.abs(piece.speedAtMps(t) - sv[1]) / Math.ulp(Math.max(v0, sv[1]));
            double es = Math.abs(piece.distanceAtM(t) - sv[0]) / Math.ulp(sv[0]);
            largest = Math.max(largest, Math.max(ev, es));
        }
        worst = Math.max(worst, largest);
        return largest;
    }

    @Test
    void theApproachToABalancingSpeedTakesForeverAndEveryHalvingOfTheGapAddsTheSameTime() {
        // dv/dt = 0.5 − 2e-4·v²: balancing speed 50 m/s, f'(50) = −0.02 1/s, so each halving of the gap to it
        // takes ln 2/0.02 s, close to the root.
        MotionLaw law = MotionLaw.of(0.5, 0.0, -2e-4);
        for (double gap : new double[] {1e-3, 1e-6, 1e-9, 1e-12, -1e-3, -1e-9}) {
            double ulps = againstReference(law, 50.0 - gap, 1e-3, 1.0, 100.0, 1000.0, 3000.0);
            assertTrue(ulps <= 4.0, "from " + gap + " m/s off the balancing speed: " + ulps + " ulps");
        }
        MotionPiece fromRest = law.from(0.0);
        assertEquals(Double.POSITIVE_INFINITY, fromRest.timeToSpeedS(50.0), "reached only asymptotically, not NaN");
        assertEquals(Double.POSITIVE_INFINITY, fromRest.distanceToSpeedM(50.0));
        assertEquals(Double.POSITIVE_INFINITY, fromRest.timeToSpeedS(Math.nextUp(50.0)), "beyond it: never");
        // From rest, t(50 − gap) = atanh(1 − gap/50)/√(αγ) = ln((100 − gap)/gap)/0.02 (tanh solution): each
        // halving of the gap adds ln 2/0.02 s near the root. The root of the law as stored (−2e-4 is not a binary
        // number) lies within a few ulps of 50 m/s, which is worth ulp/(0.02·gap) s of time.
        for (int k = 1; k <= 40; k++) {
            double gap = Math.scalb(1.0, -k);
            double exact = Math.log((100.0 - gap) / gap) / 0.02;
            double conditioning = 8.0 * Math.ulp(50.0) / (0.02 * gap);
            assertEquals(exact, fromRest.timeToSpeedS(50.0 - gap), 1e-13 * exact + conditioning, "gap 2^-" + k);
        }
        assertEquals(50.0, fromRest.speedAtMps(1e5), "v(t) settles on the root, never past it");
        assertEquals(50.0, fromRest.limitSpeedMps(), 1e-14);
    }

    @Test
    void theSwitchBetweenRealAndComplexRootsKeepsTheAccuracyOnBothSides() {
        // α·γ = β²/4·(1 + e): a double root at e = 0, two close real roots below, none above.
        double beta = -0.02;
        double gamma = -1e-4;
        double[] speedsAtZero = null;
        for (double e : new double[] {1e-4, 1e-8, 1e-12, 1e-15, 0.0, -1e-15, -1e-12, -1e-8, -1e-4}) {
            double alpha = beta * beta / (4.0 * gamma) * (1.0 + e);
            for (double[] lawAndSpeed : new double[][] {{alpha, beta, 80.0}, {alpha, beta, 200.0}, {-alpha, -beta, 80.0},
                {-alpha, -beta, 3.0}}) {
                MotionLaw law = MotionLaw.of(lawAndSpeed[0], lawAndSpeed[1], gamma);
                double ulps = againstReference(law, lawAndSpeed[2], 0.01, 1.0, 50.0, 200.0, 500.0);
                assertTrue(ulps <= 16.0, String.format(Locale.ROOT, "K = %.3g from %.0f m/s: %.1f ulps",
                        law.invariantPerS2(), lawAndSpeed[2], ulps));
            }
            // Continuity across K = 0: the solution moves with α, by no more than the change of α is worth.
            MotionPiece p = MotionLaw.of(alpha, beta, gamma).from(80.0);
            double[] speeds = {p.speedAtMps(10.0), p.speedAtMps(300.0), p.distanceAtM(300.0)};
            if (e == 0.0) {
                speedsAtZero = speeds;
            } else if (speedsAtZero != null && Math.abs(e) <= 1e-12) {
                for (int i = 0; i < 3; i++) {
                    assertEquals(speedsAtZero[i], speeds[i], 1e-9 * Math.abs(speeds[i]), "continuous at e = " + e);
                }
            }
        }
    }

    @Test
    void aVanishingQuadraticTermMeetsTheExponentialWithoutLoss() {
        for (double gamma : new double[] {0.0, -1e-30, -1e-20, -1e-15, -1e-12, -1e-9, -1e-6, 1e-20, 1e-12}) {
            double ulps = Math.max(Math.max(againstReference(MotionLaw.of(0.5, -0.01, gamma), 0.0, 1e-6, 1.0, 100.0,
                    300.0), againstReference(MotionLaw.of(0.5, -0.01, gamma), 30.0, 1.0, 300.0)),
                    Math.max(againstReference(MotionLaw.of(-0.5, -0.01, gamma), 60.0, 1.0, 50.0),
                            againstReference(MotionLaw.of(0.5, 0.01, gamma), 10.0, 1.0, 100.0)));
            assertTrue(ulps <= 8.0, "γ = " + gamma + ": " + ulps + " ulps");
        }
        // dv/dt = 0.5 − 0.01·v + γv² tends to the exponential's v = 50·(1 − e^(−0.01t)) as γ → 0.
        double exponential = 50.0 * -Math.expm1(-1.0);
        assertEquals(exponential, MotionLaw.of(0.5, -0.01, 0.0).from(0.0).speedAtMps(100.0), 1e-14);
        assertEquals(exponential, MotionLaw.of(0.5, -0.01, -1e-20).from(0.0).speedAtMps(100.0), 1e-14);
    }

    @Test
    void aVanishingLinearTermMeetsTheConstantAcceleration() {
        for (double beta : new double[] {0.0, 1e-20, 1e-15, 1e-10, -1e-10, -1e-15}) {
            double ulps = Math.max(againstReference(MotionLaw.of(0.5, beta, 0.0), 0.0, 1e-6, 1.0, 300.0),
                    Math.max(againstReference(MotionLaw.of(0.5, beta, -1e-4), 0.0, 1.0, 300.0),
                            againstReference(MotionLaw.of(-0.5, beta, -1e-4), 60.0, 1.0, 100.0)));
            assertTrue(ulps <= 8.0, "β = " + beta + ": " + ulps + " ulps");
        }
        assertEquals(0.25 * 1e4, MotionLaw.of(0.5, 1e-20, 0.0).from(0.0).distanceAtM(100.0), 1e-11);
    }

    @Test
    void shortTimesFromRestKeepTheirRelativeAccuracy() {
        // s = α·t²/2 + α·β·t³/6 + …: a microsecond from rest is 2.5e-13 m, still to the last bits.
        for (MotionLaw law : new MotionLaw[] {MotionLaw.of(0.5, -0.01, -1e-4), MotionLaw.of(0.5, 0.05, -1e-4),
            MotionLaw.of(0.5, 0.0, 0.0), MotionLaw.of(0.5, -0.01, 0.0), MotionLaw.of(-0.5, -0.01, -1e-4).reversed()}) {
            double ulps = againstReference(law, 0.0, 1e-9, 1e-6, 1e-3);
            assertTrue(ulps <= 4.0, law + ": " + ulps + " ulps");
        }
    }

    @Test
    void aRepellingRootLetsTheSpeedRunAwayTowardsTheFarRoot() {
        // f'(v0) > 0: a tractive effort rising with speed faster than the resistance; the nearest root repels
        // and the far one, f(v) = 0 with γ < 0, attracts.
        for (double[] c : new double[][] {{0.1, 0.05, -1e-4, 0.0}, {0.1, 0.05, -1e-4, 10.0}, {-0.1, 0.05, -1e-4, 10.0},
            {0.1, 0.05, -1e-8, 0.0}, {0.01, 0.2, -1e-3, 0.0}, {-0.4, 0.05, -1e-4, 5.0}}) {
            double ulps = againstReference(MotionLaw.of(c[0], c[1], c[2]), c[3], 0.1, 10.0, 30.0, 60.0, 120.0);
            assertTrue(ulps <= 8.0, "law " + c[0] + ", " + c[1] + ", " + c[2] + " from " + c[3] + ": " + ulps);
        }
        MotionPiece p = MotionLaw.of(0.1, 0.05, -1e-4).from(0.0);
        // Roots of 0.1 + 0.05v − 1e-4·v²: (0.05 ± √(0.0025 + 4e-5))/2e-4, the larger attracts.
        assertEquals((0.05 + Math.sqrt(0.0025 + 4e-5)) / 2e-4, p.limitSpeedMps(), 1e-11);
        System.out.printf(Locale.ROOT, "ill-conditioned cases: largest error %.1f ulps%n", worst);
    }
}
