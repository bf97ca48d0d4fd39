package org.traindyn.physics;

/** The largest tractive effort the traction units can exert at a speed (the tractive-effort characteristic). */
public interface TractiveEffort {

    /**
     * Maximum tractive effort at the wheel rim.
     *
     * @param speedMps train speed, m/s, not negative
     * @return force, N, not negative
     */
    double maxForceN(double speedMps);
}
