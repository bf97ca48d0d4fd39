package org.traindyn.physics.motion;

/**
 * The functions the closed forms are written in, each evaluated without the cancellation its naive formula
 * suffers near zero: {@code log1p(x)/x}, {@code (log1p(y) − y)/y²}, {@code (x − sin x)/x³}. Pure, allocation-free.
 */
final class Remainders {

    /** Below this |y| the second remainder of log1p is summed as a series, above it taken from log1p itself. */
    private static final double LOG_SERIES_BOUND = 0.25;
    /** Below this x, (x − sin x)/x³ is summed as a series. */
    private static final double SIN_SERIES_BOUND = 1.0;

    /** Where log(1 + y) and exp(x) − 1 are as exact as log1p and expm1 (to about 2 ulps) and twice as fast. */
    private static final double DIRECT_BOUND = 0.5;

    private Remainders() {
    }

    /**
     * log(1 + y), from the intrinsic log where 1 + y is far from 1 (exact for y ≤ −1/2 by Sterbenz' lemma,
     * rounded by half an ulp of at least 1.5 above), from log1p near 0.
     *
     * @param y the argument, &gt; −1
     * @return log1p(y)
     */
    static double log1p(double y) {
        return Math.abs(y) < DIRECT_BOUND ? Math.log1p(y) : Math.log(1.0 + y);
    }

    /**
     * e^x − 1, from the intrinsic exp where the subtraction loses at most 1.5 bits, from expm1 near 0.
     *
     * @param x the argument
     * @return expm1(x)
     */
    static double expm1(double x) {
        return Math.abs(x) < DIRECT_BOUND ? Math.expm1(x) : Math.exp(x) - 1.0;
    }

    /**
     * {@code log1p(x)/x}, 1 at 0 (log1p is accurate near 0, so the quotient is).
     *
     * @param x the argument, &gt; −1 (−1 gives +∞)
     * @return the quotient
     */
    static double log1pOverX(double x) {
        return x == 0.0 ? 1.0 : log1p(x) / x;
    }

    /**
     * {@code (log1p(y) − y)/y²}, −1/2 at 0, negative everywhere.
     *
     * @param y the argument, &gt; −1
     * @return the remainder
     */
    static double log1pSecond(double y) {
        if (Math.abs(y) < LOG_SERIES_BOUND) {
            return log1pSecondSeries(y);
        }
        return (log1p(y) - y) / (y * y);
    }

    /**
     * {@code (log1p(y) − y)/y²} when log1p(y) is known already (a time, as log1p(λφ) = λt).
     *
     * @param y the argument, &gt; −1
     * @param log1pY log1p(y)
     * @return the remainder
     */
    static double log1pSecond(double y, double log1pY) {
        if (Math.abs(y) < LOG_SERIES_BOUND) {
            return log1pSecondSeries(y);
        }
        return (log1pY - y) / (y * y);
    }

    /**
     * With z = y/(2 + y), log1p(y) = 2·atanh(z) = 2(z + z³/3 + z⁵/5 + …) and 2z − y = −y²/(2 + y), so
     * (log1p(y) − y)/y² = −1/(2 + y) + 2y/(2 + y)³·(1/3 + z²/5 + z⁴/7 + …), with z² ≤ 0.021 for |y| &lt; 1/4.
     */
    private static double log1pSecondSeries(double y) {
        double d = 1.0 / (2.0 + y);
        double z = y * d;
        double w = z * z;
        double p = 1.0 / 3.0 + w * (1.0 / 5.0 + w * (1.0 / 7.0 + w * (1.0 / 9.0 + w * (1.0 / 11.0
                + w * (1.0 / 13.0 + w * (1.0 / 15.0 + w * (1.0 / 17.0 + w * (1.0 / 19.0))))))));
        return -d + 2.0 * y * d * d * d * p;
    }

    /**
     * {@code (x − sin x)/x³}, 1/6 at 0.
     *
     * @param x the argument, not negative
     * @param sinX sin x
     * @return the remainder
     */
    static double sinRemainder(double x, double sinX) {
        if (x < SIN_SERIES_BOUND) {
            // Σ (−1)^k x^(2k)/(2k+3)!, the last term kept 1/21! ≈ 2e-20 at x = 1.
            double w = x * x;
            return 1.0 / 6.0 - w * (1.0 / 120.0 - w * (1.0 / 5040.0 - w * (1.0 / 362880.0 - w * (1.0 / 39916800.0
                    - w * (1.0 / 6227020800.0 - w * (1.0 / 1307674368000.0 - w * (1.0 / 355687428096000.0
                    - w * (1.0 / 121645100408832000.0 - w * (1.0 / 51090942171709440000.0)))))))));
        }
        return (x - sinX) / (x * x * x);
    }
}
