package org.traindyn.host;

import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;
import org.traindyn.driving.Course;
import org.traindyn.driving.Driver;
import org.traindyn.driving.Piece;
import org.traindyn.driving.SpeedLimitProfile;
import org.traindyn.network.TrackRoute;
import org.traindyn.physics.CurveResistanceFormula;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.ForceBreakdown;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.integration.ClosedFormIntegrator;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;

/**
 * The engine behind {@link org.traindyn.TrainDynamics}, which is its façade with the paper's names: the registered
 * trains, the track features, the settings, and the calculation that plans every train until the next one and
 * commands its host. Model authors use TrainDynamics; this class is public only so that the façade, in the package
 * above, can hold it. Not thread-safe: one simulation, one thread.
 */
public final class DynamicsEngine {

    /** Period assumed before two calculations have shown the real one, s (the paper's 1 s). */
    public static final double DEFAULT_PERIOD_S = 1.0;

    private final FeatureRegistry features = new FeatureRegistry();
    private DynamicsSettings settings = DynamicsSettings.DEFAULTS;
    private final Map<TrainHost, HostedTrain> states = new IdentityHashMap<>();
    private final List<TrainHost> order = new ArrayList<>();
    /** {@link #order} read-only, made once: hosts ask for it every period. */
    private final List<TrainHost> trainsView = Collections.unmodifiableList(order);
    /** The states in the order of {@link #order}, so that a calculation does not look trains up. */
    private final List<HostedTrain> stateList = new ArrayList<>();
    private final PeriodPlanner planner = new PeriodPlanner();
    private final CruiseHold holds = new CruiseHold();
    private final FollowingAhead following = new FollowingAhead();
    private Driver driver;
    /** The driver that follows the closed forms itself (chains of parts), for hosts that run them. */
    private Driver chainDriver;
    /** The state a trial drive runs from ({@link #trialDrive}). */
    private final double[] probe = new double[MotionIntegrator.STATE_SIZE];
    /** The trains of the calculation under way, copied so that a train leaving in its callback skips nobody. */
    private HostedTrain[] scan = new HostedTrain[16];
    private double periodS = DEFAULT_PERIOD_S;
    private double lastCalculationS = Double.NaN;
    /** True once the period has been set or measured between two calculations. */
    private boolean periodKnown;
    /** Plans made so far (see {@link #plans()}). */
    private long plans;

    // ---------------------------------------------------------------- track features and settings

    /**
     * Registers a curve on a track.
     *
     * @param track the track object (a polyline of ours, a host tool's track), compared by identity
     * @param radius curve radius, m
     */
    public void addArc(Object track, int radius) {
        features.arc(track, radius, settings.curveFormula());
    }

    /**
     * Registers a gradient on a track.
     *
     * @param track the track object, compared by identity
     * @param permille gradient, ‰, positive uphill in the track's own direction
     */
    public void addGradient(Object track, double permille) {
        features.gradient(track, permille);
    }

    /**
     * Registers a tunnel on a track.
     *
     * @param track the track object, compared by identity
     * @param singleTrack true for a single-track tunnel
     */
    public void addTunnel(Object track, boolean singleTrack) {
        features.tunnel(track, singleTrack);
    }

    /**
     * Registers a line speed limit on a track.
     *
     * @param track the track object, compared by identity
     * @param kmh speed limit, km/h, &gt; 0
     */
    public void addSpeedLimit(Object track, double kmh) {
        features.speedLimit(track, kmh);
    }

    /** @param formula curve resistance as a function of radius; registered curves are computed again */
    public void setCurveFormula(CurveResistanceFormula formula) {
        settings = settings.withCurveFormula(formula);
        features.recomputeCurves(formula);
    }

    /** @param model point mass at the head, or homogeneous strip (trains with a route only) */
    public void setMassModel(MassModel model) {
        settings = settings.withMassModel(model);
        features.changed();
    }

    /** @param factory makes the integrator for the speeds */
    public void setIntegrator(Supplier<MotionIntegrator> factory) {
        settings = settings.withIntegrator(factory);
        driver = null;
        chainDriver = null;
    }

    /**
     * Plans in closed form, or not: each piece driven to its natural end with exact steps where the forces allow
     * ({@link org.traindyn.physics.integration.ClosedFormIntegrator}), given to a host that runs closed-form pieces
     * (our DynTrain) to run exactly, and left alone by the calculations until it ends or what it was planned from
     * changes. Off by default (the classical Runge–Kutta method, pieces of at most the longest step).
     *
     * @param on true for closed form
     */
    public void setClosedForm(boolean on) {
        settings = settings.withClosedForm(on)
                .withIntegrator(on ? ClosedFormIntegrator::new : RungeKutta4Integrator::new);
        driver = null;
        chainDriver = null;
    }

    /**
     * The driving rule of a follower on moving block (an ATO's), in closed form: a braking piece is kept when the
     * train's authority grows (its stop point moves further away: the piece is conservative, hence safe) until the
     * speed the braking curve to the stop point as it is now permits at the train's position exceeds the train's own
     * speed by the margin; then the train is planned again. A stop point that comes nearer re-plans at once.
     *
     * @param marginMps the margin, m/s, &gt;= 0; NaN turns the rule off (the default: a braking follower is planned
     *                  again at every growth of its authority)
     */
    public void setFollowerReleaseMarginMps(double marginMps) {
        settings = settings.withFollowerReleaseMarginMps(marginMps);
    }

    /** @return the follower's release margin, m/s, NaN while the rule is off ({@link #setFollowerReleaseMarginMps}) */
    public double followerReleaseMarginMps() {
        return settings.followerReleaseMarginMps();
    }

    /**
     * Plans followers on moving block, in closed form (driven at events or calculated every period: the same plans),
     * against the motion of the train ahead rather than its rear as it is: each plan takes the highest speed to hold
     * (reached at full power) that keeps the follower within braking distance of where the rear ahead will be, at
     * every instant of the horizon; the follower is planned again when that speed is reached, when the curve ahead
     * permits 5 km/h more than the speed it holds, when the horizon ends, or when the train ahead is given a new
     * motion. Between, nobody looks at it. A follower that would have to slow is planned against the rear as it is,
     * a period at a time.
     *
     * @param seconds the horizon, s, &gt; 0; NaN turns it off (the default)
     */
    public void setFollowingHorizonS(double seconds) {
        settings = settings.withFollowingHorizonS(seconds);
    }

    /** @return the horizon of followers planned against the train ahead, s; NaN while off */
    public double followingHorizonS() {
        return settings.followingHorizonS();
    }

    /** @return true if trains are planned in closed form ({@link #setClosedForm}) */
    public boolean isClosedForm() {
        return settings.closedForm();
    }

    /** @param seconds the longest integration step inside one calculation period, s */
    public void setMaxStepS(double seconds) {
        settings = settings.withMaxStepS(seconds);
    }

    /**
     * @param seconds the period of the calculation, s, &gt; 0, used until successive calculations show it
     */
    public void setCalculationPeriod(double seconds) {
        this.periodS = seconds;
        this.periodKnown = true;
    }

    /** @return a number that changes whenever a track feature is registered or a setting a course depends on changes */
    public long featuresVersion() {
        return features.version();
    }

    /**
     * The line limits along a route: each track's own and the ones registered here.
     *
     * @param route the route
     * @param maxSpeedMps the train's own maximum, m/s
     * @param lengthM the train's length, m
     * @return the limits with the rear-clearing rule
     */
    public SpeedLimitProfile lineLimits(TrackRoute route, double maxSpeedMps, double lengthM) {
        return features.lineLimits(route, maxSpeedMps, lengthM);
    }

    // ---------------------------------------------------------------- trains

    /**
     * Registers a train.
     *
     * @param train the host
     * @return its state here
     * @throws IllegalArgumentException if it is registered already
     */
    public HostedTrain add(TrainHost train) {
        if (states.containsKey(train)) {
            throw new IllegalArgumentException("addTrain: " + train + " is already moved by this TrainDynamics");
        }
        HostedTrain st = new HostedTrain(train, this);
        states.put(train, st);
        order.add(train);
        stateList.add(st);
        return st;
    }

    /**
     * Lets go of a train.
     *
     * @param train the host
     * @return its state here, now unregistered, or null if it was not registered
     */
    public HostedTrain remove(TrainHost train) {
        HostedTrain st = states.remove(train);
        if (st == null) {
            return null;
        }
        st.registered = false;
        int i = order.indexOf(train);
        order.remove(i);
        stateList.remove(i);
        return st;
    }

    /**
     * @param train a host
     * @return its state if registered here, else null (found by identity)
     */
    public HostedTrain lookUp(TrainHost train) {
        return states.get(train);
    }

    /** @return the registered trains, in the order they were added (read only) */
    public List<TrainHost> trains() {
        return trainsView;
    }

    /** @return plans made so far: regular calculations of trains not left alone on a hold, and re-plans */
    public long plans() {
        return plans;
    }

    /**
     * Sets a new required speed and plans the train again at once if its host can be.
     *
     * @param st a registered train
     * @param speedMps required speed, m/s, &gt;= 0
     */
    public void require(HostedTrain st, double speedMps) {
        st.requiredMps = speedMps;
        st.holding = false;
        st.pieceUntilS = Double.NaN;
        // A host that can be planned again starts at once rather than at the next calculation.
        st.commands.replan(st, 0.0);
    }

    /**
     * @param st a registered train
     * @return what the driver did at the last calculation
     */
    public DrivingMode mode(HostedTrain st) {
        return st.mode;
    }

    /**
     * @param st a registered train
     * @return the required speed, m/s
     */
    public double requiredSpeedMps(HostedTrain st) {
        return st.requiredMps;
    }

    /**
     * @param st a registered train
     * @return the forces at the last calculation, or null before the first
     */
    public ForceBreakdown lastForces(HostedTrain st) {
        // Computed on request from the state of the last calculation: the step itself allocates nothing.
        return Double.isNaN(st.lastTimeS) ? null
                : st.course.breakdown(st.mode, st.positionAtCalculation, st.speedAtCalculation);
    }

    // ---------------------------------------------------------------- calculation

    /**
     * Plans every registered train from now until the next calculation (activity scanning) and commands it, unless
     * it holds its speed on a cruise that nothing can end within the period.
     *
     * @param time model time now, s, not before the previous calculation's
     */
    public void calculateAll(double time) {
        if (!Double.isNaN(lastCalculationS) && time > lastCalculationS + 1e-9) {
            periodS = time - lastCalculationS;
            periodKnown = true;
        }
        lastCalculationS = time;
        int n = stateList.size();
        if (scan.length < n) {
            scan = new HostedTrain[Math.max(n, 2 * scan.length)];
        }
        stateList.toArray(scan);
        for (int i = 0; i < n; i++) {
            HostedTrain st = scan[i];
            scan[i] = null;
            // A train whose growing authority was left to this calculation is asked where it must stop.
            boolean runsOn = st.train.replansWhenStopNears() && !st.leftToCalculation;
            st.leftToCalculation = false;
            if (st.registered && !(runsOn ? pieceRunsOn(st, time) : pieceHolds(st, time))
                    && !holds.stillHolds(st, time, periodS, features.version(), periodKnown, driver())) {
                calculate(st, time, periodS, periodKnown);
            }
        }
    }

    /** @return the time of the last calculation, s (NaN before the first) */
    public double lastCalculationS() {
        return lastCalculationS;
    }

    /**
     * Plans one train again from now until the next regular calculation, for a host that asked for it.
     *
     * @param st a registered train
     * @param time model time now, s
     */
    public void recalculate(HostedTrain st, double time) {
        double next = Double.isNaN(lastCalculationS) ? time + periodS : lastCalculationS + periodS;
        while (next <= time + 1e-9) {
            next += periodS;
        }
        // On moving block the authority grows at every supervision, and each growth asks for a re-plan: one that
        // finds the train holding as before, or planned at this very instant from what it would be planned from
        // now, would give the same commands again.
        if (!st.aheadChanged && pieceHolds(st, time)
                || (st.holding && holds.stillHolds(st, time, next - time, features.version(),
                        periodKnown || followsPerPeriod(st.train), driver()))
                || !st.aheadChanged && plannedNowFromSame(st, time)) {
            return;
        }
        calculate(st, time, next - time, periodKnown);
    }

    /**
     * A train was looked at by the supervision and its authority did not grow. A follower planned a period at a time
     * behind the rear of a train ahead, without a calculation, is planned again all the same: its plan ran only to
     * this look (the train ahead may stand, its authority then the same), and without a plan it would hold the last
     * piece's end speed.
     *
     * @param st a registered train
     * @param timeS model time now, s
     */
    public void lookedAtUnchanged(HostedTrain st, double timeS) {
        if (isPerPeriodFollower(st)) {
            planPerPeriodFollower(st, timeS);
        }
    }

    /** Whether a train is planned a period at a time behind a moving rear, without a calculation, just now. */
    private boolean isPerPeriodFollower(HostedTrain st) {
        return followsPerPeriod(st.train) && st.train.stopDistanceM() < st.train.stopTargetDistanceM() - 1e-6;
    }

    /**
     * Plans a follower planned a period at a time at the look that stands for a calculation, unless its piece or
     * hold still holds, or it was planned at this instant from the same.
     */
    private void planPerPeriodFollower(HostedTrain st, double timeS) {
        if (!pieceHolds(st, timeS)
                && !(st.holding && holds.stillHolds(st, timeS, periodS, features.version(), true, driver()))
                && !plannedNowFromSame(st, timeS)) {
            calculate(st, timeS, periodS, true);
        }
    }

    /**
     * Asks for a re-plan of a train whose movement authority has grown, unless it holds its speed on a cruise that
     * nothing can end before the next calculation, or holds as a follower on the curve of its lead: a stop point
     * further away only lengthens such a cruise, and the next calculation checks the hold again; or unless the
     * regular calculation of this instant is still to come, which plans it anyway. With the followers' release rule
     * ({@link #setFollowerReleaseMarginMps}) a braking piece that still holds by that rule is kept too.
     *
     * @param st a registered train
     * @param timeS model time now, s
     */
    public void authorityGrew(HostedTrain st, double timeS) {
        if (isPerPeriodFollower(st)) {
            // Without a calculation, the look at a follower behind a moving rear each period stands for it.
            planPerPeriodFollower(st, timeS);
            return;
        }
        // A follower holding on the curve of its lead keeps its plan to the next calculation as well: a rear ahead
        // that has run on only leaves it more room, and it is planned against the rear once a period.
        // A closed-form piece of traction or cruising that runs on is not ended by a stop point further away: the
        // re-plan at its end finds the new one.
        // With the follower's release rule a braking piece is kept as well, until the margin is exceeded.
        if ((st.pieceMode != DrivingMode.BRAKING || followerRuleOn()) && pieceHolds(st, timeS)) {
            return;
        }
        // Without a calculation, a hold on the curve of a lead whose stop no longer follows a train ahead (it has left,
        // or the authority now ends at a fixed place) is planned anew now: no calculation would find that it ended.
        boolean leadHoldLasts = st.leadHold && !(Double.isNaN(lastCalculationS) && !st.train.stopFollowsTrainAhead());
        if (!(st.holding && (leadHoldLasts || lastCalculationS + periodS <= st.holdUntilS - 1e-9))) {
            if (calculationDueAt(timeS)) {
                st.leftToCalculation = true;
            } else {
                st.train.requestReplanS(0.0);
            }
        }
    }

    /**
     * Whether a train given a closed-form piece to run to its end may be left alone now: the piece has not ended,
     * nothing it was planned from has changed (route, required speed, features, characteristics), and its stop
     * point and stop target have come no nearer; for a braking piece they must not have moved at all. The state
     * of the last calculation is brought up to now, as a calculation would leave it.
     */
    private boolean pieceHolds(HostedTrain st, double time) {
        if (!(st.pieceUntilS > time + 1e-9)) {
            return false;
        }
        TrainHost train = st.train;
        if (!plannedFromAsNow(st)) {
            st.pieceUntilS = Double.NaN;
            return false;
        }
        double s = train.wayDistanceM();
        double travelled = s - st.plannedFromM;
        if (!(travelled >= 0.0)) {
            st.pieceUntilS = Double.NaN;
            return false;
        }
        double toStop = train.stopDistanceM();
        double toTarget = train.stopTargetDistanceM();
        double slack = 1e-9 * Math.max(1.0, Math.abs(s));
        double stopChange = toStop + travelled - st.plannedToStopM;
        double targetChange = toTarget + travelled - st.plannedToTargetM;
        boolean nearer = !(stopChange >= -slack || toStop == st.plannedToStopM)
                || !(targetChange >= -slack || toTarget == st.plannedToTargetM);
        boolean moved = !(Math.abs(stopChange) <= slack || toStop == st.plannedToStopM)
                || !(Math.abs(targetChange) <= slack || toTarget == st.plannedToTargetM);
        // A train standing is held until its stop point or target moves at all (its authority grows, its dwell ends).
        boolean changed = st.pieceMode == DrivingMode.BRAKING && !st.followsAhead
                ? moved && (nearer || !keepsBrakingAsFollower(st, toStop, train.speedMps()))
                : st.pieceMode == DrivingMode.STOPPED ? moved : nearer;
        if (changed || (toStop < toTarget - 1e-6) != (st.plannedToStopM < st.plannedToTargetM - 1e-6)) {
            st.pieceUntilS = Double.NaN;
            return false;
        }
        st.lastTimeS = time;
        st.positionAtCalculation = s;
        st.speedAtCalculation = train.speedMps();
        return true;
    }

    /**
     * Whether a train given a closed-form piece may be left alone by a calculation, for a host that has it planned
     * again whenever its stop point or target nears ({@link TrainHost#replansWhenStopNears}): the piece has not ended
     * and nothing it was planned from has changed. The state of the last calculation is brought up to now.
     */
    private boolean pieceRunsOn(HostedTrain st, double time) {
        if (!(st.pieceUntilS > time + 1e-9) || !plannedFromAsNow(st)) {
            return pieceHolds(st, time);
        }
        double s = st.train.wayDistanceM();
        if (!(s - st.plannedFromM >= 0.0)) {
            return pieceHolds(st, time);
        }
        st.lastTimeS = time;
        st.positionAtCalculation = s;
        st.speedAtCalculation = st.train.speedMps();
        return true;
    }

    /**
     * Whether what a train's closed-form piece was planned from is still so: its route, required speed, the track
     * features, its characteristics, and no braking of its own to its target.
     */
    private boolean plannedFromAsNow(HostedTrain st) {
        TrainHost train = st.train;
        return train.wayRoute() == st.plannedRoute && st.requiredMps == st.plannedRequiredMps
                && features.version() == st.plannedVersion && train.trainCharacteristics() == st.plannedCharacteristics
                && !st.handedOver;
    }

    /**
     * Whether a train is a follower behind a moving rear planned a period at a time though no calculation runs: in
     * closed form, with the follower's release rule off, before any regular calculation (the kernel's event-driven
     * way), its stop point following the train ahead.
     */
    private boolean followsPerPeriod(TrainHost train) {
        return settings.closedForm() && Double.isNaN(lastCalculationS) && !followerRuleOn()
                && train.stopFollowsTrainAhead();
    }

    /**
     * How long a follower behind the moving rear, planned a period at a time, may run its whole first piece clear of
     * the curve of its lead ({@link Course#clearOfLeadCurve}): the piece, planned in closed form against the rear as it
     * is now, accelerates or cruises, its speed never falling, and its end is clear (so is every state before it:
     * speed and place only grow, and the rear only runs on). A cruise at a held speed that would come near the curve
     * is run to a little short of where it would (at least two periods). First a bound at the speed it may reach, so
     * that a follower on or near the curve costs no trial drive. The course is left with its lead set if not free.
     *
     * @param leadS the lead of a period's plan, s
     * @return how long the whole piece may run, s ({@link PeriodPlanner#WHOLE_PIECE_CAP_S} for its natural end), or
     *     NaN if the follower is not free
     */
    private double freeOfLeadCurveS(HostedTrain st, Course c, double s0, double v0, double leadS) {
        double cap = Math.max(v0, Math.min(st.requiredMps, st.train.trainCharacteristics().maxSpeedMps()));
        if (!c.clearOfLeadCurve(s0, cap, leadS)) {
            return Double.NaN;
        }
        int commitment = c.commitment();
        // Without the lead the driver follows the closed forms; the checks below stand for the lead.
        c.setMovingLeadS(Double.NaN);
        double runS = trialDrive(st, c, s0, v0, PeriodPlanner.WHOLE_PIECE_CAP_S, leadS);
        if (Double.isInfinite(runS) && probe[MotionIntegrator.SPEED] == v0 && v0 > 0.0) {
            // A cruise at its speed that comes near the curve: to a little short of where it would, if far enough.
            double lo = s0;
            double hi = probe[MotionIntegrator.POSITION];
            for (int k = 0; k < 60 && hi - lo > 1e-3; k++) {
                double mid = 0.5 * (lo + hi);
                if (c.clearOfLeadCurve(mid, v0, leadS)) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            // The cruise cut there is the same cruise, its end short of lo: clear, as every place before it.
            double bounded = Math.floor((lo - s0) / v0 / periodS) * periodS;
            runS = bounded >= 2.0 * periodS ? bounded : Double.NaN;
        } else if (!Double.isNaN(runS) && !Double.isInfinite(runS)) {
            runS = PeriodPlanner.WHOLE_PIECE_CAP_S;
        }
        c.restoreCommitment(commitment);
        if (Double.isNaN(runS) || Double.isInfinite(runS)) {
            c.setMovingLeadS(leadS);
            return Double.NaN;
        }
        return runS;
    }

    /**
     * Drives a trial first piece from a state into {@link #probe}, as the planner drives a whole first piece.
     *
     * @return the piece's length, s, if it accelerates or cruises with a speed that never falls (each part starts at
     *     an acceleration of at least zero and keeps its sign) and ends clear of the curve of the lead; +∞ if it does
     *     so but ends near the curve; NaN otherwise
     */
    private double trialDrive(HostedTrain st, Course c, double s0, double v0, double maxS, double leadS) {
        probe[MotionIntegrator.POSITION] = s0;
        probe[MotionIntegrator.SPEED] = v0;
        probe[MotionIntegrator.WORK] = 0.0;
        Piece p = chainDriver().drive(c, probe, st.requiredMps, maxS, PeriodPlanner.WHOLE_PIECE_CAP_S);
        int n = p.closedFormParts();
        boolean rises = (p.mode() == DrivingMode.ACCELERATING || p.mode() == DrivingMode.CRUISING)
                && p.durationS() > 0.0 && n > 0;
        for (int i = 0; rises && i < n; i++) {
            rises = p.closedFormPart(i).accelerationAtMps2(0.0) >= 0.0;
        }
        if (!rises) {
            return Double.NaN;
        }
        return c.clearOfLeadCurve(probe[MotionIntegrator.POSITION], probe[MotionIntegrator.SPEED], leadS)
                ? p.durationS() : Double.POSITIVE_INFINITY;
    }

    /**
     * Until when a train's plan needs no look at its movement authority: to the end of a follower's whole piece run
     * clear of the curve of its lead ({@link #freeOfLeadCurveS}), planned again at its end, while nothing it was planned
     * from has changed; otherwise now (a follower planned a period at a time is planned again at the next look).
     *
     * @param st a registered train
     * @param timeS model time now, s
     * @return the time, s
     */
    public double holdsWithoutLookUntilS(HostedTrain st, double timeS) {
        return (st.pieceFreeOfLead || st.followsAhead) && st.pieceUntilS > timeS + 1e-9 && plannedFromAsNow(st)
                ? st.pieceUntilS : timeS;
    }

    /**
     * Tells a follower planned against the motion of the train ahead that this motion has changed: it is planned
     * again at once, from where it is ({@link #setFollowingHorizonS}).
     *
     * @param st a registered train
     * @param timeS model time now, s
     */
    public void trainAheadChanged(HostedTrain st, double timeS) {
        if (!st.followsAhead) {
            return;
        }
        st.aheadChanged = true;
        st.pieceUntilS = Double.NaN;
        st.train.requestReplanS(0.0);
    }

    /**
     * Whether followers are planned against the motion of the train ahead: closed form and a horizon. With regular
     * calculations their pieces are kept as any closed-form piece is ({@link #pieceHolds}), so the plans are those
     * without them.
     */
    private boolean followsAheadOn() {
        return settings.closedForm() && !Double.isNaN(settings.followingHorizonS());
    }

    /**
     * Plans a follower against the motion of the train ahead ({@link #setFollowingHorizonS}): its whole first piece
     * towards the speed to hold, bounded by the horizon, planned again at its end.
     *
     * @return true if it was so planned and commanded; false to plan it against the rear as it is
     */
    private boolean planAgainstTrainAhead(HostedTrain st, Course c, double time, double s0, double v0, double toStop,
                                          double toTarget) {
        TrainHost train = st.train;
        if (!train.followTrainAhead(true)) {
            return false;
        }
        double horizon = settings.followingHorizonS();
        double cap = Math.min(st.requiredMps, train.trainCharacteristics().maxSpeedMps());
        double held = following.heldSpeedMps(chainDriver(), c, train, time, s0, v0, toStop, toTarget, cap, horizon);
        if (!(held >= v0)) {
            // Slower than it runs now: it brakes for the rear as it is (stands behind it, rather than short of it).
            train.followTrainAhead(false);
            st.followsAhead = false;
            return false;
        }
        // A hold of the speed it has lasts until the curve ahead permits a margin more.
        planner.boundNextWholePiece(held == v0 ? following.releaseAfterS(v0, horizon) : horizon);
        planner.capNextPlan(held);
        PeriodPlan p = planner.plan(st, c, chainDriver(), s0, v0, horizon, PeriodPlanner.WHOLE_PIECE_CAP_S, false,
                false, time, true, true);
        st.course = c;
        st.mode = p.firstMode != null ? p.firstMode : DrivingMode.STOPPED;
        st.lastTimeS = time;
        st.positionAtCalculation = s0;
        st.speedAtCalculation = v0;
        st.pieceFreeOfLead = false;
        st.pieceUntilS = Double.NaN;
        if (!st.commands.issueWholePiece(st, p, c)) {
            train.followTrainAhead(false);
            st.followsAhead = false;
            return false;
        }
        st.pieceUntilS = time + p.firstS;
        if (!p.willReplan) {
            p.willReplan = st.commands.replan(st, p.firstS);
        }
        st.pieceMode = p.firstMode;
        st.followsAhead = true;
        return true;
    }

    /** Whether the follower's release rule is on: closed form, and a margin set. */
    private boolean followerRuleOn() {
        return settings.closedForm() && !Double.isNaN(settings.followerReleaseMarginMps());
    }

    /**
     * The follower's release rule for a braking piece whose stop point has moved further away and whose stop target
     * has come no nearer: keep it while the speed the braking curve to the stop point as it is now permits at the
     * train's position exceeds its speed by no more than the margin. Only for a piece planned against a point that may
     * move (the rear ahead: a curve of constant deceleration), and only while it is still such a point.
     *
     * @param toStop metres from the head to the stop point now
     * @param speedMps the train's speed now, m/s
     */
    private boolean keepsBrakingAsFollower(HostedTrain st, double toStop, double speedMps) {
        if (!followerRuleOn() || !(st.plannedToStopM < st.plannedToTargetM - 1e-6) || st.course == null) {
            return false;
        }
        double b = st.course.stopDecelerationMps2();
        if (!(b > 0.0) || toStop == Double.POSITIVE_INFINITY) {
            return false;
        }
        double permitted = Math.sqrt(2.0 * b * Math.max(0.0, toStop));
        return permitted <= Math.max(0.0, speedMps) + settings.followerReleaseMarginMps();
    }

    /**
     * Whether the regular calculation of this instant is still to come (the supervision runs before it): it plans
     * the train from what a re-plan asked for now would, and the re-plan would then find nothing to do.
     */
    private boolean calculationDueAt(double timeS) {
        return periodKnown && !Double.isNaN(lastCalculationS) && lastCalculationS < timeS - 1e-9
                && Math.abs(lastCalculationS + periodS - timeS) <= 1e-9 * Math.max(1.0, Math.abs(timeS));
    }

    /**
     * Whether the train was planned at this instant, on its route, from the same place, speed, stop point, stop
     * target, required speed and course as it would be planned from now.
     */
    private boolean plannedNowFromSame(HostedTrain st, double time) {
        TrainHost train = st.train;
        return st.plannedAtS == time && !st.handedOver && train.wayRoute() == st.plannedRoute
                && train.wayDistanceM() == st.plannedFromM && train.speedMps() == st.plannedSpeedMps
                && st.requiredMps == st.plannedRequiredMps && features.version() == st.plannedVersion
                && train.trainCharacteristics() == st.courseCharacteristics
                && train.stopDistanceM() == st.plannedToStopM && train.stopTargetDistanceM() == st.plannedToTargetM;
    }

    /**
     * Plans the train's motion until the horizon with the shared driver, then gives the host the
     * first piece (a host that can be planned again at its end) or the whole period's mean.
     *
     * @param periodKnown false until two regular calculations have shown the period: the horizon
     *                    is then a guess, and a host that can be planned again is asked to be
     */
    private void calculate(HostedTrain st, double time, double horizonS, boolean periodKnown) {
        TrainHost train = st.train;
        plans++;
        st.holding = false;
        st.aheadChanged = false;
        double v0 = Math.max(0.0, train.speedMps());
        if (st.handedOver && v0 > 0.0) {
            // The host brakes to its target by itself: no command until it stands.
            st.mode = DrivingMode.BRAKING;
            st.lastTimeS = time;
            st.speedAtCalculation = v0;
            return;
        }
        st.handedOver = false;
        TrainModel tc = train.trainCharacteristics();
        TrackRoute route = train.wayRoute();
        double d0 = train.wayDistanceM();
        boolean onRoute = route != null && !Double.isNaN(d0);
        Course c = onRoute ? features.routeCourse(st, route, tc, settings) : features.trackCourse(st, train, tc);
        double s0 = onRoute ? d0 : 0.0;
        double toStop = train.stopDistanceM();
        double toTarget = train.stopTargetDistanceM();
        // What the plan starts from: a re-plan asked for at this instant from the same needs none (onRoute only).
        st.plannedAtS = onRoute ? time : Double.NaN;
        st.plannedRoute = route;
        st.plannedFromM = d0;
        st.plannedSpeedMps = train.speedMps();
        st.plannedRequiredMps = st.requiredMps;
        st.plannedVersion = features.version();
        st.plannedToStopM = toStop;
        st.plannedToTargetM = toTarget;
        st.plannedCharacteristics = tc;
        HostCommands commands = st.commands;
        boolean coarse = commands.coarse();
        Course.StopKind kind = coarse ? Course.StopKind.COARSE
                : toStop < toTarget - 1e-6 ? Course.StopKind.MOVING : Course.StopKind.EXACT;
        if (kind == Course.StopKind.MOVING && followsAheadOn() && onRoute && !coarse && st.capabilities.exactPieces()
                && planAgainstTrainAhead(st, c, time, s0, v0, toStop, toTarget)) {
            return;
        }
        if (st.followsAhead) {
            st.followsAhead = false;
            train.followTrainAhead(false);
        }
        boolean perPeriodFollower = kind == Course.StopKind.MOVING && followsPerPeriod(train);
        if (perPeriodFollower) {
            // Without a calculation period a follower behind a moving rear is still planned a period at a time: to
            // the next instant of the period's grid, where the supervision next looks at its authority (as a plan
            // between two calculations runs to the next), not a whole period from a re-plan between them.
            periodKnown = true;
            double k = Math.floor(time / periodS + 1e-9);
            horizonS = Math.min(horizonS, (k + 1.0) * periodS - time);
        }
        double stopM = toStop == Double.POSITIVE_INFINITY ? toStop : s0 + toStop;
        c.setStop(stopM, kind, s0, v0);
        boolean exact = settings.closedForm() && onRoute && !coarse && st.capabilities.exactPieces();
        // Behind signals the stop point is the rear ahead only while that rear has just passed the signal that ends
        // the authority: a train in closed form whose host has it planned again when its stop nears runs its whole
        // piece, as without a calculation.
        boolean behindMovingRear = kind == Course.StopKind.MOVING
                && (train.stopFollowsTrainAhead() || !train.replansWhenStopNears() || !exact);
        // A follower keeps its run to the next calculation clear of its braking point: no new stop point within.
        c.setMovingLeadS(behindMovingRear && periodKnown
                ? Math.min(horizonS, CruiseHold.MAX_FOLLOWING_LEAD_S) : Double.NaN);
        boolean brakingForStopAtStart = c.isBrakingForStop();
        // A follower behind a moving rear, calculated every period, is re-decided every period anyway: it is planned a
        // period at a time and held on the curve of its lead, as with RK4 (whole pieces had it planned several times
        // a period, each ending at the braking point for the rear as it was).
        boolean whole = exact && !(behindMovingRear && periodKnown);
        boolean freeOfLead = false;
        double freeS = exact && perPeriodFollower
                ? freeOfLeadCurveS(st, c, s0, v0, Math.min(periodS, CruiseHold.MAX_FOLLOWING_LEAD_S)) : Double.NaN;
        if (!Double.isNaN(freeS)) {
            // Without a calculation, a follower whose run stays clear of the curve of its lead (it accelerates or
            // cruises well behind the rear ahead) runs its whole piece: each period's plan would have given the same.
            whole = true;
            periodKnown = false;
            freeOfLead = true;
            if (freeS < PeriodPlanner.WHOLE_PIECE_CAP_S) {
                planner.boundNextWholePiece(freeS);
            }
        }
        Driver d = whole ? chainDriver() : driver();
        PeriodPlan p = planner.plan(st, c, d, s0, v0, horizonS,
                whole ? PeriodPlanner.WHOLE_PIECE_CAP_S : settings.maxStepS(), coarse, periodKnown, time, onRoute, whole);
        st.course = c;
        st.mode = p.firstMode != null ? p.firstMode : DrivingMode.STOPPED;
        st.lastTimeS = time;
        st.positionAtCalculation = s0;
        st.speedAtCalculation = v0;
        st.pieceUntilS = Double.NaN;
        st.pieceFreeOfLead = false;
        if (whole && commands.issueWholePiece(st, p, c)) {
            st.pieceUntilS = time + p.firstS;
            if (freeOfLead && !p.willReplan) {
                // A cruise ends where it would come near the curve of its lead: planned again there, no look waited for.
                p.willReplan = st.commands.replan(st, p.firstS);
            }
            st.pieceFreeOfLead = freeOfLead && p.willReplan;
            st.pieceMode = p.firstMode;
            return;
        }
        if (commands.issue(st, p, c, stopM, toStop, toTarget, brakingForStopAtStart, periodKnown)) {
            holds.start(st, c, d, time, s0, v0, toStop, toTarget, onRoute, periodS, settings.maxStepS(),
                    features.version());
        }
    }

    private Driver driver() {
        if (driver == null) {
            driver = new Driver(settings.integratorFactory().get());
        }
        return driver;
    }

    private Driver chainDriver() {
        if (chainDriver == null) {
            chainDriver = Driver.followingClosedForms(settings.integratorFactory().get());
        }
        return chainDriver;
    }

    @Override
    public String toString() {
        return "DynamicsEngine[" + order.size() + " trains]";
    }
}
