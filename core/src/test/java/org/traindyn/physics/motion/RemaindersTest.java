package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * The remainders the closed forms are written in, against their definitions evaluated in 40-digit decimal
 * arithmetic (log1p(y) = 2·atanh(y/(2 + y)) and sin x by their series), across the switch between series and
 * direct formula.
 */
class RemaindersTest {

    private static final MathContext MC = new MathContext(40);
    private static final BigDecimal TINY = new BigDecimal("1e-45");

    private static BigDecimal log1p(double y) {
        BigDecimal by = new BigDecimal(y);
        BigDecimal z = by.divide(by.add(BigDecimal.valueOf(2)), MC);
        BigDecimal zz = z.multiply(z, MC);
        BigDecimal power = z;
        BigDecimal sum = BigDecimal.ZERO;
        for (int k = 0; power.abs().compareTo(TINY) > 0; k++) {
            sum = sum.add(power.divide(BigDecimal.valueOf(2 * k + 1), MC), MC);
            power = power.multiply(zz, MC);
        }
        return sum.multiply(BigDecimal.valueOf(2), MC);
    }

    private static BigDecimal sin(double x) {
        BigDecimal bx = new BigDecimal(x);
        BigDecimal xx = bx.multiply(bx, MC);
        BigDecimal term = bx;
        BigDecimal sum = BigDecimal.ZERO;
        for (int k = 1; term.abs().compareTo(TINY) > 0; k += 2) {
            sum = sum.add(term, MC);
            term = term.multiply(xx, MC).divide(BigDecimal.valueOf(-(long) (k + 1) * (k + 2)), MC);
        }
        return sum;
    }

    private static double ulps(double actual, BigDecimal exact) {
        double e = exact.doubleValue();
        return Math.abs(new BigDecimal(actual).subtract(exact, MC).doubleValue()) / Math.ulp(e);
    }

    @Test
    void theSecondRemainderOfLog1pKeepsItsDigitsOnBothSidesOfTheSeries() {
        double worst = 0.0;
        for (double y = -0.95; y < 4.0; y += 0.0123) {
            for (double x : new double[] {y, 0.25 * Math.signum(y) * (1 + 1e-9), 0.25 * Math.signum(y) * (1 - 1e-9), 1e-9 * y}) {
                if (x == 0.0) {
                    continue;
                }
                BigDecimal by = new BigDecimal(x);
                BigDecimal exact = log1p(x).subtract(by, MC).divide(by.multiply(by, MC), MC);
                worst = Math.max(worst, ulps(Remainders.log1pSecond(x), exact));
            }
        }
        System.out.printf(Locale.ROOT, "(log1p(y) − y)/y²: largest error %.1f ulps%n", worst);
        assertTrue(worst <= 8.0, "within 8 ulps: " + worst);
        assertEquals(-0.5, Remainders.log1pSecond(0.0));
        assertEquals(Double.NEGATIVE_INFINITY, Remainders.log1pSecond(-1.0));
    }

    @Test
    void theRemainderOfTheSineKeepsItsDigitsOnBothSidesOfTheSeries() {
        double worst = 0.0;
        for (double x = 1e-6; x < 3.3; x *= 1.05) {
            BigDecimal bx = new BigDecimal(x);
            BigDecimal exact = bx.subtract(sin(x), MC).divide(bx.multiply(bx, MC).multiply(bx, MC), MC);
            worst = Math.max(worst, ulps(Remainders.sinRemainder(x, Math.sin(x)), exact));
        }
        System.out.printf(Locale.ROOT, "(x − sin x)/x³: largest error %.1f ulps%n", worst);
        assertTrue(worst <= 8.0, "within 8 ulps: " + worst);
        assertEquals(1.0 / 6.0, Remainders.sinRemainder(0.0, 0.0));
    }

    @Test
    void log1pOverXIsOneAtZeroAndInfiniteAtMinusOne() {
        assertEquals(1.0, Remainders.log1pOverX(0.0));
        assertEquals(Double.POSITIVE_INFINITY, Remainders.log1pOverX(-1.0));
        assertTrue(ulps(Remainders.log1pOverX(0.3), log1p(0.3).divide(new BigDecimal(0.3), MC)) <= 2.0);
    }

    private static BigDecimal expm1(double x) {
        BigDecimal bx = new BigDecimal(x);
        BigDecimal term = bx;
        BigDecimal sum = BigDecimal.ZERO;
        BigDecimal small = TINY.multiply(bx.abs(), MC);
        for (int k = 2; term.abs().compareTo(small) > 0; k++) {
            sum = sum.add(term, MC);
            term = term.multiply(bx, MC).divide(BigDecimal.valueOf(k), MC);
        }
        return sum;
    }

    /** log1p(y) = 2·atanh(y/(2 + y)) to 40 digits relative to y, however small. */
    private static BigDecimal log1pRelative(double y) {
        BigDecimal by = new BigDecimal(y);
        BigDecimal z = by.divide(by.add(BigDecimal.valueOf(2)), MC);
        BigDecimal zz = z.multiply(z, MC);
        BigDecimal power = z;
        BigDecimal sum = BigDecimal.ZERO;
        BigDecimal small = TINY.multiply(z.abs(), MC);
        for (int k = 0; power.abs().compareTo(small) > 0; k++) {
            sum = sum.add(power.divide(BigDecimal.valueOf(2 * k + 1), MC), MC);
            power = power.multiply(zz, MC);
        }
        return sum.multiply(BigDecimal.valueOf(2), MC);
    }

    @Test
    void log1pAndExpm1KeepTheirDigitsOnBothSidesOfTheirSeries() {
        // Series below |y| = 1/4 (log1p) and |x| = 1/2 (expm1), the library's functions or the intrinsic log and
        // exp above: checked on a grid, at both sides of each switch, and from 1e-300 up.
        double worstLog = 0.0;
        double worstExp = 0.0;
        java.util.List<Double> xs = new java.util.ArrayList<>();
        for (double y = -0.95; y < 4.0; y += 0.00123) {
            xs.add(y);
        }
        for (double b : new double[] {0.25, 0.5}) {
            for (double sign : new double[] {-1.0, 1.0}) {
                xs.add(sign * b * (1 + 1e-12));
                xs.add(sign * b * (1 - 1e-12));
                xs.add(sign * Math.nextDown(b));
            }
        }
        for (double x = 1e-300; x < 0.5; x *= 1.7) {
            xs.add(x);
            xs.add(-x);
        }
        for (double x : xs) {
            if (x == 0.0) {
                continue;
            }
            worstLog = Math.max(worstLog, ulps(Remainders.log1p(x), log1pRelative(x)));
            if (Math.abs(x) < 3.0) {
                worstExp = Math.max(worstExp, ulps(Remainders.expm1(x), expm1(x)));
            }
        }
        System.out.printf(Locale.ROOT, "log1p: largest error %.2f ulps; expm1: %.2f ulps%n", worstLog, worstExp);
        assertTrue(worstLog <= 2.0, "log1p within 2 ulps: " + worstLog);
        assertTrue(worstExp <= 1.5, "expm1 within 1.5 ulps: " + worstExp);
        assertEquals(0.0, Remainders.log1p(0.0));
        assertEquals(-0.0, Remainders.log1p(-0.0));
        assertEquals(-0.0, Remainders.expm1(-0.0));
        assertEquals(Double.NEGATIVE_INFINITY, Remainders.log1p(-1.0));
    }
}
