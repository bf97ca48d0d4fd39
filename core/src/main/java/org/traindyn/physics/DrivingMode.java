package org.traindyn.physics;

/** What the driver does: it decides which forces act. */
public enum DrivingMode {
    /** Full tractive effort towards a higher speed. */
    ACCELERATING,
    /** Holding a speed: as much traction or braking as the resistances need. */
    CRUISING,
    /** No traction, no braking. */
    COASTING,
    /** Full service braking. */
    BRAKING,
    /** Standing still at exactly 0 m/s, held by the brakes. */
    STOPPED
}
