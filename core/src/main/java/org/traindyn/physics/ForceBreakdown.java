package org.traindyn.physics;

import java.util.Locale;

/**
 * The forces acting on a train at one moment, in N (positive in their natural sense: traction
 * forward, resistances and braking backward), and the resulting acceleration.
 */
public final class ForceBreakdown {

    private final double tractionN;
    private final double vehicleResistanceN;
    private final double gradientResistanceN;
    private final double curveResistanceN;
    private final double tunnelResistanceN;
    private final double brakingN;
    private final double accelerationMps2;

    ForceBreakdown(double tractionN, double vehicleResistanceN, double gradientResistanceN,
                   double curveResistanceN, double tunnelResistanceN, double brakingN, double accelerationMps2) {
        this.tractionN = tractionN;
        this.vehicleResistanceN = vehicleResistanceN;
        this.gradientResistanceN = gradientResistanceN;
        this.curveResistanceN = curveResistanceN;
        this.tunnelResistanceN = tunnelResistanceN;
        this.brakingN = brakingN;
        this.accelerationMps2 = accelerationMps2;
    }

    /** @return tractive effort used, N */
    public double tractionN() {
        return tractionN;
    }

    /** @return vehicle (running) resistance, N */
    public double vehicleResistanceN() {
        return vehicleResistanceN;
    }

    /** @return gradient resistance, N (negative downhill) */
    public double gradientResistanceN() {
        return gradientResistanceN;
    }

    /** @return curve resistance, N */
    public double curveResistanceN() {
        return curveResistanceN;
    }

    /** @return tunnel resistance, N */
    public double tunnelResistanceN() {
        return tunnelResistanceN;
    }

    /** @return braking force, N */
    public double brakingN() {
        return brakingN;
    }

    /** @return resulting acceleration, m/s² */
    public double accelerationMps2() {
        return accelerationMps2;
    }

    /** @return the sum of the track resistances (gradient, curve, tunnel), N */
    public double trackResistanceN() {
        return gradientResistanceN + curveResistanceN + tunnelResistanceN;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT,
                "traction %.0f N, vehicle resistance %.0f N, gradient %.0f N, curve %.0f N, tunnel %.0f N,"
                        + " braking %.0f N, acceleration %.4f m/s^2",
                tractionN, vehicleResistanceN, gradientResistanceN, curveResistanceN, tunnelResistanceN,
                brakingN, accelerationMps2);
    }
}
