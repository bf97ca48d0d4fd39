package org.traindyn.physics;

/**
 * Caps a tractive-effort characteristic by wheel–rail adhesion after Curtius and Kniffler:
 * {@code μ(v) = 0.161 + 7.5 / (v + 44)} with v in km/h, so {@code F ≤ μ(v) · m_adh · g}.
 * Source: Curtius, Kniffler (1950), as given in Wende, Fahrdynamik des Schienenverkehrs (2003).
 */
public final class CurtiusKnifflerAdhesion implements TractiveEffort {

    private final TractiveEffort traction;
    private final double adhesionWeightN;

    /**
     * @param traction the characteristic to cap
     * @param adhesionMassKg mass on the driven axles, kg, > 0
     */
    public CurtiusKnifflerAdhesion(TractiveEffort traction, double adhesionMassKg) {
        this.traction = Checks.notNull("traction", traction);
        this.adhesionWeightN = Checks.positive("adhesionMass (kg)", adhesionMassKg) * PhysicalConstants.STANDARD_GRAVITY;
    }

    /**
     * The adhesion coefficient at a speed.
     *
     * @param speedMps speed, m/s
     * @return μ, dimensionless
     */
    public static double adhesionCoefficient(double speedMps) {
        return 0.161 + 7.5 / (speedMps * PhysicalConstants.KMH_PER_MPS + 44.0);
    }

    @Override
    public double maxForceN(double speedMps) {
        return Math.min(traction.maxForceN(speedMps), adhesionCoefficient(speedMps) * adhesionWeightN);
    }
}
