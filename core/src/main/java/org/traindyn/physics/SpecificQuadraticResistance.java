package org.traindyn.physics;

/**
 * The paper's vehicle resistance (eq. 10): a specific force {@code o = a + b·v + c·v²} in N/kN with
 * v in km/h, applied to the vehicle's weight: {@code R = o · m · g / 1000}.
 */
public final class SpecificQuadraticResistance implements VehicleResistance {

    private final double weightKn;
    private final double aPermille;
    private final double bPermillePerKmh;
    private final double cPermillePerKmh2;

    /**
     * @param massKg mass the coefficients apply to, kg, > 0
     * @param aPermille constant term, N/kN
     * @param bPermillePerKmh linear term, N/kN per km/h
     * @param cPermillePerKmh2 quadratic term, N/kN per (km/h)²
     */
    public SpecificQuadraticResistance(double massKg, double aPermille, double bPermillePerKmh, double cPermillePerKmh2) {
        this.weightKn = Checks.positive("resistance mass (kg)", massKg) * PhysicalConstants.STANDARD_GRAVITY / 1000.0;
        this.aPermille = Checks.notNegative("resistance a (N/kN)", aPermille);
        this.bPermillePerKmh = Checks.finite("resistance b (N/kN per km/h)", bPermillePerKmh);
        this.cPermillePerKmh2 = Checks.notNegative("resistance c (N/kN per (km/h)^2)", cPermillePerKmh2);
    }

    @Override
    public double forceN(double speedMps) {
        double v = speedMps * PhysicalConstants.KMH_PER_MPS;
        return weightKn * (aPermille + v * (bPermillePerKmh + v * cPermillePerKmh2));
    }

    @Override
    public double[] davisCoefficients() {
        double k = PhysicalConstants.KMH_PER_MPS;
        return new double[] {weightKn * aPermille, weightKn * bPermillePerKmh * k, weightKn * cPermillePerKmh2 * k * k};
    }
}
