package org.traindyn.host;

import org.traindyn.driving.Course;
import org.traindyn.driving.Driver;
import org.traindyn.driving.Piece;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.integration.MotionIntegrator;

/**
 * A train told to hold its speed for a whole period, at a speed it holds exactly (a balanced cruise), is left alone
 * by the calculations that follow for as long as nothing of its course (a breakpoint, the braking curve of a lower
 * limit or of its stop point) could end the cruise: its plan would be the same cruise again. A moving-block follower
 * holding on the curve of the train ahead holds on as long as the driver finds a plan would give it that cruise.
 */
final class CruiseHold {

    /**
     * The longest a moving-block follower keeps its run clear of its braking point, s: the time to the next
     * calculation up to this (a longer period would keep followers far apart); with a longer period it is planned
     * again within it, at its braking point.
     */
    static final double MAX_FOLLOWING_LEAD_S = 1.0;

    /** The state a hold's cruise is driven from, apart from the planner's. */
    private final double[] hold = new double[MotionIntegrator.STATE_SIZE];

    /**
     * Finds how long the cruise the train was just told to hold lasts before anything of its course could end it,
     * and starts the hold if it lasts.
     *
     * @param st the train
     * @param c its course
     * @param d the driver
     * @param time model time now, s
     * @param s0 where it is on its course, m
     * @param v0 the speed it holds, m/s
     * @param toStop metres to where it must stand
     * @param toTarget metres to its stop target
     * @param onRoute whether the course runs along its route
     * @param periodS the calculation period, s
     * @param maxStepS the longest integration step, s
     * @param version the track features' version the course was made from
     */
    void start(HostedTrain st, Course c, Driver d, double time, double s0, double v0, double toStop, double toTarget,
               boolean onRoute, double periodS, double maxStepS, long version) {
        int commitment = c.commitment();
        hold[MotionIntegrator.POSITION] = s0;
        hold[MotionIntegrator.SPEED] = v0;
        hold[MotionIntegrator.WORK] = 0.0;
        if (!Double.isNaN(c.movingLeadS())) {
            c.setMovingLeadS(Math.min(periodS, MAX_FOLLOWING_LEAD_S));
        }
        Piece p = d.drive(c, hold, st.requiredMps, Double.POSITIVE_INFINITY, maxStepS);
        c.restoreCommitment(commitment);
        if (p.mode() != DrivingMode.CRUISING || !p.isConstantAcceleration() || p.endSpeedMps() != v0
                || !(p.durationS() > 0.0)) {
            return;
        }
        st.holding = true;
        st.leadHold = onRoute && !Double.isNaN(c.movingLeadS());
        st.holdSinceS = time;
        st.holdUntilS = time + p.durationS();
        st.holdSpeedMps = v0;
        st.holdFromM = onRoute ? s0 : Double.NaN;
        st.holdStopM = toStop;
        st.holdTargetM = toTarget;
        st.holdCourseVersion = version;
    }

    /**
     * Whether a train holding its speed may be left alone for the period that starts now: it still holds exactly
     * that speed on the same course with the same required speed, the period ends before the cruise could end, and
     * its stop point and stop target have come no nearer (they only move away, as a train ahead runs on or an
     * authority grows; what moves them nearer ends the hold). A follower holding on the curve of its lead holds on as
     * long as the driver finds that a plan would give it that cruise through the period
     * ({@link Driver#holdsOnMovingLeadCurve}). The state of the last calculation is brought up to now, as a
     * calculation would leave it.
     *
     * @param st the train
     * @param time model time now, s
     * @param horizonS how long the period runs, s
     * @param version the track features' version now
     * @param periodKnown whether two calculations have shown the period
     * @param d the driver
     * @return true if the train may be left alone
     */
    boolean stillHolds(HostedTrain st, double time, double horizonS, long version, boolean periodKnown, Driver d) {
        if (!st.holding) {
            return false;
        }
        TrainHost train = st.train;
        boolean cruiseEnds = time + horizonS > st.holdUntilS - 1e-9;
        if ((cruiseEnds && !st.leadHold) || st.holdCourseVersion != version
                || train.trainCharacteristics() != st.courseCharacteristics || st.handedOver) {
            return false;
        }
        double v = train.speedMps();
        if (v != st.holdSpeedMps) {
            return false;
        }
        double travelled;
        double s;
        if (Double.isNaN(st.holdFromM)) {
            if (train.wayRoute() != null || train.trackKey() != st.courseKey
                    || train.headsTowardsTrackEnd() != st.courseForward) {
                return false;
            }
            travelled = v * (time - st.holdSinceS);
            s = 0.0;
        } else {
            if (train.wayRoute() != st.courseKey) {
                return false;
            }
            s = train.wayDistanceM();
            travelled = s - st.holdFromM;
            if (!(travelled >= 0.0)) {
                return false;
            }
        }
        double toStop = train.stopDistanceM();
        double toTarget = train.stopTargetDistanceM();
        double slack = 1e-9 * Math.max(1.0, Math.abs(s));
        boolean nearer = !(toStop + travelled >= st.holdStopM - slack) || !(toTarget + travelled >= st.holdTargetM - slack)
                || (toStop < toTarget - 1e-6) != (st.holdStopM < st.holdTargetM - 1e-6);
        if (cruiseEnds || nearer) {
            // A follower on the curve of its lead: the rear ahead has run on about as far as it has. It holds on
            // if a plan now would give it the same cruise through the period (on the curve of its lead, no
            // breakpoint within the run), which the driver decides as a plan would.
            if (!st.leadHold || Double.isNaN(st.holdFromM) || !periodKnown || !(toStop < toTarget - 1e-6)) {
                return false;
            }
            Course c = st.course;
            c.setStop(s + toStop, Course.StopKind.MOVING, s, v);
            c.setMovingLeadS(Math.min(horizonS, MAX_FOLLOWING_LEAD_S));
            if (!d.holdsOnMovingLeadCurve(c, s, v, st.requiredMps, horizonS)) {
                return false;
            }
            st.holdUntilS = time + horizonS;
        }
        if (st.mode != DrivingMode.CRUISING) {
            // Only when it changes: a reference stored into an object of the old generation is a write barrier's
            // work under G1 (a card to refine), which at 10,000 held trains cost ten times the whole check.
            st.mode = DrivingMode.CRUISING;
        }
        st.lastTimeS = time;
        st.positionAtCalculation = s;
        st.speedAtCalculation = v;
        return true;
    }
}
