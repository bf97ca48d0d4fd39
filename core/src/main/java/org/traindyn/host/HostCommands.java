package org.traindyn.host;

import org.traindyn.driving.Course;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.motion.MotionPiece;

/**
 * How a host is given the commands of a plan, chosen from what it declares ({@link HostCapabilities}) when it is
 * added: a host planned again within the period runs the plan's first piece and is planned again at its end; a host
 * kept to one command a period gets the period's mean, begins braking for a stop within the period at once, and
 * (if it can) brakes to its stop target by itself. A host that refuses a re-plan is commanded coarsely from then on.
 * A host that cannot be told 0 m/s while it moves reaches its stop point at its crawl speed.
 */
abstract class HostCommands {

    final HostCapabilities capabilities;

    HostCommands(HostCapabilities capabilities) {
        this.capabilities = capabilities;
    }

    /**
     * @param capabilities what the host declares
     * @param replannable whether it is (still) planned again within a period
     * @return the way to command it
     */
    static HostCommands of(HostCapabilities capabilities, boolean replannable) {
        if (replannable) {
            return new Replanned(capabilities);
        }
        return capabilities.stopAtTargetByDeceleration() ? new OnePerPeriodOwnStop(capabilities)
                : new OnePerPeriod(capabilities);
    }

    /** @return true for a host kept to one command a period */
    abstract boolean coarse();

    /**
     * Asks the host for a re-plan.
     *
     * @param st the train
     * @param delayS after how long, s
     * @return true if the host will call back
     */
    abstract boolean replan(HostedTrain st, double delayS);

    /**
     * Gives the host the commands of a plan.
     *
     * @param st the train
     * @param p the plan
     * @param c the course it was planned on
     * @param stopM where the train must stand on the course, m (+∞ if nowhere)
     * @param toStop metres from the head to where it must stand
     * @param toTarget metres from the head to its stop target
     * @param brakingForStopAtStart whether the train was braking for its stop point already when the plan began
     * @param periodKnown whether two calculations have shown the period
     * @return true if the host was told to hold its speed for the whole period on a cruise, so that the engine may
     *     leave it alone until the cruise could end
     */
    boolean issue(HostedTrain st, PeriodPlan p, Course c, double stopM, double toStop, double toTarget,
                  boolean brakingForStopAtStart, boolean periodKnown) {
        double v0 = p.startSpeedMps;
        double s0 = p.startM;
        if (p.firstPieceEndsWithin(periodKnown) && ((p.holds && periodKnown) || (p.firstEndSpeedMps > 0.0
                && (p.askedReplan ? p.willReplan : st.commands.replan(st, p.firstS))))) {
            // Exact: the host runs the first piece, then holds its speed or is planned again.
            c.restoreCommitment(p.commitmentAfterFirst);
            command(st, v0, p.firstEndSpeedMps, p.firstS, p.firstEndM - s0);
            return false;
        }
        if (!Double.isNaN(p.haltS)) {
            command(st, v0, 0.0, p.haltS, p.haltM - s0);
            return false;
        }
        command(st, v0, p.endSpeedMps, p.horizonS, p.endM - s0);
        return periodKnown && p.firstMode == DrivingMode.CRUISING && p.holds && p.firstS >= p.horizonS - 1e-9
                && p.firstEndSpeedMps == v0 && v0 > 0.0;
    }

    /**
     * Gives a host that runs closed-form pieces the plan's first piece to run to its natural end, and asks for a
     * re-plan there: for a host planned again within the period only.
     *
     * @param st the train
     * @param p the plan, its first piece driven to its natural end
     * @param c the course it was planned on
     * @return true if the host was given the piece (false: it has no closed form, command as usual)
     */
    boolean issueWholePiece(HostedTrain st, PeriodPlan p, Course c) {
        return false;
    }

    /**
     * Tells the host to run a piece of the plan, or, for a host that cannot be told 0 m/s while it
     * moves, a piece that ends at its crawl speed instead of at a halt.
     */
    final void command(HostedTrain st, double v0, double v1, double durationS, double distanceM) {
        if (v1 == 0.0 && v0 > 0.0 && !capabilities.zeroSpeedWhileMoving()) {
            double crawl = Math.min(v0, capabilities.crawlSpeedMps());
            st.train.driveMps(durationS > 0.0 ? (crawl - v0) / durationS : 0.0, crawl);
            return;
        }
        instruct(st.train, v0, v1, durationS, distanceM);
    }

    /**
     * Tells the host to run a piece of the plan: from v0 to v1 over T seconds and D metres. The
     * host changes its speed at a constant acceleration and then holds the new speed; choosing when
     * it reaches v1 (the acceleration), it ends the piece where the plan does as well as at its
     * speed, whenever the plan's distance lies between the straight change and the sudden one
     * (a speed curve that flattens out, as under traction or braking against growing resistance).
     * Otherwise the change takes the whole piece.
     */
    private static void instruct(TrainHost train, double v0, double v1, double durationS, double distanceM) {
        double a = 0.0;
        if (v1 != v0 && durationS > 0.0) {
            double straight = 0.5 * (v0 + v1) * durationS;
            double reach = 2.0 * (v1 * durationS - distanceM) / (v1 - v0);
            // Within a nanometre of the straight change (rounding), the straight change: its acceleration is exact.
            a = Math.abs(distanceM - straight) > 1e-9 && reach > 1e-12 && reach < durationS
                    ? (v1 - v0) / reach : (v1 - v0) / durationS;
        }
        train.driveMps(a, v1);
    }

    /** A host planned again within the period (our DynTrain): asked for a re-plan at the end of each piece. */
    static final class Replanned extends HostCommands {

        Replanned(HostCapabilities capabilities) {
            super(capabilities);
        }

        @Override
        boolean coarse() {
            return false;
        }

        @Override
        boolean replan(HostedTrain st, double delayS) {
            boolean will = st.train.requestReplanS(delayS);
            if (!will) {
                // One that refuses is driven coarsely from then on.
                st.commands = HostCommands.of(capabilities, false);
            }
            return will;
        }

        @Override
        boolean issueWholePiece(HostedTrain st, PeriodPlan p, Course c) {
            if (ExactPieces.partAgrees(p) || ExactPieces.chainAgrees(p)) {
                c.restoreCommitment(p.commitmentAfterFirst);
                if (p.firstPart != null) {
                    st.train.drivePiece(p.firstPart, p.firstS);
                } else {
                    st.train.driveChain(p.firstChain);
                }
                if (p.firstEndSpeedMps > 0.0 && !p.askedReplan) {
                    st.commands.replan(st, p.firstS);
                }
                return true;
            }
            MotionPiece piece = ExactPieces.firstPiece(st, p);
            if (piece == null) {
                return false;
            }
            c.restoreCommitment(p.commitmentAfterFirst);
            st.train.drivePiece(piece, p.firstS);
            if (p.firstEndSpeedMps > 0.0 && !p.askedReplan) {
                st.commands.replan(st, p.firstS);
            }
            return true;
        }
    }

    /** A host kept to one acceleration and target speed a period (the paper's). */
    static class OnePerPeriod extends HostCommands {

        OnePerPeriod(HostCapabilities capabilities) {
            super(capabilities);
        }

        @Override
        final boolean coarse() {
            return true;
        }

        @Override
        final boolean replan(HostedTrain st, double delayS) {
            return false;
        }

        @Override
        boolean issue(HostedTrain st, PeriodPlan p, Course c, double stopM, double toStop, double toTarget,
                      boolean brakingForStopAtStart, boolean periodKnown) {
            double v0 = p.startSpeedMps;
            double s0 = p.startM;
            if (!brakingForStopAtStart && v0 > 0.0 && stopM > s0 && (c.isBrakingForStop() || p.haltedAtStop)) {
                // A host that keeps one acceleration for the period cannot begin braking within it: it
                // begins now, at the deceleration that stands it exactly at the stop point (less than
                // the brakes guarantee, since the braking point still lies ahead); a host that cannot be
                // told 0 m/s while moving reaches the stop point at its crawl speed instead.
                c.commitToStop();
                st.mode = DrivingMode.BRAKING;
                double arrival = capabilities.zeroSpeedWhileMoving() ? 0.0
                        : Math.min(v0, capabilities.crawlSpeedMps());
                st.train.driveMps(-(v0 * v0 - arrival * arrival) / (2.0 * (stopM - s0)), arrival);
                return false;
            }
            return super.issue(st, p, c, stopM, toStop, toTarget, brakingForStopAtStart, periodKnown);
        }
    }

    /** A host kept to one command a period that brakes to its stop target by itself (AnyLogic's "decelerate and stop"). */
    static final class OnePerPeriodOwnStop extends OnePerPeriod {

        OnePerPeriodOwnStop(HostCapabilities capabilities) {
            super(capabilities);
        }

        @Override
        boolean issue(HostedTrain st, PeriodPlan p, Course c, double stopM, double toStop, double toTarget,
                      boolean brakingForStopAtStart, boolean periodKnown) {
            double v0 = p.startSpeedMps;
            double s0 = p.startM;
            if (v0 > 0.0 && stopM > s0 && toStop >= toTarget - 1e-6
                    && (brakingForStopAtStart || c.isBrakingForStop() || p.haltedAtStop)) {
                // The braking point falls in this period and the host can stop at its target by itself:
                // it keeps the period's first piece until its own braking point, then brakes on the same
                // curve the plan brakes on (the deceleration the brakes guarantee), so the halt is as
                // exact as the host, whatever the period.
                c.commitToStop();
                st.mode = DrivingMode.BRAKING;
                double needed = v0 * v0 / (2.0 * (stopM - s0));
                double decel = Math.max(c.stopDecelerationMps2(), needed);
                if (p.firstMode == DrivingMode.BRAKING || needed >= decel) {
                    st.train.driveMps(0.0, v0);
                } else if (p.brakingFromS > 0.0) {
                    // Up to the plan's braking point in one command (the plan may cut it in several pieces), so
                    // that the host's own braking point is the plan's.
                    command(st, v0, p.brakingFromMps, p.brakingFromS, p.brakingFromM - s0);
                } else {
                    command(st, v0, p.firstEndSpeedMps, p.firstS, p.firstEndM - s0);
                }
                st.train.brakeToStopTargetMps2(decel);
                st.handedOver = true;
                return false;
            }
            return super.issue(st, p, c, stopM, toStop, toTarget, brakingForStopAtStart, periodKnown);
        }
    }
}
