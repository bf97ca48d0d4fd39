package org.traindyn.physics;

/** Whether a stretch of line is in a tunnel, and the tunnel's extra air resistance (DESIGN.md §2). */
public enum TunnelType {
    /** Open air: no extra resistance. */
    NONE(0.0),
    /** Single-track tunnel: 2 N/kN. */
    SINGLE_TRACK(2.0),
    /** Double-track tunnel: 1 N/kN. */
    DOUBLE_TRACK(1.0);

    private final double specificResistance;

    TunnelType(double specificResistance) {
        this.specificResistance = specificResistance;
    }

    /** @return the extra specific resistance, N/kN */
    public double specificResistance() {
        return specificResistance;
    }
}
