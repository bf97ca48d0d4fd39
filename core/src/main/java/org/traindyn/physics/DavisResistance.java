package org.traindyn.physics;

/** Davis' formula in absolute units, as OSRD uses it: {@code R = A + B·v + C·v²}, N with v in m/s. */
public final class DavisResistance implements VehicleResistance {

    private final double aN;
    private final double bNsPerM;
    private final double cNs2PerM2;

    /**
     * @param aN constant term, N, not negative
     * @param bNsPerM linear term, N·s/m
     * @param cNs2PerM2 quadratic term, N·s²/m², not negative
     */
    public DavisResistance(double aN, double bNsPerM, double cNs2PerM2) {
        this.aN = Checks.notNegative("davis A (N)", aN);
        this.bNsPerM = Checks.finite("davis B (N*s/m)", bNsPerM);
        this.cNs2PerM2 = Checks.notNegative("davis C (N*s^2/m^2)", cNs2PerM2);
    }

    @Override
    public double forceN(double speedMps) {
        return aN + speedMps * (bNsPerM + speedMps * cNs2PerM2);
    }

    @Override
    public double[] davisCoefficients() {
        return new double[] {aN, bNsPerM, cNs2PerM2};
    }
}
