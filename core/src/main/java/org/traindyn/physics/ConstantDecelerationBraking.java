package org.traindyn.physics;

import java.util.Locale;

/** Braking with the same deceleration whatever the other forces (the paper; timetable practice). */
public final class ConstantDecelerationBraking implements BrakingModel {

    private final double decelerationMps2;

    /**
     * @param decelerationMps2 deceleration, m/s², > 0
     */
    public ConstantDecelerationBraking(double decelerationMps2) {
        this.decelerationMps2 = Checks.positive("braking deceleration (m/s^2)", decelerationMps2);
    }

    /** @return the deceleration, m/s², positive */
    public double decelerationMps2() {
        return decelerationMps2;
    }

    @Override
    public double brakingAcceleration(double otherForcesN, double equivalentMassKg) {
        return -decelerationMps2;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "constant deceleration %.3f m/s^2", decelerationMps2);
    }
}
