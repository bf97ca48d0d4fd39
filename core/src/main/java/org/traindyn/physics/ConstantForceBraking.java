package org.traindyn.physics;

import java.util.Locale;

/** Braking with a constant force that adds to the resistances; gradients change the deceleration. */
public final class ConstantForceBraking implements BrakingModel {

    private final double brakingForceN;

    /**
     * @param brakingForceN braking force, N, > 0
     */
    public ConstantForceBraking(double brakingForceN) {
        this.brakingForceN = Checks.positive("braking force (N)", brakingForceN);
    }

    @Override
    public double brakingAcceleration(double otherForcesN, double equivalentMassKg) {
        return (otherForcesN - brakingForceN) / equivalentMassKg;
    }

    @Override
    public double brakingForceN(double otherForcesN, double equivalentMassKg) {
        return brakingForceN;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "constant braking force %.0f N", brakingForceN);
    }
}
