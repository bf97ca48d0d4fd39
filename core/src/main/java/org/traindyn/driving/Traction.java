package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.BALANCE;
import static org.traindyn.driving.DrivingTolerances.CORNER_REACH;
import static org.traindyn.driving.DrivingTolerances.CRAWL_MPS;
import static org.traindyn.driving.DrivingTolerances.CRAWL_SAMPLES;
import static org.traindyn.driving.DrivingTolerances.CRAWL_TIME_S;
import static org.traindyn.driving.DrivingTolerances.CREEP_BALANCE;
import static org.traindyn.driving.DrivingTolerances.MAX_RETRIES;
import static org.traindyn.driving.DrivingTolerances.RETRY_SHARE;
import static org.traindyn.driving.DrivingTolerances.SPEED_EPS_MPS;
import static org.traindyn.driving.DrivingTolerances.START_OVER_CHANGE_M;
import static org.traindyn.driving.DrivingTolerances.STIFFNESS_FOR_CREEP;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionEvent;
import org.traindyn.physics.integration.MotionIntegrator;

/**
 * Traction: full power up to the allowed speed, and holding it (at full power on a climb where it cannot be held).
 * A train at its balancing speed runs on as a {@link Cruise} or a {@link BalancedCreep}; one that full power cannot
 * move on has stalled ({@link #crawls}).
 */
final class Traction {

    private final Cab cab;
    private final Cruise cruise;
    private final BalancedCreep creep;
    /** Full power in closed form, with a method exact there; null otherwise. */
    private final ClosedFormTraction exact;
    private final double[] retry = new double[MotionIntegrator.STATE_SIZE];

    /**
     * @param drivenWith the driver's cab
     * @param atConstantSpeed cruising where the forces balance
     * @param balancedCreep creeping at the balancing speed under the strip
     */
    Traction(Cab drivenWith, Cruise atConstantSpeed, BalancedCreep balancedCreep) {
        this.cab = drivenWith;
        this.cruise = atConstantSpeed;
        this.creep = balancedCreep;
        this.exact = drivenWith.exact() ? new ClosedFormTraction(drivenWith, atConstantSpeed) : null;
    }

    /** Full traction from the state, or a stall where the train at rest cannot start. */
    Piece accelerate(double[] y, double limit, double maxDurationS, double h) {
        MotionEquation eq = cab.course.equation();
        double s = y[MotionIntegrator.POSITION];
        Piece over = overAChange(y, limit, maxDurationS);
        if (over != null) {
            return over;
        }
        if (y[MotionIntegrator.SPEED] == 0.0 && !(eq.acceleration(DrivingMode.ACCELERATING, s, 0.0) > 0.0)) {
            return cab.finish(y, DrivingMode.ACCELERATING, 0.0, Piece.Ending.STALL);
        }
        return fullPower(y, limit, h, maxDurationS);
    }

    /**
     * A train that full traction does not accelerate where it is, within {@link DrivingTolerances#START_OVER_CHANGE_M}
     * before a change of the track beyond which it does, at rest or no faster than it would be from rest there: the
     * stretch to the change is one piece at the constant acceleration found beyond it (issue 26: a stop a fraction of
     * a millimetre before the end of a climb stalled a train that its full effort accelerates beyond at 0.2-0.6
     * m/s²). Null where the rule does not apply.
     */
    private Piece overAChange(double[] y, double limit, double maxDurationS) {
        Course course = cab.course;
        double s = y[MotionIntegrator.POSITION];
        double v = y[MotionIntegrator.SPEED];
        double change = course.trackChangeAfter(s);
        double stop = course.stopM();
        if (!(change - s <= START_OVER_CHANGE_M) || !(change < stop - Course.rounding(stop))) {
            return null;
        }
        MotionEquation eq = course.equation();
        if (eq.acceleration(DrivingMode.ACCELERATING, s, v) > 0.0) {
            return null;
        }
        double a = eq.acceleration(DrivingMode.ACCELERATING, change, v);
        double effortN = eq.lastTractionN();
        if (!(a > 0.0) || v * v > 2.0 * a * START_OVER_CHANGE_M || crawls(eq, change, v, a)) {
            return null;
        }
        // A breakpoint before the change (a point of interest, a limit's start) ends the piece there. A change within
        // rounding of the train, which a piece ending at it would be snapped back from to the stop the train stands at,
        // is run past by two roundings.
        double reach = Course.rounding(change);
        double end = change - s <= reach ? change + 2.0 * reach : Math.min(change, Math.max(cab.nextM, s));
        if (!(end < stop - Course.rounding(stop))) {
            return null;
        }
        double v1 = Math.sqrt(v * v + 2.0 * a * (end - s));
        if (v1 > limit) {
            return null;
        }
        double t = (v1 - v) / a;
        Piece.Ending ending = Piece.Ending.BREAKPOINT;
        if (t > maxDurationS) {
            t = maxDurationS;
            v1 = v + a * t;
            end = Math.min(end, s + 0.5 * (v + v1) * t);
            ending = Piece.Ending.TIME;
        }
        cab.piece.constantAcceleration = true;
        y[MotionIntegrator.POSITION] = end;
        y[MotionIntegrator.SPEED] = v1;
        y[MotionIntegrator.WORK] += effortN * (end - s);
        return cab.finish(y, DrivingMode.ACCELERATING, t, ending);
    }

    /**
     * Whether a train at full traction below {@link DrivingTolerances#CRAWL_MPS} has stalled: at that speed it slows
     * where it is, or its acceleration (the larger of its present one and the one at that speed) would not bring it
     * there within {@link DrivingTolerances#CRAWL_TIME_S}.
     *
     * @param eq the forces, the track read on the side the train runs on
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @param accelerationMps2 the acceleration at full traction at that speed, m/s²
     * @return whether it crawls slower than any railway runs
     */
    static boolean crawls(MotionEquation eq, double positionM, double speedMps, double accelerationMps2) {
        if (!(speedMps < CRAWL_MPS)) {
            return false;
        }
        double atCrawl = eq.acceleration(DrivingMode.ACCELERATING, positionM, CRAWL_MPS);
        if (!(atCrawl > 0.0) || Math.max(accelerationMps2, atCrawl) * CRAWL_TIME_S < CRAWL_MPS - speedMps) {
            return true;
        }
        // Full power brings the train to the crawl speed only if it accelerates all the way there: a tractive
        // effort of many points may balance below it and accelerate again above, and the train would be integrated
        // at a creep no railway runs at, a step per time constant.
        for (int k = 1; k < CRAWL_SAMPLES; k++) {
            double u = speedMps + (CRAWL_MPS - speedMps) * k / CRAWL_SAMPLES;
            if (!(eq.acceleration(DrivingMode.ACCELERATING, positionM, u) > 0.0)) {
                return true;
            }
        }
        return false;
    }

    /**
     * Full traction until the limit, a braking curve, a breakpoint or a corner of the tractive effort.
     * A train that has reached its balancing speed on a climb (within a billionth) runs on at it to the
     * next breakpoint as a cruise does, exactly and in one piece, so that the work of a crawl does not
     * grow with its length (its steps are no longer than the time constant, see {@link Cab#integrate}).
     */
    private Piece fullPower(double[] y, double limit, double h, double maxDurationS) {
        if (exact != null) {
            Piece p = exact.fullPower(y, limit, maxDurationS, h);
            if (p != null) {
                return p;
            }
        }
        Course course = cab.course;
        cab.limitReached.rearm(limit);
        double s = y[MotionIntegrator.POSITION];
        double v = y[MotionIntegrator.SPEED];
        MotionEquation eq = course.equation();
        course.limitTrackTo(cab.nextM);
        double a = eq.acceleration(DrivingMode.ACCELERATING, s, v);
        double traction = eq.lastTractionN();
        double rate = StepCap.speedRate(eq, DrivingMode.ACCELERATING, s, v, a);
        boolean crawl = crawls(eq, s, v, a);
        course.limitTrackTo(Double.POSITIVE_INFINITY);
        if (crawl) {
            return cab.finish(y, DrivingMode.ACCELERATING, 0.0, Piece.Ending.STALL);
        }
        if (rate < 0.0 && v > 0.0 && Math.abs(a) <= -rate * BALANCE * v) {
            Piece p = cruise.fullPowerCruise(y, v, maxDurationS, rate, h);
            if (p != null) {
                return p;
            }
        }
        double creepRate = course.forcesChangeAlongPieces() && v > 0.0 ? creep.creepRate(s, v, a) : Double.NaN;
        if (creepRate < 0.0 && -creepRate * h > STIFFNESS_FOR_CREEP
                && Math.abs(a) <= -creepRate * CREEP_BALANCE * v) {
            Piece p = creep.creep(y, v, limit, maxDurationS, h);
            if (p != null) {
                return p;
            }
        }
        double cornerBelowMps = course.effortCornerBelow(v);
        double cornerAboveMps = course.effortCornerAbove(v);
        cab.cornerBelow.rearm(cornerBelowMps);
        cab.cornerAbove.rearm(cornerAboveMps);
        // A step whose stages reach far beyond the next corner of the tractive effort reads the other slope there,
        // and its end may lie on the wrong side of the corner, so that the crossing goes unseen (a dense table at low
        // speed, a train at its limit slowing at full power, whose steps come back above the limit again and
        // again). The step goes at most half as far again as the corner at its starting acceleration: its end is
        // beyond it, and the crossing is located.
        double toCorner = a < 0.0 ? v - cornerBelowMps : a > 0.0 ? cornerAboveMps - v : Double.POSITIVE_INFINITY;
        if (toCorner > 0.0 && toCorner < Double.POSITIVE_INFINITY) {
            h = Math.min(h, CORNER_REACH * toCorner / Math.abs(a));
        }
        double dt = integrateUnderTraction(DrivingMode.ACCELERATING, y, h, cab.toLimit, limit, a, traction, rate);
        if (cab.halted()) {
            cab.piece.ending = Piece.Ending.STALL;
        }
        return cab.finish(y, DrivingMode.ACCELERATING, dt, cab.piece.ending);
    }

    /**
     * A step under traction (full power, or holding the limit), taken again shorter, a quarter each time, while
     * its end contradicts the forces: above the limit with no crossing of it found (the speed fell, then rose
     * again past it within the step: a tractive effort that grows steeply as the speed falls), or at rest where
     * full traction would start the train (a long step from a speed whose acceleration is zero at its start,
     * as a cruise entering a climb under the strip's averaging, overshot below zero; or a table's corner at
     * 0 km/h met on the way down). Such a step would end far above the limit, or halt the train mid-leg.
     */
    private double integrateUnderTraction(DrivingMode mode, double[] y, double h, MotionEvent[] events,
                                          double limit, double startAccelerationMps2, double startTractionN,
                                          double startRatePerS) {
        Piece piece = cab.piece;
        System.arraycopy(y, 0, retry, 0, retry.length);
        Piece.Ending ending = piece.ending;
        double step = h;
        // Where the forces do not change between breakpoints (the point mass) the speed obeys dv/dt = a(v) alone
        // and cannot turn: a step that ends against the sign of its starting acceleration, or back at its
        // starting speed through the limit event, has read the forces beyond a corner of the tractive effort (a
        // train at its limit slowing at full power would come back to it step after step).
        boolean autonomous = !cab.course.forcesChangeAlongPieces() && startAccelerationMps2 != 0.0
                && !Double.isNaN(startAccelerationMps2);
        for (int attempt = 0; ; attempt++) {
            // Every attempt starts from the same state: the forces found there serve each one.
            double dt = cab.integrateFrom(mode, y, step, events, startAccelerationMps2, startTractionN,
                    startRatePerS);
            boolean over = y[MotionIntegrator.SPEED] > limit + SPEED_EPS_MPS;
            // At rest by the halt, or by the tractive effort's first corner when the table starts at 0 km/h.
            boolean atRest = cab.halted() || y[MotionIntegrator.SPEED] <= 0.0;
            boolean falseHalt = atRest && !stalledAt(y[MotionIntegrator.POSITION]);
            double change = y[MotionIntegrator.SPEED] - retry[MotionIntegrator.SPEED];
            boolean turned = autonomous && (change * startAccelerationMps2 < 0.0
                    || change == 0.0 && piece.ending == Piece.Ending.LIMIT_REACHED);
            if (!(over || falseHalt || turned) || attempt >= MAX_RETRIES) {
                return dt;
            }
            System.arraycopy(retry, 0, y, 0, retry.length);
            piece.ending = ending;
            step *= RETRY_SHARE;
        }
    }

    /** Whether full traction at rest at a position leaves the train standing, or creeping (see {@link #crawls}). */
    private boolean stalledAt(double positionM) {
        Course course = cab.course;
        course.limitTrackTo(cab.nextM);
        try {
            MotionEquation eq = course.equation();
            double a0 = eq.acceleration(DrivingMode.ACCELERATING, positionM, 0.0);
            return !(a0 > 0.0) || crawls(eq, positionM, 0.0, a0);
        } finally {
            course.limitTrackTo(Double.POSITIVE_INFINITY);
        }
    }

    /** Holds the limit: exactly where the forces balance over the whole stretch, else by integration. */
    Piece hold(double[] y, double limit, double maxDurationS, double h) {
        Course course = cab.course;
        double nextM = cab.nextM;
        MotionEquation eq = course.equation();
        double s = y[MotionIntegrator.POSITION];
        double a0 = eq.acceleration(DrivingMode.CRUISING, s, limit);
        if (a0 > 0.0) {
            return cab.finish(y, DrivingMode.CRUISING, 0.0, Piece.Ending.LIMIT_NOT_HELD);
        }
        if (a0 < 0.0) {
            // Full power cannot hold the speed on this climb: it falls until the climb eases.
            return fullPower(y, limit, h, maxDurationS);
        }
        double end = Math.min(nextM, s + limit * maxDurationS);
        course.limitTrackTo(nextM);
        double endCheck = Double.isInfinite(end) ? s : end;
        boolean balanced = eq.acceleration(DrivingMode.CRUISING, endCheck, limit) == 0.0;
        course.limitTrackTo(Double.POSITIVE_INFINITY);
        if (!balanced) {
            double dt = integrateUnderTraction(DrivingMode.CRUISING, y, h, cab.watchCurves, limit, Double.NaN,
                    Double.NaN, Double.NaN);
            if (y[MotionIntegrator.SPEED] > limit + SPEED_EPS_MPS) {
                cab.piece.ending = Piece.Ending.LIMIT_NOT_HELD;
            } else if (cab.halted()) {
                // Full power could not hold the speed on the climb, and the train has come to a stand there.
                cab.piece.ending = Piece.Ending.STALL;
            }
            return cab.finish(y, DrivingMode.CRUISING, dt, cab.piece.ending);
        }
        return exact != null ? cruise.cruiseThrough(y, limit, maxDurationS, h)
                : cruise.cruise(y, limit, end, maxDurationS, h);
    }
}
