package org.traindyn.physics;

/** Physical constants used by the force models, each with its unit and source. */
public final class PhysicalConstants {

    /** Standard gravity, m/s² (CGPM 1901; DESIGN.md §2). */
    public static final double STANDARD_GRAVITY = 9.80665;

    /** Factor between km/h and m/s. */
    public static final double KMH_PER_MPS = 3.6;

    /** Specific forces are per mille of the train's weight: N per kN. */
    public static final double PERMILLE = 1000.0;

    private PhysicalConstants() {
    }
}
