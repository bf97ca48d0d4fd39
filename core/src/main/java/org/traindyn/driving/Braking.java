package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.ROOT_EVALUATIONS;

import org.apache.commons.math3.analysis.UnivariateFunction;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.integration.MotionIntegrator;

/**
 * Braking with the train's brakes: to a lower speed, to a halt, and along the braking curve of a lower limit, the
 * train kept on the curve against the drift of integration ({@link #keepOnCurve}). Braking for the stop point is
 * {@link Landing}'s.
 */
final class Braking {

    private final Cab cab;
    /** s' - s1 + (v1 - v(s'))·dt/2 for {@link #keepOnCurve}: zero where the corrected state is on the curve. */
    private final UnivariateFunction onCurveAfterCorrection;
    private double keepS1;
    private double keepV1;
    private double keepDt;
    private BrakingCurve keepCurve;

    /** @param drivenWith the driver's cab */
    Braking(Cab drivenWith) {
        this.cab = drivenWith;
        this.onCurveAfterCorrection = x -> x - keepS1 + 0.5 * (keepV1 - keepCurve.speedAt(x)) * keepDt;
    }

    /** Brakes to a lower speed (the speed cap given, or a lower limit under the train). */
    Piece brakeTo(double[] y, double limit, double maxDurationS, double h) {
        double dt = cab.brake(y, limit, maxDurationS, h, cab.brakingToLimit, null);
        if (cab.halted()) {
            cab.piece.ending = Piece.Ending.HALT;
        }
        return cab.finish(y, DrivingMode.BRAKING, dt, cab.piece.ending);
    }

    /** Brakes to a halt where the train is (at the stop point already, or told to). */
    Piece brakeToHalt(double[] y, double maxDurationS, double h) {
        double dt = cab.brake(y, Double.NaN, maxDurationS, h, cab.onlyBreakpoints, null);
        if (cab.halted()) {
            cab.piece.ending = Piece.Ending.HALT;
        }
        return cab.finish(y, DrivingMode.BRAKING, dt, cab.piece.ending);
    }

    /** Brakes along the braking curve of a lower limit, to its target speed at its start. */
    Piece brakeForLimit(double[] y, BrakingCurve curve, double maxDurationS, double h) {
        Course course = cab.course;
        Piece piece = cab.piece;
        double v0 = y[MotionIntegrator.SPEED];
        // Braking ends at the target speed even before the target: a long step of a first-order method,
        // braking at the deceleration of its start, falls below the curve and would otherwise halt short. Not
        // where the brakes are weaker than the fall and the speed rises along the curve: reaching the target speed
        // from below ends nothing there (a train at the target speed on its curve would meet it again after
        // every femtosecond).
        double target = course.brakingAccelerationMps2(y[MotionIntegrator.POSITION], v0) > 0.0
                ? Double.POSITIVE_INFINITY : curve.targetSpeedMps();
        double dt = cab.brake(y, target, maxDurationS, h, cab.brakingToLimit, curve);
        if (cab.halted()) {
            piece.ending = Piece.Ending.HALT;
            course.release();
            return cab.finish(y, DrivingMode.BRAKING, dt, piece.ending);
        }
        dt = keepOnCurve(y, curve, v0, dt);
        if (piece.ending == Piece.Ending.LIMIT_REACHED) {
            // At the target speed before the target: below the curve, free to run on at that speed.
            course.release();
        }
        if (y[MotionIntegrator.POSITION] >= curve.targetM() - Course.rounding(curve.targetM())) {
            piece.ending = Piece.Ending.TARGET_REACHED;
            course.release();
        }
        return cab.finish(y, DrivingMode.BRAKING, dt, piece.ending);
    }

    /**
     * A train braking along a braking curve stays on it. The curve is the exact solution of full braking
     * (integrated in distance); the time integration of the same braking drifts from it by its error, and
     * a train carried above the curve would reach its target too fast (a limit exceeded, a stop overrun).
     * Such a train is put back on the curve, as if it had braked harder by the integration error: its speed
     * becomes the curve's, and the step's time (after a piece that ended at a position) or its distance
     * (otherwise) is changed so that the mean speed still gives the distance. Where the curve says that
     * even a standstill cannot be braked to its target (brakes weaker than a fall), nothing is changed: that
     * is no drift.
     *
     * @return the piece's duration, s
     */
    double keepOnCurve(double[] y, BrakingCurve curve, double v0, double dt) {
        double s1 = y[MotionIntegrator.POSITION];
        double v1 = y[MotionIntegrator.SPEED];
        double vc = curve.speedAt(s1);
        if (!(v1 > vc) || (vc == 0.0 && s1 < curve.targetM())) {
            return dt;
        }
        y[MotionIntegrator.SPEED] = vc;
        if (cab.piece.ending == Piece.Ending.BREAKPOINT) {
            return dt * (v0 + v1) / (v0 + vc);
        }
        // Back by half the excess times the step, onto the curve where it is then: s' = s1 - (v1 - v(s'))·dt/2.
        // Where the curve rises along the line (brakes weaker than the fall) v(s') is below v(s1), and a train
        // put at s' with v(s1) would still be above it (by the step's excess again, after every long step).
        double back = s1 - 0.5 * (v1 - vc) * dt;
        double s0 = cab.piece.startPositionM;
        keepS1 = s1;
        keepV1 = v1;
        keepDt = dt;
        keepCurve = curve;
        if (onCurveAfterCorrection.value(s0) < 0.0 && onCurveAfterCorrection.value(back) > 0.0) {
            back = cab.solver.solve(ROOT_EVALUATIONS, onCurveAfterCorrection, s0, back);
        }
        y[MotionIntegrator.POSITION] = back;
        y[MotionIntegrator.SPEED] = Math.min(vc, curve.speedAt(back));
        return dt;
    }
}
