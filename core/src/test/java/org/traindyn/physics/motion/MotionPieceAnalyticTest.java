package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/**
 * The closed forms against the textbook solutions of special laws (each solved by hand, named in the test):
 * constant force, force against linear resistance, against quadratic resistance, braking with quadratic
 * resistance, a double root, exponential growth, a root at rest. Tolerances are a few ulps of the quantity.
 */
class MotionPieceAnalyticTest {

    private static void close(double expected, double actual, double ulps, String what) {
        assertEquals(expected, actual, ulps * Math.ulp(Math.abs(expected)) + Double.MIN_NORMAL, what);
    }

    @Test
    void aConstantForceGivesUniformAcceleration() {
        // v = v0 + a·t, s = v0·t + a·t²/2.
        MotionPiece p = MotionLaw.constantAcceleration(0.8).from(5.0);
        close(5.0 + 0.8 * 12.5, p.speedAtMps(12.5), 1, "v(12.5 s)");
        close(5.0 * 12.5 + 0.4 * 12.5 * 12.5, p.distanceAtM(12.5), 1, "s(12.5 s)");
        close(20.0 / 0.8, p.timeToSpeedS(25.0), 1, "t(25 m/s)");
        close((25.0 * 25.0 - 25.0) / 1.6, p.distanceToSpeedM(25.0), 2, "s(25 m/s)");
        int[] iterations = new int[1];
        close(12.5, p.solveTimeToDistance(5.0 * 12.5 + 0.4 * 12.5 * 12.5, iterations), 2, "t(s)");
        assertEquals(0, iterations[0], "a quadratic solved in closed form, no iteration");
        assertEquals(Double.POSITIVE_INFINITY, p.timeToSpeedS(4.0), "a lower speed is never reached");
        assertEquals(Double.POSITIVE_INFINITY, p.limitSpeedMps());
    }

    @Test
    void aConstantDecelerationStopsAfterTheSquareOfTheSpeedOverTwiceTheDeceleration() {
        // 30 m/s at 0.5 m/s²: 60 s and v²/(2b) = 900 m, then standing.
        MotionPiece p = MotionLaw.constantAcceleration(-0.5).from(30.0);
        close(60.0, p.haltTimeS(), 1, "halt time");
        close(900.0, p.haltDistanceM(), 1, "braking distance");
        close(900.0, p.distanceToSpeedM(0.0), 1, "distance to 0 m/s");
        assertEquals(0.0, p.speedAtMps(60.0));
        assertEquals(0.0, p.speedAtMps(100.0), "the speed never goes negative");
        assertEquals(900.0, p.distanceAtM(100.0), "the train stands at its halt");
        assertEquals(0.0, p.accelerationAtMps2(100.0));
        close(30.0 * 20.0 - 0.25 * 400.0, p.distanceAtM(20.0), 1, "s(20 s)");
        assertEquals(Double.POSITIVE_INFINITY, p.timeToDistanceS(900.5), "no farther than the halt");
        assertEquals(60.0, p.timeToDistanceS(900.0), 1e-12);
    }

    @Test
    void aForceAgainstALinearResistanceApproachesItsBalancingSpeedExponentially() {
        // dv/dt = a − k·v: v = a/k + (v0 − a/k)·e^(−kt), s = (a/k)·t + (v0 − a/k)·(1 − e^(−kt))/k.
        double a = 0.6;
        double k = 0.02;
        double vb = a / k;
        MotionPiece p = MotionLaw.of(a, -k, 0.0).from(4.0);
        for (double t : new double[] {0.5, 10.0, 100.0, 1000.0}) {
            close(vb + (4.0 - vb) * Math.exp(-k * t), p.speedAtMps(t), 2, "v at " + t + " s");
            close(vb * t + (4.0 - vb) * -Math.expm1(-k * t) / k, p.distanceAtM(t), 4, "s at " + t + " s");
        }
        close(Math.log((4.0 - vb) / (20.0 - vb)) / k, p.timeToSpeedS(20.0), 2, "t(20 m/s)");
        assertEquals(Double.POSITIVE_INFINITY, p.timeToSpeedS(vb), "the balancing speed is approached, not reached");
        assertEquals(Double.POSITIVE_INFINITY, p.distanceToSpeedM(vb));
        assertEquals(Double.POSITIVE_INFINITY, p.timeToSpeedS(31.0), "nor anything beyond it");
        close(vb, p.limitSpeedMps(), 1, "limit speed");
    }

    @Test
    void aForceAgainstAQuadraticResistanceFollowsAHyperbolicTangentFromRest() {
        // dv/dt = a − c·v² from rest: v = V·tanh(t·√(ac)), V = √(a/c); s = ln cosh(t·√(ac))/c;
        // t(v) = atanh(v/V)/√(ac), s(v) = −ln(1 − v²/V²)/(2c).
        double a = 0.5;
        double c = 2e-4;
        double vb = Math.sqrt(a / c);
        double rate = Math.sqrt(a * c);
        MotionPiece p = MotionLaw.of(a, 0.0, -c).from(0.0);
        for (double t : new double[] {1e-3, 1.0, 30.0, 300.0}) {
            close(vb * Math.tanh(rate * t), p.speedAtMps(t), 2, "v at " + t + " s");
            double half = Math.sinh(0.5 * rate * t);
            close(Math.log1p(2.0 * half * half) / c, p.distanceAtM(t), 16, "s at " + t + " s");
        }
        close(0.5 * Math.log((1 + 0.9) / (1 - 0.9)) / rate, p.timeToSpeedS(0.9 * vb), 2, "t(0.9 V)");
        close(-Math.log1p(-0.81) / (2 * c), p.distanceToSpeedM(0.9 * vb), 4, "s(0.9 V)");
        assertEquals(Double.POSITIVE_INFINITY, p.timeToSpeedS(vb));
    }

    @Test
    void brakingAgainstAQuadraticResistanceStopsAtTheArctangent() {
        // dv/dt = −a − c·v²: halt after atan(v0/V)/√(ac), over ln(1 + v0²/V²)/(2c), V = √(a/c).
        double a = 0.7;
        double c = 1e-4;
        double v0 = 80.0;
        double vb = Math.sqrt(a / c);
        MotionPiece p = MotionLaw.of(-a, 0.0, -c).from(v0);
        close(Math.atan(v0 / vb) / Math.sqrt(a * c), p.haltTimeS(), 2, "halt time");
        close(Math.log1p(v0 * v0 / (vb * vb)) / (2 * c), p.haltDistanceM(), 4, "braking distance");
        double t = 20.0;
        // v(t) = V·tan(atan(v0/V) − √(ac)·t).
        close(vb * Math.tan(Math.atan(v0 / vb) - Math.sqrt(a * c) * t), p.speedAtMps(t), 4, "v(20 s)");
        assertEquals(0.0, p.limitSpeedMps());
    }

    @Test
    void aDoubleRootIsApproachedHyperbolically() {
        // dv/dt = −c·(v − r)²: v = r + w0/(1 + c·w0·t), s = r·t + ln(1 + c·w0·t)/c, w0 = v0 − r; with
        // c = 2^−10 and r = 16, α = −c·r², β = 2cr and γ = −c are exact, and so is K = αγ − β²/4 = 0.
        double c = 1.0 / 1024.0;
        double r = 16.0;
        double w0 = 15.0;
        MotionPiece p = MotionLaw.of(-c * r * r, 2 * c * r, -c).from(r + w0);
        assertEquals(0.0, p.law().invariantPerS2(), "K = αγ − β²/4 = 0");
        for (double t : new double[] {0.1, 10.0, 1000.0}) {
            close(r + w0 / (1 + c * w0 * t), p.speedAtMps(t), 4, "v at " + t + " s");
            close(r * t + Math.log1p(c * w0 * t) / c, p.distanceAtM(t), 8, "s at " + t + " s");
        }
        assertEquals(Double.POSITIVE_INFINITY, p.timeToSpeedS(r));
    }

    @Test
    void aRisingEffortGrowsTheSpeedExponentially() {
        // dv/dt = a + k·v (k > 0): v = (v0 + a/k)·e^(kt) − a/k.
        MotionPiece p = MotionLaw.of(0.2, 0.05, 0.0).from(1.0);
        for (double t : new double[] {0.1, 10.0, 60.0}) {
            close((1.0 + 4.0) * Math.exp(0.05 * t) - 4.0, p.speedAtMps(t), 4, "v at " + t + " s");
            close(5.0 * Math.expm1(0.05 * t) / 0.05 - 4.0 * t, p.distanceAtM(t), 8, "s at " + t + " s");
        }
    }

    @Test
    void aTrainSlowedInProportionToItsSpeedCoastsAFiniteDistanceInInfiniteTime() {
        // dv/dt = −k·v: v = v0·e^(−kt), s(∞) = v0/k.
        MotionPiece p = MotionLaw.of(0.0, -0.01, 0.0).from(10.0);
        assertEquals(Double.POSITIVE_INFINITY, p.timeToSpeedS(0.0));
        close(1000.0, p.distanceToSpeedM(0.0), 2, "distance to rest");
        close(Math.log(2.0) / 0.01, p.timeToDistanceS(500.0), 4, "half way");
        assertEquals(Double.POSITIVE_INFINITY, p.timeToDistanceS(1000.5), "never beyond v0/k");
    }

    @Test
    void aTrainThatCannotStartStandsAndOneInBalanceHoldsItsSpeed() {
        MotionPiece standing = MotionLaw.of(-0.1, 0.0, -1e-4).from(0.0);
        assertEquals(0.0, standing.haltTimeS());
        assertEquals(0.0, standing.speedAtMps(10.0));
        assertEquals(0.0, standing.distanceAtM(10.0));
        assertEquals(Double.POSITIVE_INFINITY, standing.timeToDistanceS(1.0));
        MotionPiece balanced = MotionLaw.of(0.25, 0.0, -1e-4).from(50.0);
        assertEquals(50.0, balanced.speedAtMps(100.0));
        assertEquals(5000.0, balanced.distanceAtM(100.0), 1e-11);
        assertEquals(100.0, balanced.timeToDistanceS(5000.0), 1e-13);
        assertEquals(Double.POSITIVE_INFINITY, balanced.timeToSpeedS(49.0));
        MotionPiece holding = MotionLaw.holding().from(12.0);
        assertEquals(12.0 * 3600.0, holding.distanceAtM(3600.0));
    }

    @Test
    void badInputsAreRefusedWithTheirValue() {
        MotionLaw law = MotionLaw.of(0.5, -0.01, -1e-4);
        assertTrue(assertThrows(IllegalArgumentException.class, () -> law.from(-1.0)).getMessage().contains("-1.0"));
        assertThrows(IllegalArgumentException.class, () -> law.from(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> MotionLaw.of(Double.NaN, 0, 0));
        assertThrows(IllegalArgumentException.class, () -> MotionLaw.of(0, Double.POSITIVE_INFINITY, 0));
        assertThrows(IllegalArgumentException.class, () -> law.withSpeedBand(10.0, 5.0));
        MotionPiece p = law.from(10.0);
        assertThrows(IllegalArgumentException.class, () -> p.speedAtMps(-1.0));
        assertThrows(IllegalArgumentException.class, () -> p.distanceAtM(Double.NaN));
        assertThrows(IllegalArgumentException.class, () -> p.timeToSpeedS(-0.5));
        assertThrows(IllegalArgumentException.class, () -> p.timeToDistanceS(-0.5));
    }
}
