package org.traindyn.physics.motion;

/**
 * Double-double arithmetic (a value as the unevaluated sum hi + lo of two doubles, about 32 digits), after
 * Dekker (1971) and Knuth's two-sum: enough for a reference solution that checks closed forms to a few ulps.
 * Each operation returns a new {hi, lo}; for tests only.
 */
final class DoubleDouble {

    private DoubleDouble() {
    }

    static double[] add(double ah, double al, double bh, double bl) {
        double s = ah + bh;
        double bb = s - ah;
        double e = (ah - (s - bb)) + (bh - bb) + al + bl;
        return normalize(s, e);
    }

    static double[] sub(double ah, double al, double bh, double bl) {
        return add(ah, al, -bh, -bl);
    }

    static double[] mul(double ah, double al, double bh, double bl) {
        double p = ah * bh;
        double e = Math.fma(ah, bh, -p) + ah * bl + al * bh;
        return normalize(p, e);
    }

    static double[] mulD(double ah, double al, double b) {
        double p = ah * b;
        double e = Math.fma(ah, b, -p) + al * b;
        return normalize(p, e);
    }

    static double[] divD(double ah, double al, double b) {
        double q = ah / b;
        double p = q * b;
        double pe = Math.fma(q, b, -p);
        double r = (ah - p - pe + al) / b;
        return normalize(q, r);
    }

    private static double[] normalize(double s, double e) {
        double hi = s + e;
        return new double[] {hi, e - (hi - s)};
    }
}
