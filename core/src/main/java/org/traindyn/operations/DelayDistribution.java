package org.traindyn.operations;

import java.util.Arrays;
import java.util.Locale;
import org.apache.commons.math3.distribution.ExponentialDistribution;
import org.apache.commons.math3.distribution.LogNormalDistribution;
import org.apache.commons.math3.distribution.RealDistribution;
import org.apache.commons.math3.distribution.UniformRealDistribution;
import org.apache.commons.math3.random.EmpiricalDistribution;
import org.apache.commons.math3.random.RandomGenerator;

/**
 * A distribution of delays in seconds, by Commons Math's name for it: exponential (mean), log-normal
 * (Commons Math's scale and shape: the mean and standard deviation of the delay's natural logarithm),
 * empirical (observed delays, binned and smoothed by Commons Math's {@link EmpiricalDistribution}), uniform
 * (lower and upper bound) or fixed (one value). A draw below 0 s (an empirical distribution's kernel can
 * reach there) counts as 0 s; one above a day as a day. Immutable: each replication makes its own sampler
 * on its own random generator.
 */
public final class DelayDistribution {

    /** The longest delay a draw may give, s: a day. */
    public static final double MAX_DELAY_S = 86_400.0;

    /** The distributions known by name. */
    public enum Kind {
        /** Exponential with a mean. */
        EXPONENTIAL,
        /** Log-normal with scale and shape (of ln of the delay in seconds). */
        LOG_NORMAL,
        /** Empirical from observed values. */
        EMPIRICAL,
        /** Uniform between two bounds. */
        UNIFORM,
        /** Always the same value. */
        FIXED
    }

    private final Kind kind;
    private final double[] parameters;
    private final double[] values;
    private final int bins;

    private DelayDistribution(Kind kind, double[] parameters, double[] values, int bins) {
        this.kind = kind;
        this.parameters = parameters;
        this.values = values;
        this.bins = bins;
    }

    /**
     * An exponential distribution.
     *
     * @param meanS the mean delay, s, &gt; 0
     * @return an exponential distribution
     */
    public static DelayDistribution exponential(double meanS) {
        positive("exponential: meanS", meanS);
        return new DelayDistribution(Kind.EXPONENTIAL, new double[] {meanS}, null, 0);
    }

    /**
     * A log-normal distribution, in Commons Math's parameters.
     *
     * @param scale mean of ln(delay in s)
     * @param shape standard deviation of ln(delay in s), &gt; 0
     * @return a log-normal distribution (median e^scale s)
     */
    public static DelayDistribution logNormal(double scale, double shape) {
        if (!Double.isFinite(scale) || Math.abs(scale) > 20.0) {
            throw new IllegalArgumentException("log-normal: scale must lie between -20 and 20 (e^20 s is 15,000 years),"
                    + " was " + scale);
        }
        positive("log-normal: shape", shape);
        return new DelayDistribution(Kind.LOG_NORMAL, new double[] {scale, shape}, null, 0);
    }

    /**
     * An empirical distribution of observed delays.
     *
     * @param valuesS observed delays, s, at least 2, each 0 – a day
     * @param binCount bins of the empirical distribution, 1 – 1,000
     * @return Commons Math's empirical distribution of the values
     */
    public static DelayDistribution empirical(double[] valuesS, int binCount) {
        if (valuesS.length < 2) {
            throw new IllegalArgumentException("empirical: valuesS needs at least 2 values, found " + valuesS.length);
        }
        for (double v : valuesS) {
            if (!(v >= 0.0 && v <= MAX_DELAY_S)) {
                throw new IllegalArgumentException("empirical: every value must lie between 0 s and 86400 s, found " + v);
            }
        }
        if (binCount < 1 || binCount > 1000) {
            throw new IllegalArgumentException("empirical: bins must lie between 1 and 1000, was " + binCount);
        }
        return new DelayDistribution(Kind.EMPIRICAL, new double[0], valuesS.clone(), binCount);
    }

    /**
     * A uniform distribution.
     *
     * @param lowerS smallest delay, s, &gt;= 0
     * @param upperS largest delay, s, &gt; lowerS
     * @return a uniform distribution
     */
    public static DelayDistribution uniform(double lowerS, double upperS) {
        if (!(lowerS >= 0.0 && upperS > lowerS && upperS <= MAX_DELAY_S)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "uniform: need 0 <= lowerS < upperS <= 86400 s, were %s and %s", lowerS, upperS));
        }
        return new DelayDistribution(Kind.UNIFORM, new double[] {lowerS, upperS}, null, 0);
    }

    /**
     * A fixed delay.
     *
     * @param valueS the delay, s, 0 – a day
     * @return a distribution that always gives it
     */
    public static DelayDistribution fixed(double valueS) {
        if (!(valueS >= 0.0 && valueS <= MAX_DELAY_S)) {
            throw new IllegalArgumentException("fixed: valueS must lie between 0 s and 86400 s, was " + valueS);
        }
        return new DelayDistribution(Kind.FIXED, new double[] {valueS}, null, 0);
    }

    private static void positive(String what, double v) {
        if (!(v > 0.0) || v > MAX_DELAY_S) {
            throw new IllegalArgumentException(String.format(Locale.ROOT, "%s must be > 0 and at most 86400, was %s",
                    what, v));
        }
    }

    /** @return which distribution */
    public Kind kind() {
        return kind;
    }

    /**
     * A sampler drawing from a random generator (one per replication, so that runs repeat).
     *
     * @param random the generator
     * @return draws in seconds, 0 – a day
     */
    public Sampler sampler(RandomGenerator random) {
        RealDistribution d;
        switch (kind) {
            case EXPONENTIAL:
                d = new ExponentialDistribution(random, parameters[0]);
                break;
            case LOG_NORMAL:
                d = new LogNormalDistribution(random, parameters[0], parameters[1]);
                break;
            case EMPIRICAL:
                EmpiricalDistribution e = new EmpiricalDistribution(bins, random);
                e.load(values);
                d = e;
                break;
            case UNIFORM:
                d = new UniformRealDistribution(random, parameters[0], parameters[1]);
                break;
            default:
                double v = parameters[0];
                return () -> v;
        }
        RealDistribution dist = d;
        return () -> Math.max(0.0, Math.min(MAX_DELAY_S, dist.sample()));
    }

    /** Draws delays. */
    public interface Sampler {
        /**
         * Draws one delay.
         *
         * @return a delay, s, 0 – a day
         */
        double sampleS();
    }

    @Override
    public String toString() {
        return kind.name().toLowerCase(Locale.ROOT).replace('_', '-') + Arrays.toString(parameters)
                + (values == null ? "" : " of " + values.length + " values in " + bins + " bins");
    }
}
