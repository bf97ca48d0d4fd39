package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.BALANCE;
import static org.traindyn.driving.DrivingTolerances.FAR_PROBE_M;
import static org.traindyn.driving.DrivingTolerances.ROOT_EVALUATIONS;

import org.apache.commons.math3.analysis.UnivariateFunction;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.motion.MotionLaw;
import org.traindyn.physics.motion.MotionPiece;

/**
 * Running at constant speed where the forces balance, exactly and without integration: a cruise at the limit, or at
 * full traction at the balancing speed on a climb, to the next breakpoint, the braking point or the end of the time
 * allowed.
 */
final class Cruise {

    private final Cab cab;
    private final BrakingCommitment commitment;
    /** The braking envelope less the cruise's speed: zero at the braking point. */
    private final UnivariateFunction envelopeMinusSpeed;
    private double cruiseMps;

    /**
     * @param drivenWith the driver's cab
     * @param braking where a braking point is met here, what the train brakes for
     */
    Cruise(Cab drivenWith, BrakingCommitment braking) {
        this.cab = drivenWith;
        this.commitment = braking;
        this.envelopeMinusSpeed = x -> cab.course.envelopeAt(x) - cruiseMps;
    }

    /**
     * A cruise at constant speed where the forces balance is exact without integration: the train
     * runs to the next breakpoint, its braking point or the end of the time allowed. Traction is
     * linear in position between breakpoints (strip) or constant (point mass), so its mean is exact.
     */
    Piece cruise(double[] y, double v, double end, double maxDurationS, double h) {
        Course course = cab.course;
        double nextM = cab.nextM;
        double s = y[MotionIntegrator.POSITION];
        double to = Math.min(nextM, end);
        Piece.Ending ending = to == nextM ? Piece.Ending.BREAKPOINT : Piece.Ending.TIME;
        double probe = Double.isInfinite(to) ? s + FAR_PROBE_M : to - Course.rounding(to);
        if (probe > s && course.envelopeAt(probe) < v) {
            cruiseMps = v;
            double sb = cab.solver.solve(ROOT_EVALUATIONS, envelopeMinusSpeed, s, probe);
            if (sb < to) {
                to = sb;
                ending = Piece.Ending.BRAKING_POINT;
            }
            if (to - s <= Course.rounding(s)) {
                // The braking point is here, within the resolution of positions: brake now.
                return commitment.startBraking(y, maxDurationS, h);
            }
        }
        if (Double.isInfinite(to) && Double.isInfinite(maxDurationS)) {
            // Nothing ahead ends the cruise and no time limit was given: it goes on for ever.
            y[MotionIntegrator.POSITION] = Double.POSITIVE_INFINITY;
            cab.piece.constantAcceleration = true;
            return cab.finish(y, DrivingMode.CRUISING, Double.POSITIVE_INFINITY, Piece.Ending.TIME);
        }
        double dt = Math.min((to - s) / v, maxDurationS);
        y[MotionIntegrator.POSITION] = ending == Piece.Ending.TIME ? s + v * dt : to;
        y[MotionIntegrator.WORK] += cruiseWorkJ(s, y[MotionIntegrator.POSITION], v, nextM);
        cab.piece.constantAcceleration = true;
        return cab.finish(y, DrivingMode.CRUISING, dt, ending);
    }

    /**
     * As {@link #cruise}, for a driver that follows the closed forms: on through every breakpoint where only the track
     * changes ({@link Course#passesThrough}) and the forces still balance at the speed all along the next stretch,
     * in one piece of constant speed whose parts are the stretches, to the first breakpoint where more changes or the
     * forces do not balance, the braking point (where every curve is one of constant deceleration, at
     * reach − v²/(2·b) at once) or the end of the time allowed. The caller has found the forces balanced on the
     * first stretch.
     */
    Piece cruiseThrough(double[] y, double v, double maxDurationS, double h) {
        Course course = cab.course;
        Piece piece = cab.piece;
        double nextM = cab.nextM;
        double x = y[MotionIntegrator.POSITION];
        double reach = course.brakingReachM();
        double brakeAtM = Double.isNaN(reach) ? Double.NaN : reach - v * v / (2.0 * course.constantDecelerationMps2());
        MotionPiece steady = null;
        double elapsed = 0.0;
        double work = 0.0;
        // The point mass: the resistance is the same along each stretch, one evaluation serves its balance and work.
        boolean pointMass = !course.forcesChangeAlongPieces();
        double effortN = pointMass ? course.train().tractiveEffort().maxForceN(v) : Double.NaN;
        double resistanceN = pointMass ? resistanceOver(x, nextM, v) : Double.NaN;
        Piece.Ending ending;
        while (true) {
            double to = nextM;
            ending = Piece.Ending.BREAKPOINT;
            if (!Double.isNaN(brakeAtM)) {
                if (brakeAtM < to) {
                    to = brakeAtM;
                    ending = Piece.Ending.BRAKING_POINT;
                }
            } else {
                double probe = Double.isInfinite(to) ? x + FAR_PROBE_M : to - Course.rounding(to);
                if (probe > x && course.envelopeAt(probe) < v) {
                    cruiseMps = v;
                    double sb = cab.solver.solve(ROOT_EVALUATIONS, envelopeMinusSpeed, x, probe);
                    if (sb < to) {
                        to = sb;
                        ending = Piece.Ending.BRAKING_POINT;
                    }
                }
            }
            if (to - x <= Course.rounding(x)) {
                if (elapsed == 0.0) {
                    // The braking point is here, within the resolution of positions: brake now.
                    return commitment.startBraking(y, maxDurationS, h);
                }
                break;
            }
            if (Double.isInfinite(to) && elapsed == 0.0 && Double.isInfinite(maxDurationS)) {
                // Nothing ahead ends the cruise and no time limit was given: it goes on for ever.
                y[MotionIntegrator.POSITION] = Double.POSITIVE_INFINITY;
                piece.constantAcceleration = true;
                return cab.finish(y, DrivingMode.CRUISING, Double.POSITIVE_INFINITY, Piece.Ending.TIME);
            }
            double dt = (to - x) / v;
            if (!(elapsed + dt <= maxDurationS)) {
                dt = maxDurationS - elapsed;
                to = x + v * dt;
                ending = Piece.Ending.TIME;
            }
            work += pointMass ? (resistanceN > 0.0 ? resistanceN * (to - x) : 0.0) : cruiseWorkJ(x, to, v, nextM);
            if (steady == null) {
                steady = MotionLaw.holding().from(v);
            }
            piece.addPart(steady, elapsed, x, dt);
            elapsed += dt;
            x = to;
            if (ending != Piece.Ending.BREAKPOINT || !course.passesThrough(nextM)) {
                break;
            }
            double after = course.nextBreakpointAfter(x);
            if (pointMass) {
                resistanceN = resistanceOver(x, after, v);
                if (!holds(resistanceN, effortN)) {
                    break;
                }
            } else if (!balancedOver(x, after, v)) {
                break;
            }
            course.locate(x);
            nextM = after;
        }
        y[MotionIntegrator.POSITION] = x;
        y[MotionIntegrator.WORK] += work;
        piece.constantAcceleration = true;
        return cab.finish(y, DrivingMode.CRUISING, elapsed, ending);
    }

    /** The resistance at a position, the track read on its side of a breakpoint, N. */
    private double resistanceOver(double fromM, double toM, double v) {
        Course course = cab.course;
        course.limitTrackTo(toM);
        try {
            return course.equation().resistanceN(fromM, v);
        } finally {
            course.limitTrackTo(Double.POSITIVE_INFINITY);
        }
    }

    /**
     * Whether the forces hold a speed against a resistance, as {@link MotionEquation#acceleration} cruising decides:
     * traction up to its full effort, or the brakes against a fall.
     */
    private boolean holds(double resistanceN, double effortN) {
        if (resistanceN >= 0.0) {
            return resistanceN <= effortN;
        }
        return cab.course.train().braking().brakingForceN(-resistanceN, cab.course.train().equivalentMassKg())
                >= -resistanceN;
    }

    /** Whether the forces balance at a speed all along the stretch to a breakpoint (at both ends: linear between). */
    private boolean balancedOver(double fromM, double toM, double v) {
        Course course = cab.course;
        MotionEquation eq = course.equation();
        course.limitTrackTo(toM);
        try {
            if (eq.acceleration(DrivingMode.CRUISING, fromM, v) != 0.0) {
                return false;
            }
            return !course.forcesChangeAlongPieces() || Double.isInfinite(toM)
                    || eq.acceleration(DrivingMode.CRUISING, toM, v) == 0.0;
        } finally {
            course.limitTrackTo(Double.POSITIVE_INFINITY);
        }
    }

    /**
     * At full traction at the balancing speed: on to the next breakpoint, the braking point or the end of
     * the time allowed at constant speed, if the forces still balance at the end (the strip's resistance
     * changes along the way); null otherwise. Traction work is the effort times the distance.
     */
    Piece fullPowerCruise(double[] y, double v, double maxDurationS, double rate, double h) {
        Course course = cab.course;
        double nextM = cab.nextM;
        double s = y[MotionIntegrator.POSITION];
        double to = Math.min(nextM, s + v * maxDurationS);
        if (Double.isInfinite(to)) {
            return null;
        }
        double probe = to - Course.rounding(to);
        Piece.Ending ending = to == nextM ? Piece.Ending.BREAKPOINT : Piece.Ending.TIME;
        if (probe > s && course.envelopeAt(probe) < v) {
            cruiseMps = v;
            double sb = cab.solver.solve(ROOT_EVALUATIONS, envelopeMinusSpeed, s, probe);
            if (sb < to) {
                to = sb;
                ending = Piece.Ending.BRAKING_POINT;
            }
            if (to - s <= Course.rounding(s)) {
                return commitment.startBraking(y, maxDurationS, h);
            }
        }
        MotionEquation eq = course.equation();
        course.limitTrackTo(nextM);
        double aEnd = eq.acceleration(DrivingMode.ACCELERATING, Math.max(s, probe), v);
        double effortN = eq.lastTractionN();
        course.limitTrackTo(Double.POSITIVE_INFINITY);
        if (Math.abs(aEnd) > -rate * BALANCE * v) {
            return null;
        }
        double dt = Math.min((to - s) / v, maxDurationS);
        y[MotionIntegrator.POSITION] = ending == Piece.Ending.TIME ? s + v * dt : to;
        y[MotionIntegrator.WORK] += effortN * (y[MotionIntegrator.POSITION] - s);
        cab.piece.constantAcceleration = true;
        return cab.finish(y, DrivingMode.ACCELERATING, dt, ending);
    }

    /**
     * Traction work of a balanced cruise from a to b: traction equals the resistance where that is
     * positive, and the resistance is linear in position between breakpoints, so the integral of
     * its positive part is exact.
     */
    private double cruiseWorkJ(double a, double b, double v, double nextM) {
        Course course = cab.course;
        MotionEquation eq = course.equation();
        course.limitTrackTo(nextM);
        double ra = eq.resistanceN(a, v);
        double rb = eq.resistanceN(b, v);
        course.limitTrackTo(Double.POSITIVE_INFINITY);
        double length = b - a;
        if (ra >= 0.0 && rb >= 0.0) {
            return 0.5 * (ra + rb) * length;
        }
        if (ra <= 0.0 && rb <= 0.0) {
            return 0.0;
        }
        double p = Math.max(ra, rb);
        return 0.5 * p * p / (p - Math.min(ra, rb)) * length;
    }
}
