package org.traindyn.physics;

import java.util.Locale;

/**
 * Röckl's curve resistance {@code o = a / (R − b)} N/kN, with one pair of coefficients for wide
 * curves and another for tight ones. Standard-gauge defaults (DESIGN.md §2; Röckl as given in Wende
 * 2003): {@code 650/(R − 55)} for R ≥ 300 m and {@code 500/(R − 30)} below.
 */
public final class RocklCurveResistance implements CurveResistanceFormula {

    private static final RocklCurveResistance STANDARD_GAUGE = new RocklCurveResistance(650, 55, 500, 30, 300);

    private final double wideA;
    private final double wideB;
    private final double tightA;
    private final double tightB;
    private final double thresholdRadiusM;

    private RocklCurveResistance(double wideA, double wideB, double tightA, double tightB, double thresholdRadiusM) {
        this.wideA = wideA;
        this.wideB = wideB;
        this.tightA = tightA;
        this.tightB = tightB;
        this.thresholdRadiusM = thresholdRadiusM;
    }

    /** @return Röckl's formula for standard gauge (1435 mm) */
    public static RocklCurveResistance standardGauge() {
        return STANDARD_GAUGE;
    }

    /**
     * A single formula {@code a/(R − b)} for every radius (e.g. metre gauge: 400/(R − 20)).
     *
     * @param aPermilleM numerator a, N/kN·m, > 0
     * @param bM singular radius b, m, not negative
     * @return the formula
     */
    public static RocklCurveResistance of(double aPermilleM, double bM) {
        Checks.positive("curve formula a (N/kN*m)", aPermilleM);
        Checks.notNegative("curve formula b (m)", bM);
        return new RocklCurveResistance(aPermilleM, bM, aPermilleM, bM, 0.0);
    }

    /**
     * Two formulas split at a threshold radius.
     *
     * @param wideA a for R ≥ threshold, N/kN·m
     * @param wideB b for R ≥ threshold, m
     * @param tightA a for R below the threshold, N/kN·m
     * @param tightB b for R below the threshold, m
     * @param thresholdRadiusM the radius where the formulas change, m
     * @return the formula
     */
    public static RocklCurveResistance of(double wideA, double wideB, double tightA, double tightB, double thresholdRadiusM) {
        Checks.positive("curve formula wide a (N/kN*m)", wideA);
        Checks.notNegative("curve formula wide b (m)", wideB);
        Checks.positive("curve formula tight a (N/kN*m)", tightA);
        Checks.notNegative("curve formula tight b (m)", tightB);
        Checks.notNegative("curve formula threshold radius (m)", thresholdRadiusM);
        if (thresholdRadiusM > 0 && thresholdRadiusM <= wideB) {
            throw new IllegalArgumentException("curve formula threshold radius must exceed wide b " + wideB
                    + " m, was " + thresholdRadiusM);
        }
        return new RocklCurveResistance(wideA, wideB, tightA, tightB, thresholdRadiusM);
    }

    @Override
    public void checkRadius(double radiusM) {
        boolean wide = radiusM >= thresholdRadiusM;
        double b = wide ? wideB : tightB;
        if (!(radiusM > b) || Double.isInfinite(radiusM)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "curve radius must be finite and > %.1f m (the formula's b), was %s m", b, radiusM));
        }
    }

    @Override
    public double specificResistance(double radiusM) {
        checkRadius(radiusM);
        return radiusM >= thresholdRadiusM ? wideA / (radiusM - wideB) : tightA / (radiusM - tightB);
    }
}
