package org.traindyn.physics;

/**
 * Traction unit resistance after Wende (2003, p. 151), as railtoolkit/TrainRuns.jl uses it:
 * {@code R = g·(f_td0·m_td + f_tc0·m_tc)/1000 + f_t2/1000·m_t·g·((v + Δv)/v00)²}, with Δv = 15 km/h
 * head wind and v00 = 100 km/h.
 */
public final class WendeTractionUnitResistance implements VehicleResistance {

    /** Head-wind allowance Δv, m/s (15 km/h). */
    public static final double HEAD_WIND_MPS = 15.0 / PhysicalConstants.KMH_PER_MPS;
    /** Reference speed v00, m/s (100 km/h). */
    public static final double REFERENCE_SPEED_MPS = 100.0 / PhysicalConstants.KMH_PER_MPS;

    private final double constantN;
    private final double airN;

    /**
     * @param drivenMassKg mass on driven axles m_td, kg
     * @param carryingMassKg mass on carrying axles m_tc, kg
     * @param drivenPermille f_td0, N/kN
     * @param carryingPermille f_tc0, N/kN
     * @param airPermille f_t2, N/kN at v + Δv = v00
     */
    public WendeTractionUnitResistance(double drivenMassKg, double carryingMassKg, double drivenPermille,
                                       double carryingPermille, double airPermille) {
        double g = PhysicalConstants.STANDARD_GRAVITY;
        double md = Checks.notNegative("traction unit driven mass (kg)", drivenMassKg);
        double mc = Checks.notNegative("traction unit carrying mass (kg)", carryingMassKg);
        Checks.positive("traction unit mass (kg)", md + mc);
        this.constantN = g * (Checks.notNegative("base_resistance (permille)", drivenPermille) * md
                + Checks.notNegative("rolling_resistance (permille)", carryingPermille) * mc) / 1000.0;
        this.airN = Checks.notNegative("air_resistance (permille)", airPermille) / 1000.0 * (md + mc) * g;
    }

    @Override
    public double forceN(double speedMps) {
        double x = (speedMps + HEAD_WIND_MPS) / REFERENCE_SPEED_MPS;
        return constantN + airN * x * x;
    }

    @Override
    public double[] davisCoefficients() {
        // airN·((v + Δv)/v00)² expanded.
        double k = airN / (REFERENCE_SPEED_MPS * REFERENCE_SPEED_MPS);
        return new double[] {constantN + k * HEAD_WIND_MPS * HEAD_WIND_MPS, 2.0 * k * HEAD_WIND_MPS, k};
    }
}
