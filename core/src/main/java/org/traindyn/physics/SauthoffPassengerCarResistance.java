package org.traindyn.physics;

/**
 * Passenger car resistance after Sauthoff, as railtoolkit/TrainRuns.jl uses it (Wende 2003, p. 153):
 * {@code R = m_w·g·(f0 + f1·v/v00 + f2·((v + Δv)/v00)²)/1000}, Δv = 15 km/h, v00 = 100 km/h.
 */
public final class SauthoffPassengerCarResistance implements VehicleResistance {

    private final double weightKn;
    private final double basePermille;
    private final double rollingPermille;
    private final double airPermille;

    /**
     * @param carMassKg mass of the cars, kg (loaded)
     * @param basePermille f0, N/kN
     * @param rollingPermille f1, N/kN at v = v00
     * @param airPermille f2, N/kN at v + Δv = v00
     */
    public SauthoffPassengerCarResistance(double carMassKg, double basePermille, double rollingPermille,
                                          double airPermille) {
        this.weightKn = Checks.positive("car mass (kg)", carMassKg) * PhysicalConstants.STANDARD_GRAVITY / 1000.0;
        this.basePermille = Checks.notNegative("car base_resistance (permille)", basePermille);
        this.rollingPermille = Checks.notNegative("car rolling_resistance (permille)", rollingPermille);
        this.airPermille = Checks.notNegative("car air_resistance (permille)", airPermille);
    }

    @Override
    public double forceN(double speedMps) {
        double x = speedMps / WendeTractionUnitResistance.REFERENCE_SPEED_MPS;
        double y = (speedMps + WendeTractionUnitResistance.HEAD_WIND_MPS) / WendeTractionUnitResistance.REFERENCE_SPEED_MPS;
        return weightKn * (basePermille + rollingPermille * x + airPermille * y * y);
    }

    @Override
    public double[] davisCoefficients() {
        double v00 = WendeTractionUnitResistance.REFERENCE_SPEED_MPS;
        double dv = WendeTractionUnitResistance.HEAD_WIND_MPS;
        double air = weightKn * airPermille / (v00 * v00);
        return new double[] {weightKn * basePermille + air * dv * dv, weightKn * rollingPermille / v00 + 2.0 * air * dv,
            air};
    }
}
