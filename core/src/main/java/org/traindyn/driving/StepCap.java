package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.MIN_SPEED_CHANGE_MPS;
import static org.traindyn.driving.DrivingTolerances.POSITION_DIFFERENCE_M;
import static org.traindyn.driving.DrivingTolerances.POSITION_DIFFERENCE_ROUNDINGS;
import static org.traindyn.driving.DrivingTolerances.SPEED_DIFFERENCE;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionIntegrator;

/** The longest integration step a state allows, from the time constants of the motion (see {@link Cab#integrate}). */
final class StepCap {

    private StepCap() {
    }

    /**
     * The longest step the state allows, as the method asks for it ({@link MotionIntegrator#stepCapS}) from the
     * time constants of the motion and the time to change the speed by the larger of 5 cm/s and half of itself. The
     * speed's time constant is 1/|∂a/∂v|; the position's, 1/√|∂a/∂s|, where the forces change along the track
     * within a piece (under the strip model the gradient under the train changes as it runs onto another: a train whose
     * brakes barely hold it on a fall, running onto a level, would take one long step to a halt tens of metres
     * short of its braking curve's target).
     *
     * @param integrator the method
     * @param eq the forces, the track read on the step's side of the next breakpoint
     * @param mode what the driver does
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @param nextBreakpointM the next change of the track ahead, m (the step ends there at the latest); NaN
     *                        where the forces do not change between changes of the track (the point mass)
     * @param a the acceleration at the state, m/s²
     * @param rate ∂a/∂v at the state ({@link #speedRate}), 1/s
     * @return the cap, s (+∞ if nothing binds)
     */
    static double stepCapS(MotionIntegrator integrator, MotionEquation eq, DrivingMode mode, double positionM,
                           double speedMps, double nextBreakpointM, double a, double rate) {
        double tau = rate != 0.0 ? 1.0 / Math.abs(rate) : Double.POSITIVE_INFINITY;
        double ds = Math.min(POSITION_DIFFERENCE_M, 0.5 * (nextBreakpointM - positionM));
        if (speedMps > 0.0 && ds > POSITION_DIFFERENCE_ROUNDINGS * Course.rounding(positionM)) {
            double along = (eq.acceleration(mode, positionM + ds, speedMps) - a) / ds;
            if (along != 0.0) {
                tau = Math.min(tau, 1.0 / Math.sqrt(Math.abs(along)));
            }
        }
        double change = a != 0.0 ? Math.max(MIN_SPEED_CHANGE_MPS, 0.5 * speedMps) / Math.abs(a)
                : Double.POSITIVE_INFINITY;
        return integrator.stepCapS(eq, mode, positionM, speedMps, tau, change);
    }

    /**
     * ∂a/∂v at a state, the steeper of the two one-sided differences, 1/s: at a corner of the tractive effort the
     * slope differs on either side, and the step may go either way.
     */
    static double speedRate(MotionEquation eq, DrivingMode mode, double positionM, double speedMps, double a) {
        double dv = SPEED_DIFFERENCE * Math.max(1.0, speedMps);
        double up = (eq.acceleration(mode, positionM, speedMps + dv) - a) / dv;
        if (speedMps < dv) {
            return up;
        }
        double down = (a - eq.acceleration(mode, positionM, speedMps - dv)) / dv;
        return Math.abs(down) > Math.abs(up) ? down : up;
    }
}
