package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.COMMITMENT_BAND;
import static org.traindyn.driving.DrivingTolerances.COMMITMENT_BAND_M;
import static org.traindyn.driving.DrivingTolerances.COMMITMENT_DECELERATION_MPS2;
import static org.traindyn.driving.DrivingTolerances.COMMITMENT_SPEED_BAND;
import static org.traindyn.driving.DrivingTolerances.RELEASE_FRACTION;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.integration.MotionIntegrator;

/**
 * When a train brakes and for what: at a braking point it commits to the stop point or to the lower limit whose
 * curve governs there ({@link #startBraking}), and goes on braking for it while it is on that curve but for the drift
 * of integration and of the host ({@link #stillBrakingForStop}, {@link #onOrAbove}).
 */
final class BrakingCommitment {

    private final Cab cab;
    private final Braking braking;
    private final Landing landing;

    /**
     * @param drivenWith the driver's cab
     * @param brakes braking for a lower limit
     * @param stopBraking braking for the stop point
     */
    BrakingCommitment(Cab drivenWith, Braking brakes, Landing stopBraking) {
        this.cab = drivenWith;
        this.braking = brakes;
        this.landing = stopBraking;
    }

    /** At a braking point: brakes for the stop or for the lower limit whose curve governs here. */
    Piece startBraking(double[] y, double maxDurationS, double h) {
        Course course = cab.course;
        double s = y[MotionIntegrator.POSITION];
        BrakingCurve curve = course.governingLimitCurve(s);
        BrakingCurve governing = curve == null || course.stopGoverns(s) ? course.stopCurve() : curve;
        if (governing != null && governing.speedAt(s) == 0.0 && s < governing.targetM()) {
            // Not even a standstill here can be braked to the target: the brakes are weaker than the fall.
            return cab.finish(y, DrivingMode.BRAKING, 0.0, Piece.Ending.LIMIT_NOT_HELD);
        }
        if (curve == null || course.stopGoverns(s)) {
            course.commitToStop();
            return landing.brakeForStop(y, maxDurationS, h);
        }
        course.commitToLimit(curve);
        return braking.brakeForLimit(y, curve, maxDurationS, h);
    }

    /**
     * Whether a train that has begun braking for the stop point goes on: while it is on its braking
     * curve but for the drift of integration and of the host (a train braking for a point that has
     * moved away releases the brakes); a host that keeps one acceleration per period, until the
     * deceleration it needs falls below half of what the brakes guarantee.
     */
    boolean stillBrakingForStop(double s, double v) {
        Course course = cab.course;
        BrakingCurve curve = course.stopCurve();
        if (curve == null) {
            return false;
        }
        if (course.stopKind() == Course.StopKind.COARSE) {
            return v * v / (2.0 * (course.stopM() - s)) >= RELEASE_FRACTION * course.stopDecelerationMps2();
        }
        double decel = course.stopKind() == Course.StopKind.EXACT ? -course.brakingAccelerationMps2(s, v)
                : course.stopDecelerationMps2();
        return onOrAbove(curve, s, v, decel);
    }

    /**
     * On or above a braking curve, or so little below it that braking with {@code decelerationMps2}
     * now would meet the target within the commitment band (1 cm, or 0.1 % of the distance).
     */
    static boolean onOrAbove(BrakingCurve curve, double s, double v, double decelerationMps2) {
        double vc = curve.speedAt(s);
        if (v >= vc) {
            return true;
        }
        // Never far below in speed: where the brakes barely beat the fall (1e-4 m/s² at a few mm/s) the distance
        // band is met at half the curve's speed, and braking on would halt the train short of its target.
        double shortM = (vc * vc - v * v) / (2.0 * Math.max(decelerationMps2, COMMITMENT_DECELERATION_MPS2));
        return v >= vc * (1.0 - COMMITMENT_SPEED_BAND)
                && shortM <= Math.max(COMMITMENT_BAND_M, COMMITMENT_BAND * (curve.targetM() - s));
    }
}
