package org.traindyn;

import org.traindyn.physics.CurveResistanceFormula;

/** The curve, gradient and tunnel registered on one track shape, as specific resistances in N/kN. */
final class TrackFeatures {

    private int radiusM;
    private double curvePermille;
    private double gradientPermille;
    private double tunnelPermille;

    void curve(int radius, CurveResistanceFormula formula) {
        formula.checkRadius(radius);
        this.radiusM = radius;
        this.curvePermille = formula.specificResistance(radius);
    }

    void recomputeCurve(CurveResistanceFormula formula) {
        if (radiusM != 0) {
            curve(radiusM, formula);
        }
    }

    void gradient(double permille) {
        this.gradientPermille = permille;
    }

    void tunnel(double permille) {
        this.tunnelPermille = permille;
    }

    /** @return the curve's specific resistance, N/kN */
    double curvePermille() {
        return curvePermille;
    }

    /**
     * @param forward whether the train runs towards the shape's last point
     * @return the gradient felt, N/kN (a climb one way is a fall the other)
     */
    double gradientPermille(boolean forward) {
        return forward ? gradientPermille : -gradientPermille;
    }

    /** @return the tunnel's specific resistance, N/kN */
    double tunnelPermille() {
        return tunnelPermille;
    }
}
