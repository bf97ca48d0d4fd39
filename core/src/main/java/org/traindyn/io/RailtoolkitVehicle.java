package org.traindyn.io;

import org.traindyn.physics.PhysicalRange;

/** One entry of a railtoolkit {@code vehicles} list, checked field by field; absent numbers are NaN. */
final class RailtoolkitVehicle {

    private static final double TONNE_KG = 1000.0;

    final Node node;
    final String id;
    final String type;
    final double lengthM;
    final double massT;
    final double loadT;
    final double massTractionT;
    final double speedLimitKmh;
    final double rho;
    final double basePermille;
    final double rollingPermille;
    final double airPermille;
    final double aBrakingMps2;

    private RailtoolkitVehicle(Node v) {
        this.node = v;
        this.id = v.get("id").text();
        this.type = v.get("vehicle_type").oneOf("traction unit", "multiple unit", "passenger", "freight");
        this.lengthM = v.get("length").within(PhysicalRange.LENGTH_M);
        this.massT = v.get("mass").within(PhysicalRange.VEHICLE_MASS_KG, TONNE_KG, "t");
        this.loadT = v.has("load_limit") ? v.get("load_limit").within(PhysicalRange.LOAD_KG, TONNE_KG, "t") : 0.0;
        this.massTractionT = v.has("mass_traction") ? v.get("mass_traction").positive() : Double.NaN;
        if (massTractionT > massT) {
            throw v.get("mass_traction").error("must not exceed the vehicle's mass %s t, was %s t", massT, massTractionT);
        }
        this.speedLimitKmh = optional(v, "speed_limit", PhysicalRange.SPEED_LIMIT_KMH);
        this.rho = optional(v, "rotation_mass", PhysicalRange.ROTATING_MASS_FACTOR);
        this.basePermille = optional(v, "base_resistance", PhysicalRange.BASE_RESISTANCE_PERMILLE);
        this.rollingPermille = optional(v, "rolling_resistance", PhysicalRange.BASE_RESISTANCE_PERMILLE);
        this.airPermille = optional(v, "air_resistance", PhysicalRange.AIR_RESISTANCE_PERMILLE);
        if (v.has("a_braking")) {
            Node a = v.get("a_braking");
            // railtoolkit gives the braking acceleration, negative.
            double acceleration = a.number();
            if (!(acceleration < 0.0)) {
                throw a.error("must be < 0 (an acceleration while braking, m/s^2), was " + acceleration);
            }
            if (!PhysicalRange.BRAKING_DECELERATION_MPS2.contains(-acceleration)) {
                throw a.error("must be between -%s m/s^2 and -%s m/s^2 (a braking acceleration), was %s m/s^2",
                        PhysicalRange.BRAKING_DECELERATION_MPS2.max(), PhysicalRange.BRAKING_DECELERATION_MPS2.min(),
                        acceleration);
            }
            this.aBrakingMps2 = acceleration;
        } else {
            this.aBrakingMps2 = Double.NaN;
        }
    }

    private static double optional(Node v, String name, PhysicalRange range) {
        return v.has(name) ? v.get(name).within(range) : Double.NaN;
    }

    /**
     * @param v an element of {@code vehicles}
     * @return the vehicle, its fields checked
     */
    static RailtoolkitVehicle parse(Node v) {
        return new RailtoolkitVehicle(v);
    }

    boolean isTraction() {
        return type.equals("traction unit") || type.equals("multiple unit");
    }
}
