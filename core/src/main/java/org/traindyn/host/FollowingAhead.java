package org.traindyn.host;

import org.traindyn.driving.Course;
import org.traindyn.driving.Driver;
import org.traindyn.driving.Piece;
import org.traindyn.physics.integration.MotionIntegrator;

/**
 * The speed a follower on moving block holds when it is planned against the motion of the train ahead: the highest
 * that keeps it within braking distance of where the stop point behind that train's rear will be, at every instant
 * of a horizon. A trial plan reaches the speed at full power (or brakes to it) and holds it; it is checked on its
 * closed-form parts, each of which runs at one sign of acceleration, so that between two instants the speed lies
 * between its values there and the stop point is at least where it was at the first.
 */
final class FollowingAhead {

    /** Halvings of the range of speeds searched: the speed found is at most a 128th of it below the best. */
    private static final int SEARCH_STEPS = 7;
    /**
     * How far the speed the braking curve of the stop point ahead permits must exceed a speed held before the
     * follower is planned again, m/s (5 km/h, an ATO's margin): a hold on that curve lasts that long, no longer.
     */
    static final double RELEASE_MARGIN_MPS = 5.0 / 3.6;
    /** Halvings of the time to the release, once bracketed. */
    private static final int RELEASE_STEPS = 6;
    /** Halvings of a part's time before a trial that stays this close to the curve is taken as meeting it. */
    private static final int MAX_DEPTH = 16;
    /** Pieces of a trial plan before it is taken as unchecked (a plan reaches its speed and holds it in two). */
    private static final int MAX_TRIAL_PIECES = 12;

    private final double[] probe = new double[MotionIntegrator.STATE_SIZE];
    private final double[] speed = new double[1];

    // The search under way.
    private TrainHost train;
    private double nowS;
    private double stopM;
    private double decelerationMps2;
    private double s0M;

    /**
     * The highest speed to hold, up to a cap, that keeps the follower within braking distance of the moving stop
     * point over the horizon; the course is left with its stop set at the stop target.
     *
     * @param driver the driver that follows the closed forms
     * @param c the follower's course
     * @param train the follower
     * @param timeS model time now, s
     * @param s0 its head, route distance, m
     * @param v0 its speed, m/s
     * @param toStop metres to the stop point behind the rear ahead now
     * @param toTarget metres to its stop target, +∞ if none
     * @param capMps the highest speed it may be told to hold, m/s
     * @param horizonS how far ahead it is checked, s
     * @return the speed, m/s; NaN if the follower is already nearer than its braking distance (or the motion ahead is
     *     not known)
     */
    double heldSpeedMps(Driver driver, Course c, TrainHost train, double timeS, double s0, double v0, double toStop,
                        double toTarget, double capMps, double horizonS) {
        double furthest = train.stopAdvanceM(timeS + horizonS);
        if (!(furthest >= 0.0) || !(toStop > 0.0)) {
            return Double.NaN;
        }
        // The deceleration the brakes guarantee up to where the stop point gets to, at the highest speed allowed.
        c.setStop(s0 + toStop + furthest, Course.StopKind.MOVING, s0, Math.max(v0, capMps));
        double b = c.stopDecelerationMps2();
        if (!(b > 0.0) || toStop - v0 * v0 / (2.0 * b) < 0.0) {
            return Double.NaN;
        }
        this.train = train;
        this.nowS = timeS;
        this.stopM = s0 + toStop;
        this.decelerationMps2 = b;
        c.setStop(toTarget == Double.POSITIVE_INFINITY ? toTarget : s0 + toTarget, Course.StopKind.EXACT, s0, v0);
        c.setMovingLeadS(Double.NaN);
        double lo;
        double hi;
        double up = Math.min(capMps, v0 + RELEASE_MARGIN_MPS);
        if (v0 < capMps && clearAt(driver, c, s0, v0, up, horizonS)) {
            // A higher speed is taken if it is a margin higher, at least. A trial is the less clear the higher its
            // speed (it is nowhere behind a lower one, nor slower), so holding the speed now is clear as well.
            if (up == capMps || clearAt(driver, c, s0, v0, capMps, horizonS)) {
                this.s0M = s0;
                return capMps;
            }
            lo = up;
            hi = capMps;
        } else if (v0 < capMps && (v0 == 0.0 || clearAt(driver, c, s0, v0, v0, horizonS))) {
            this.s0M = s0;
            return v0;
        } else if (v0 >= capMps && clearAt(driver, c, s0, v0, capMps, horizonS)) {
            this.s0M = s0;
            return capMps;
        } else {
            // Braking to a halt keeps it within braking distance: its brakes do at least what the curve counts on.
            lo = 0.0;
            hi = Math.min(v0, capMps);
        }
        for (int k = 0; k < SEARCH_STEPS; k++) {
            double mid = 0.5 * (lo + hi);
            if (clearAt(driver, c, s0, v0, mid, horizonS)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        this.s0M = s0;
        return lo;
    }

    /**
     * How long a follower may hold a speed it has now (the speed to hold found just now by {@link #heldSpeedMps})
     * before the speed the braking curve of the moving stop point permits at its place exceeds it by
     * {@link #RELEASE_MARGIN_MPS}; it is planned again then. Found on doubling times from 1 s, then halving the last
     * bracket: a release found late only delays the next plan. Where the curve permits that much already, what holds
     * the speed back lies further on: it is held for the horizon (or until the train ahead changes its motion).
     *
     * @param speedMps the speed held, m/s
     * @param horizonS the longest, s
     * @return the time, s, at most the horizon
     */
    double releaseAfterS(double speedMps, double horizonS) {
        if (released(0.0, speedMps)) {
            // What holds it back lies further on (the train ahead will slow): held until that train's motion changes.
            return horizonS;
        }
        double lo = 0.0;
        double hi = Math.min(1.0, horizonS);
        while (!released(hi, speedMps)) {
            if (hi >= horizonS) {
                return horizonS;
            }
            lo = hi;
            hi = Math.min(2.0 * hi, horizonS);
        }
        for (int k = 0; k < RELEASE_STEPS; k++) {
            double mid = 0.5 * (lo + hi);
            if (released(mid, speedMps)) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        return hi;
    }

    private boolean released(double tauS, double speedMps) {
        double room = stopAt(tauS) - (s0M + speedMps * tauS);
        double permitted = room > 0.0 ? Math.sqrt(2.0 * decelerationMps2 * room) : 0.0;
        return permitted >= speedMps + RELEASE_MARGIN_MPS;
    }

    /** Whether a trial plan holding a speed stays within braking distance of the moving stop point to the horizon. */
    private boolean clearAt(Driver driver, Course c, double s0, double v0, double speedMps, double horizonS) {
        int commitment = c.commitment();
        probe[MotionIntegrator.POSITION] = s0;
        probe[MotionIntegrator.SPEED] = v0;
        probe[MotionIntegrator.WORK] = 0.0;
        double tau = 0.0;
        boolean clear = true;
        int n = 0;
        for (; clear && tau < horizonS - 1e-9 && n < MAX_TRIAL_PIECES; n++) {
            Piece p = driver.drive(c, probe, speedMps, horizonS - tau, PeriodPlanner.WHOLE_PIECE_CAP_S);
            double dt = p.durationS();
            if (p.ending() == Piece.Ending.STALL || p.ending() == Piece.Ending.LIMIT_NOT_HELD) {
                clear = false;
                break;
            }
            if (!(dt > 0.0)) {
                continue;
            }
            clear = clearOver(p, tau, dt);
            tau += dt;
        }
        c.restoreCommitment(commitment);
        return clear && (tau >= horizonS - 1e-9 || probe[MotionIntegrator.SPEED] == 0.0);
    }

    /** Whether a piece driven from a time of the trial stays clear, part by part. */
    private boolean clearOver(Piece p, double tau, double dt) {
        int parts = p.closedFormParts();
        if (parts == 0) {
            // A constant acceleration, or nothing known between its ends (integrated): checked as one part if known.
            return !Double.isNaN(p.speedAtMps(0.0)) && clearPart(p, tau, 0.0, dt);
        }
        for (int i = 0; i < parts; i++) {
            double a = p.closedFormPartStartS(i);
            double b = Math.min(dt, a + p.closedFormPartDurationS(i));
            if (b > a && !clearPart(p, tau, a, b)) {
                return false;
            }
        }
        return true;
    }

    /** Whether a part of a piece, over which the speed is monotonic, stays clear. */
    private boolean clearPart(Piece p, double tau, double a, double b) {
        double sa = p.positionAtM(a, speed);
        double va = speed[0];
        double stopA = stopAt(tau + a);
        if (stopA - sa - va * va / (2.0 * decelerationMps2) < 0.0) {
            return false;
        }
        double sb = p.positionAtM(b, speed);
        double vb = speed[0];
        double stopB = stopAt(tau + b);
        if (stopB - sb - vb * vb / (2.0 * decelerationMps2) < 0.0) {
            return false;
        }
        if (va == vb) {
            // A cruise behind a train that does not slow over it: the distance to the curve is convex in time.
            double vLa = train.stopSpeedIfNotSlowingMps(nowS + tau + a, nowS + tau + b);
            if (vLa >= 0.0) {
                double vLb = train.stopSpeedIfNotSlowingMps(nowS + tau + b, nowS + tau + b);
                double room = va * va / (2.0 * decelerationMps2);
                return clearConvex(p, tau, a, b, stopA - sa - room, stopB - sb - room, vLa, vLb, va, room, 0);
            }
        }
        return clearBetween(p, tau, a, b, va, stopA, vb, sb, 0);
    }

    /**
     * Whether a follower cruising at a speed stays clear between two times at which it is, behind a stop point that
     * does not slow: the gap to its braking curve is then convex in time, and bounded from below by its tangents at
     * both ends (the stop point's speed less the cruise's); else halved at the tangents' meeting point.
     *
     * @param ga the gap at the first time, m, &gt;= 0
     * @param gb the gap at the second, m, &gt;= 0
     * @param vLa the stop point's speed at the first time, m/s
     * @param vLb and at the second, m/s
     * @param v the cruise's speed, m/s
     * @param room its braking distance, m
     */
    private boolean clearConvex(Piece p, double tau, double a, double b, double ga, double gb, double vLa, double vLb,
                                double v, double room, int depth) {
        double da = vLa - v;
        double db = vLb - v;
        if (da >= 0.0 || db <= 0.0) {
            return true;
        }
        double x = (gb - ga - db * (b - a)) / (da - db);
        if (ga + da * x >= 0.0) {
            return true;
        }
        if (depth >= MAX_DEPTH) {
            return false;
        }
        double m = a + Math.max(0.01 * (b - a), Math.min(0.99 * (b - a), x));
        double gm = stopAt(tau + m) - p.positionAtM(m) - room;
        if (gm < 0.0) {
            return false;
        }
        double vLm = train.stopSpeedIfNotSlowingMps(nowS + tau + m, nowS + tau + m);
        return clearConvex(p, tau, a, m, ga, gm, vLa, vLm, v, room, depth + 1)
                && clearConvex(p, tau, m, b, gm, gb, vLm, vLb, v, room, depth + 1);
    }

    /**
     * Whether the follower stays within braking distance between two times of a piece over which its speed is
     * monotonic, both ends clear: at the first time's stop point (it only moves on), from the last time's place, at
     * the higher of the two speeds; else halved, a time where it is not clear ending the search.
     */
    private boolean clearBetween(Piece p, double tau, double a, double b, double va, double stopA, double vb,
                                 double sb, int depth) {
        double v = Math.max(va, vb);
        if (stopA - sb - v * v / (2.0 * decelerationMps2) >= 0.0) {
            return true;
        }
        if (depth >= MAX_DEPTH) {
            return false;
        }
        double m = 0.5 * (a + b);
        double sm = p.positionAtM(m, speed);
        double vm = speed[0];
        double stopM = stopAt(tau + m);
        if (stopM - sm - vm * vm / (2.0 * decelerationMps2) < 0.0) {
            return false;
        }
        return clearBetween(p, tau, a, m, va, stopA, vm, sm, depth + 1)
                && clearBetween(p, tau, m, b, vm, stopM, vb, sb, depth + 1);
    }

    /** The stop point at a time of the trial, route distance, m. */
    private double stopAt(double tauS) {
        return stopM + train.stopAdvanceM(nowS + tauS);
    }
}
