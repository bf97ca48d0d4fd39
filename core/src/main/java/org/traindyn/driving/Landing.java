package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.LANDING_ROUNDINGS;
import static org.traindyn.driving.DrivingTolerances.LOCATION_ROUNDINGS;
import static org.traindyn.driving.DrivingTolerances.LOCATION_SLACK;
import static org.traindyn.driving.DrivingTolerances.ROUNDING_SHARE;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.integration.MotionIntegrator;

/**
 * Braking for the stop point, and the landing: the last piece to the stop driven at the constant deceleration that
 * stands the train exactly there, never harder than the brakes allow.
 */
final class Landing {

    private final Cab cab;
    private final Braking braking;
    private final SettledBraking settled;
    private final double[] saved = new double[MotionIntegrator.STATE_SIZE];

    /**
     * @param drivenWith the driver's cab
     * @param brakes braking with the brakes, for a lower limit the landing would cross and to a halt
     * @param settledBraking full braking along a settled stretch of the stop's curve
     */
    Landing(Cab drivenWith, Braking brakes, SettledBraking settledBraking) {
        this.cab = drivenWith;
        this.braking = brakes;
        this.settled = settledBraking;
    }

    /**
     * Braking for the stop point with the brakes: when the halt (or the stop point) falls within
     * the next step, that last piece is driven at the constant deceleration that stands the train
     * exactly at the stop point, v²/(2·d), unless that asks more than the brakes give.
     */
    Piece brakeForStop(double[] y, double maxDurationS, double h) {
        Course course = cab.course;
        Piece piece = cab.piece;
        double s = y[MotionIntegrator.POSITION];
        double v = y[MotionIntegrator.SPEED];
        double d = course.stopM() - s;
        double landing = v * v / (2.0 * d);
        BrakingCurve curve = course.stopCurve();
        // A train on or below the stop's braking curve where it is one of constant deceleration (the last piece
        // of an exact stop's curve, or a curve of constant deceleration) stands exactly at the stop at v²/(2·d),
        // never more than the brakes give (asked first: it needs no evaluation of the forces); elsewhere only if
        // the brakes give that much all the way, at its ends: here at this speed, and at rest here and at the
        // stop (the resistance is convex in speed; the strip's gradient changes along).
        double landingSpeed = curve != null && !Double.isNaN(curve.landingSpeedMps()) ? curve.landingSpeedMps()
                : -course.brakingAccelerationMps2(s, 0.0) * Course.LANDING_S;
        boolean onCurve = curve != null && v <= curve.speedAt(s) * (1.0 + ROUNDING_SHARE);
        if (curve != null && !onCurve && v <= landingSpeed
                && v <= curve.speedAt(s) * (1.0 + LOCATION_SLACK + LOCATION_ROUNDINGS * Course.rounding(s) / d)) {
            // Above the last piece of the curve by no more than the location of the event that brought the train
            // here (a braking point found to 1e-10 s is a few parts in 10^9 of a low speed; a position known to
            // 8 ulps, at thousands of kilometres a part in 10^5 of a millimetre to go, and a braking point found
            // by Brent's method to its relative accuracy, 1e-14 of the chainage, a few parts in 10^7 of the speed
            // centimetres before a stop): the train is put on the curve, so that it lands at the least
            // deceleration of its brakes and stands exactly at the stop.
            v = curve.speedAt(s);
            y[MotionIntegrator.SPEED] = v;
            piece.startSpeedMps = v;
            landing = v * v / (2.0 * d);
            onCurve = true;
        }
        boolean canLand = (onCurve && (v <= landingSpeed * (1.0 + ROUNDING_SHARE)
                || Double.isNaN(curve.landingSpeedMps())))
                || landing <= Math.min(Math.min(-course.brakingAccelerationMps2(s, v),
                        -course.brakingAccelerationMps2(s, 0.0)),
                        -course.brakingAccelerationMps2(course.stopM() - Course.rounding(course.stopM()), 0.0));
        if (canLand) {
            // The landing brakes no harder than the brakes anywhere, so it may pass above a lower limit between
            // here and the stop, whose curve brakes harder (a short restriction just before a stop on a climb):
            // the train brakes for that limit first.
            BrakingCurve crossed = course.limitCrossedByLanding(s, v, landing);
            if (crossed != null) {
                course.commitToLimit(crossed);
                return braking.brakeForLimit(y, crossed, maxDurationS, h);
            }
        }
        if (course.stopKind() != Course.StopKind.EXACT) {
            if (canLand) {
                return land(y, landing, maxDurationS);
            }
            return braking.brakeToHalt(y, maxDurationS, h);
        }
        // The last piece begins where the curve becomes one of constant deceleration, or (a curve of constant
        // deceleration) where the brakes would need about LANDING_S more to halt: at the same point of the curve
        // whatever the step, so that every user of the driver lands alike.
        if (v <= landingSpeed * (1.0 + ROUNDING_SHARE)) {
            if (canLand) {
                return land(y, landing, maxDurationS);
            }
            return braking.brakeToHalt(y, maxDurationS, h);
        }
        if (onCurve) {
            Piece p = settled.brake(y, curve, maxDurationS, h);
            if (p != null) {
                return p;
            }
        }
        System.arraycopy(y, 0, saved, 0, saved.length);
        double dt = cab.brake(y, landingSpeed, maxDurationS, h, cab.brakingToLimit, curve);
        boolean halted = cab.halted();
        boolean atStop = y[MotionIntegrator.POSITION] >= course.stopM() - Course.rounding(course.stopM());
        if ((halted || atStop) && canLand) {
            System.arraycopy(saved, 0, y, 0, saved.length);
            piece.clearParts();
            return land(y, landing, maxDurationS);
        }
        if (halted) {
            piece.ending = Piece.Ending.HALT;
            course.release();
            return cab.finish(y, DrivingMode.BRAKING, dt, piece.ending);
        }
        dt = braking.keepOnCurve(y, course.stopCurve(), v, dt);
        if (y[MotionIntegrator.SPEED] == 0.0 && atStop) {
            // Put back on the curve at the stop itself: the halt there.
            y[MotionIntegrator.POSITION] = course.stopM();
            course.release();
            return cab.finish(y, DrivingMode.BRAKING, dt, Piece.Ending.STOPPED_AT_STOP);
        }
        if (piece.ending == Piece.Ending.LIMIT_REACHED) {
            piece.ending = Piece.Ending.TIME;
        }
        return cab.finish(y, DrivingMode.BRAKING, dt, piece.ending);
    }

    /**
     * The deceleration of a landing under way: the one that stands the train at the stop, v²/(2·d), unless it asks
     * the brakes for more than they give by no more than the rounding of the distance left (a millimetre to go at
     * 6.5 km is known to a part in 10⁹; an ulp of position was 1.2e-9 m/s² too much at 2 cm/s): then what they give,
     * and the piece still ends at the stop.
     *
     * @param c the train's course
     * @param s head position, m
     * @param v speed, m/s
     * @param stop the stop point, m
     * @return the deceleration, m/s² (positive)
     */
    static double landingOnFrom(Course c, double s, double v, double stop) {
        double d = stop - s;
        double landing = v * v / (2.0 * d);
        double brakes = Math.min(-c.brakingAccelerationMps2(s, v), -c.brakingAccelerationMps2(s, 0.0));
        return landing > brakes && landing <= brakes * (1.0 + LANDING_ROUNDINGS * Course.rounding(stop) / d) ? brakes
                : landing;
    }

    /**
     * The last piece to the stop at the constant deceleration v²/(2·d) that stands the train exactly at
     * the stop point, to the last bit: never more than the brakes give along it (see {@link #brakeForStop}).
     */
    Piece land(double[] y, double decelerationMps2, double maxDurationS) {
        Course course = cab.course;
        double s = y[MotionIntegrator.POSITION];
        // A driver that follows the closed forms lands through changes of gradient: the deceleration is the same.
        double nextM = cab.exact() ? course.nextEventAfter(s) : cab.nextM;
        double v = y[MotionIntegrator.SPEED];
        double stop = course.stopM();
        double t = v / decelerationMps2;
        cab.piece.constantAcceleration = true;
        if (stop - nextM > Course.rounding(stop)) {
            // A breakpoint before the stop (a point of interest, a change of gradient): the piece ends
            // there, at the same deceleration, so that the point is passed at its exact time and speed.
            double vx = Math.sqrt(Math.max(0.0, v * v - 2.0 * decelerationMps2 * (nextM - s)));
            double tx = 2.0 * (nextM - s) / (v + vx);
            if (tx <= maxDurationS && vx > 0.0) {
                y[MotionIntegrator.POSITION] = nextM;
                y[MotionIntegrator.SPEED] = vx;
                course.startLanding();
                return cab.finish(y, DrivingMode.BRAKING, tx, Piece.Ending.BREAKPOINT);
            }
        }
        if (t <= maxDurationS) {
            y[MotionIntegrator.POSITION] = stop;
            y[MotionIntegrator.SPEED] = 0.0;
            course.release();
            return cab.finish(y, DrivingMode.BRAKING, t, Piece.Ending.STOPPED_AT_STOP);
        }
        double v1 = Math.max(0.0, v - decelerationMps2 * maxDurationS);
        y[MotionIntegrator.POSITION] = s + 0.5 * (v + v1) * maxDurationS;
        y[MotionIntegrator.SPEED] = v1;
        course.startLanding();
        return cab.finish(y, DrivingMode.BRAKING, maxDurationS, Piece.Ending.TIME);
    }
}
