package org.traindyn.physics;

/** The specific resistance of a curve as a function of its radius (paper eq. 15). */
public interface CurveResistanceFormula {

    /**
     * Specific curve resistance.
     *
     * @param radiusM curve radius, m, above the formula's singular radius
     * @return specific resistance, N/kN, not negative
     */
    double specificResistance(double radiusM);

    /**
     * Refuses a radius the formula cannot take.
     *
     * @param radiusM curve radius, m
     * @throws IllegalArgumentException naming the radius and the limit
     */
    void checkRadius(double radiusM);
}
