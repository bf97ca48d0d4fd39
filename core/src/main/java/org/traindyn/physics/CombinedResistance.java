package org.traindyn.physics;

/** The sum of several vehicle resistances: the traction units' and the hauled vehicles'. */
public final class CombinedResistance implements VehicleResistance {

    private final VehicleResistance[] parts;
    /** The parts summed into one quadratic when every part is one; null otherwise. */
    private final double[] davis;

    /**
     * @param parts the resistances to add, at least one
     */
    public CombinedResistance(VehicleResistance... parts) {
        if (parts == null || parts.length == 0) {
            throw new IllegalArgumentException("resistance must have at least one part");
        }
        this.parts = parts.clone();
        for (int i = 0; i < parts.length; i++) {
            Checks.notNull("resistance[" + i + "]", parts[i]);
        }
        this.davis = sum(this.parts);
    }

    private static double[] sum(VehicleResistance[] parts) {
        double[] total = new double[3];
        for (VehicleResistance p : parts) {
            double[] c = p.davisCoefficients();
            if (c == null) {
                return null;
            }
            for (int k = 0; k < 3; k++) {
                total[k] += c[k];
            }
        }
        return total;
    }

    @Override
    public double forceN(double speedMps) {
        if (davis != null) {
            // One polynomial instead of a call per part: the sum runs in every force evaluation.
            return davis[0] + speedMps * (davis[1] + speedMps * davis[2]);
        }
        double sum = 0.0;
        for (VehicleResistance part : parts) {
            sum += part.forceN(speedMps);
        }
        return sum;
    }

    @Override
    public double[] davisCoefficients() {
        return davis == null ? null : davis.clone();
    }
}
