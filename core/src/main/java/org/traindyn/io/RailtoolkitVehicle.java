package org.traindyn.io;

/** One entry of a railtoolkit {@code vehicles} list, checked field by field; absent numbers are NaN. */
final class RailtoolkitVehicle {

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
        this.lengthM = v.get("length").positive();
        this.massT = v.get("mass").positive();
        this.loadT = v.has("load_limit") ? v.get("load_limit").notNegative() : 0.0;
        this.massTractionT = optional(v, "mass_traction", false);
        if (massTractionT > massT) {
            throw v.get("mass_traction").error("must not exceed the vehicle's mass %s t, was %s t", massT, massTractionT);
        }
        this.speedLimitKmh = optional(v, "speed_limit", false);
        this.rho = v.has("rotation_mass") ? v.get("rotation_mass").atLeast(1.0) : Double.NaN;
        this.basePermille = optional(v, "base_resistance", true);
        this.rollingPermille = optional(v, "rolling_resistance", true);
        this.airPermille = optional(v, "air_resistance", true);
        if (v.has("a_braking")) {
            Node a = v.get("a_braking");
            // railtoolkit gives the braking acceleration, negative.
            if (!(a.number() < 0.0)) {
                throw a.error("must be < 0 (an acceleration while braking, m/s^2), was " + a.number());
            }
            this.aBrakingMps2 = a.number();
        } else {
            this.aBrakingMps2 = Double.NaN;
        }
    }

    private static double optional(Node v, String name, boolean zeroAllowed) {
        if (!v.has(name)) {
            return Double.NaN;
        }
        return zeroAllowed ? v.get(name).notNegative() : v.get(name).positive();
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
