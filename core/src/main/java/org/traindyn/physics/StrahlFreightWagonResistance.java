package org.traindyn.physics;

/**
 * Freight wagon resistance after Strahl, as railtoolkit/TrainRuns.jl uses it (Wende 2003, p. 153):
 * {@code R = m_w·g·(f0 + f2·(v/v00)²)/1000}, v00 = 100 km/h.
 */
public final class StrahlFreightWagonResistance implements VehicleResistance {

    private final double weightKn;
    private final double basePermille;
    private final double airPermille;

    /**
     * @param wagonMassKg mass of the wagons, kg (loaded)
     * @param basePermille f0, N/kN
     * @param airPermille f2, N/kN at v = v00
     */
    public StrahlFreightWagonResistance(double wagonMassKg, double basePermille, double airPermille) {
        this.weightKn = Checks.positive("wagon mass (kg)", wagonMassKg) * PhysicalConstants.STANDARD_GRAVITY / 1000.0;
        this.basePermille = Checks.notNegative("wagon base_resistance (permille)", basePermille);
        this.airPermille = Checks.notNegative("wagon air_resistance (permille)", airPermille);
    }

    @Override
    public double forceN(double speedMps) {
        double x = speedMps / WendeTractionUnitResistance.REFERENCE_SPEED_MPS;
        return weightKn * (basePermille + airPermille * x * x);
    }

    @Override
    public double[] davisCoefficients() {
        double v00 = WendeTractionUnitResistance.REFERENCE_SPEED_MPS;
        return new double[] {weightKn * basePermille, 0.0, weightKn * airPermille / (v00 * v00)};
    }
}
