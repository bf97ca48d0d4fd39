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
}
