package org.traindyn.physics;

/**
 * How a braking train decelerates. Two models exist, as in OSRD: a constant deceleration whatever the
 * other forces (timetable practice), and a constant braking force added to the resistances (so that
 * gradients change the deceleration).
 */
public interface BrakingModel {

    /**
     * The acceleration of a train under full service braking.
     *
     * @param otherForcesN sum of the forces other than braking (traction is zero while braking;
     *                     resistances count negative, a downhill positive), N
     * @param equivalentMassKg mass including rotating masses, m·ρ, kg
     * @return acceleration, m/s², negative
     */
    double brakingAcceleration(double otherForcesN, double equivalentMassKg);

    /**
     * The braking force that produces {@link #brakingAcceleration}.
     *
     * @param otherForcesN sum of the forces other than braking, N
     * @param equivalentMassKg mass including rotating masses, m·ρ, kg
     * @return braking force, N (positive when it opposes motion)
     */
    default double brakingForceN(double otherForcesN, double equivalentMassKg) {
        return otherForcesN - brakingAcceleration(otherForcesN, equivalentMassKg) * equivalentMassKg;
    }

    /**
     * A constant deceleration, whatever the gradient and resistances.
     *
     * @param decelerationMps2 deceleration, m/s², > 0
     * @return the model
     */
    static BrakingModel constantDeceleration(double decelerationMps2) {
        return new ConstantDecelerationBraking(decelerationMps2);
    }

    /**
     * A constant braking force that adds to the resistances.
     *
     * @param brakingForceN braking force, N, > 0
     * @return the model
     */
    static BrakingModel constantForce(double brakingForceN) {
        return new ConstantForceBraking(brakingForceN);
    }
}
