package org.traindyn.physics;

/** The running resistance of vehicles on level straight open track (rolling, bearing and air resistance). */
public interface VehicleResistance {

    /**
     * Resisting force at a speed.
     *
     * @param speedMps speed, m/s, not negative
     * @return force opposing motion, N, not negative
     */
    double forceN(double speedMps);

    /**
     * The model as Davis coefficients, when it is a quadratic in speed (all the standard forms are),
     * so that sums of resistances can be evaluated as one polynomial.
     *
     * @return {A (N), B (N·s/m), C (N·s²/m²)}, or null if the model is not quadratic
     */
    default double[] davisCoefficients() {
        return null;
    }

    /**
     * The sum of this resistance and another (a locomotive and its wagons).
     *
     * @param other the other resistance
     * @return a resistance whose force is the sum of both
     */
    default VehicleResistance plus(VehicleResistance other) {
        return new CombinedResistance(this, other);
    }
}
