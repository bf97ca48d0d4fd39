package org.traindyn;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import org.traindyn.driving.SpeedLimitProfile;
import org.traindyn.host.DynamicsEngine;
import org.traindyn.host.HostCapabilities;
import org.traindyn.host.HostedTrain;
import org.traindyn.host.TrainHost;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackRoute;
import org.traindyn.physics.Checks;
import org.traindyn.physics.CurveResistanceFormula;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.ForceBreakdown;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.units.Speed;

/**
 * Moves trains by their dynamics (the paper's TrainDynamics): on every call of
 * {@link #calculateSpeeds(double)}, typically from a cyclic event, it scans all registered trains,
 * computes the forces on each (traction, resistance of the vehicles and of the curves, gradients
 * and tunnels registered here, braking) and sets the speed each must run at until the next call.
 *
 * <p>{@link #getInstance()} returns the instance of the simulation running on the calling thread,
 * so parallel experiments in one JVM never share trains. Not thread-safe: one simulation, one thread.
 */
public final class TrainDynamics {

    /** Period assumed before two calls of {@link #calculateSpeeds(double)} have shown the real one, s (the paper's 1 s). */
    public static final double DEFAULT_PERIOD_S = DynamicsEngine.DEFAULT_PERIOD_S;

    private static final ThreadLocal<TrainDynamics> OUTSIDE_SIMULATION = ThreadLocal.withInitial(TrainDynamics::new);

    /** The trains, the track features, the settings and the calculation. */
    private final DynamicsEngine engine = new DynamicsEngine();

    /**
     * A new, empty instance. An AnyLogic model holds one in a variable of its top-level agent
     * ({@code TrainDynamics td = new TrainDynamics();}) and uses that one everywhere.
     */
    public TrainDynamics() {
    }

    /**
     * The instance of the simulation running on the calling thread (one per {@link Simulation});
     * outside any simulation of ours (e.g. inside AnyLogic) one per thread, see {@link #reset()}.
     * Which thread AnyLogic runs startup code, blocks and events on is undocumented, so an AnyLogic
     * model is safer with its own instance in a variable of the top-level agent ({@link #TrainDynamics()}).
     *
     * @return the instance
     */
    public static TrainDynamics getInstance() {
        // Without an Optional: models ask for it every period.
        Simulation sim = Simulation.currentOrNull();
        return sim != null ? sim.attachment(TrainDynamics.class, TrainDynamics::new) : OUTSIDE_SIMULATION.get();
    }

    /**
     * Forgets the calling thread's instance outside our simulations, so that a new model run on a
     * reused thread (AnyLogic runs experiments' replications one after another on pooled threads)
     * starts empty. Call it first in the model's startup code.
     */
    public static void reset() {
        OUTSIDE_SIMULATION.remove();
    }

    // ---------------------------------------------------------------- track

    /**
     * Registers a curve: a train whose head is on the polyline feels its curve resistance.
     *
     * @param polyline the track's shape
     * @param radius curve radius, m, above the curve formula's b (55 m for Röckl's wide-curve form)
     */
    public void addArc(ShapePolyLine polyline, int radius) {
        addArc((Object) polyline, radius);
    }

    /**
     * Registers a curve on a track of a host tool (e.g. an AnyLogic railway track), matched with
     * {@link TrainHost#trackKey()}.
     *
     * @param track the track object, compared by identity
     * @param radius curve radius, m
     */
    public void addArc(Object track, int radius) {
        engine.addArc(track, radius);
    }

    /**
     * Registers one curve radius on several polylines.
     *
     * @param polylines the tracks' shapes
     * @param radius curve radius, m
     */
    public void addArc(ShapePolyLine[] polylines, int radius) {
        addArc((Object[]) polylines, radius);
    }

    /**
     * Registers one curve radius on several tracks of a host tool (without this overload an array
     * would be taken as a single track object).
     *
     * @param tracks the track objects
     * @param radius curve radius, m
     */
    public void addArc(Object[] tracks, int radius) {
        Checks.notNull("tracks", tracks);
        for (Object t : tracks) {
            addArc(t, radius);
        }
    }

    /**
     * Registers a gradient on a polyline.
     *
     * @param polyline the track's shape
     * @param permille gradient, ‰, positive uphill from the polyline's first point to its last
     */
    public void addGradient(ShapePolyLine polyline, double permille) {
        addGradient((Object) polyline, permille);
    }

    /**
     * Registers a gradient on a track of a host tool, matched with {@link TrainHost#trackKey()}.
     *
     * @param track the track object, compared by identity
     * @param permille gradient, ‰, positive uphill in the track's own direction
     */
    public void addGradient(Object track, double permille) {
        engine.addGradient(track, permille);
    }

    /**
     * Registers a tunnel on a polyline: 2 N/kN single-track, 1 N/kN double-track.
     *
     * @param polyline the track's shape
     * @param singleTrack true for a single-track tunnel
     */
    public void addTunnel(ShapePolyLine polyline, boolean singleTrack) {
        addTunnel((Object) polyline, singleTrack);
    }

    /**
     * Registers a tunnel on a track of a host tool, matched with {@link TrainHost#trackKey()}.
     *
     * @param track the track object, compared by identity
     * @param singleTrack true for a single-track tunnel
     */
    public void addTunnel(Object track, boolean singleTrack) {
        engine.addTunnel(track, singleTrack);
    }

    /**
     * Registers a line speed limit on a polyline: a train obeys it from the moment its head could
     * see it (it brakes in time on its route) until its rear has left the track.
     *
     * @param polyline the track's shape
     * @param kmh speed limit, km/h, &gt; 0
     */
    public void addSpeedLimit(ShapePolyLine polyline, double kmh) {
        addSpeedLimit((Object) polyline, kmh);
    }

    /**
     * Registers a line speed limit on a track of a host tool, matched with
     * {@link TrainHost#trackKey()} (for hosts without a route, the limit applies while the
     * head is on the track).
     *
     * @param track the track object, compared by identity
     * @param kmh speed limit, km/h, &gt; 0
     */
    public void addSpeedLimit(Object track, double kmh) {
        engine.addSpeedLimit(track, kmh);
    }

    /**
     * @param formula curve resistance as a function of radius (Röckl's standard gauge by default)
     */
    public void setCurveFormula(CurveResistanceFormula formula) {
        engine.setCurveFormula(formula);
    }

    // ---------------------------------------------------------------- settings

    /**
     * @param model point mass at the head (the paper) or homogeneous strip (trains with a route only)
     */
    public void setMassModel(MassModel model) {
        engine.setMassModel(model);
    }

    /**
     * @param factory the integrator for the speeds (RK4 by default; {@code PaperEulerIntegrator::new}
     *                for the paper's eqs. 21–22)
     */
    public void setIntegrator(Supplier<MotionIntegrator> factory) {
        engine.setIntegrator(factory);
    }

    /**
     * @param seconds the longest integration step inside one calculation period, s (1 by default);
     *                a host that can be planned again ({@link HostCapabilities#replanningWithinPeriod()}, as
     *                our DynTrain) gets a new constant acceleration at least this often, so that it
     *                follows the traction curve whatever the calculation period
     */
    public void setMaxStepS(double seconds) {
        engine.setMaxStepS(seconds);
    }

    /**
     * Plans the trains in closed form, or not. In closed form each piece of a train's motion is planned to its
     * natural end — a corner of the tractive-effort table, a limit reached, a change of the track, a braking point,
     * a halt — with exact steps wherever the forces have a closed form (a tractive-effort table, a quadratic
     * resistance, constant or constant-force braking, the point mass), a host that runs such pieces exactly (our
     * {@link DynTrain}) runs it as planned and asks for a re-plan at its end, and the calculations leave it alone
     * until then unless its stop point or target comes nearer, or what it was planned from changes. Elsewhere the
     * classical Runge–Kutta method as before. Off by default.
     *
     * @param on true for closed form
     */
    public void setClosedForm(boolean on) {
        engine.setClosedForm(on);
    }

    /**
     * Lets a follower on moving block drive as an ATO does, in closed form ({@link #setClosedForm}): its movement
     * authority ends at the rear of the train ahead less a margin and grows as that train runs on. Without the rule
     * a braking follower is planned again at every growth (behind a leader that speeds up it brakes, is released,
     * brakes again). With it a braking piece is kept while the authority grows — it stops the train short of where
     * it may now go, so it stays safe — until the speed that the braking curve to the end of the authority permits
     * at the train's position exceeds the train's own speed by {@code margin}; then the train is planned again and
     * accelerates. A stop point that comes nearer plans the train again at once, as without the rule; pieces of
     * traction and cruising are kept as without it, while they stay clear of the braking curve. Without closed form
     * the rule does nothing. Off by default.
     *
     * @param margin how far the permitted speed must exceed the train's before it is released; null turns the rule
     *               off
     */
    public void setFollowerReleaseMargin(Speed margin) {
        engine.setFollowerReleaseMarginMps(margin == null ? Double.NaN : margin.toMps());
    }

    /**
     * Plans followers on moving block against the motion of the train ahead, in closed form ({@link #setClosedForm}),
     * driven at events or calculated every period by {@link #calculateSpeeds} (the same plans, the same runs, for a
     * host that runs closed-form pieces, a {@code DynTrain}): at each plan a follower takes the
     * highest speed to hold (reached at full power) that keeps it within braking distance of where the rear of the
     * train ahead will be at every instant of the horizon. It is planned again when it reaches that speed, when the
     * braking curve ahead permits 5 km/h more than the speed it holds, when the horizon ends, or when the train ahead
     * is given a new motion; nobody looks at it between. It reserves up to the rear ahead however far, and takes over
     * what that train releases at once. Where the stop point is not the rear of a train ahead on the same track, or the follower would have to slow,
     * it is planned against the rear as it is. Off by default.
     *
     * @param seconds the horizon, s, &gt; 0; NaN turns it off
     */
    public void setFollowingHorizon(double seconds) {
        engine.setFollowingHorizonS(seconds);
    }

    /** @return the horizon of followers planned against the train ahead ({@link #setFollowingHorizon}), s; NaN if off */
    public double getFollowingHorizon() {
        return engine.followingHorizonS();
    }

    /** @return the follower's release margin ({@link #setFollowerReleaseMargin}), or null while the rule is off */
    public Speed getFollowerReleaseMargin() {
        double m = engine.followerReleaseMarginMps();
        return Double.isNaN(m) ? null : Speed.ofMps(m);
    }

    /**
     * @param seconds the period of the calculation event, s, used until successive calls show it
     */
    public void setCalculationPeriod(double seconds) {
        engine.setCalculationPeriod(Checks.positive("calculation period (s)", seconds));
    }

    // ---------------------------------------------------------------- trains

    /**
     * Starts moving a train by the dynamics (call it in the source's on exit). It keeps its present
     * speed as required speed until {@link #accelerate} or {@link #stop} says otherwise.
     *
     * @param train the train
     * @throws IllegalArgumentException if it is already registered or has no characteristics
     */
    public void addTrain(TrainHost train) {
        Checks.notNull("train", train);
        if (engine.lookUp(train) != null) {
            throw new IllegalArgumentException("addTrain: " + train + " is already moved by this TrainDynamics");
        }
        if (train.trainCharacteristics() == null || train.hostCapabilities() == null) {
            // The message only for the refusal: a source hands every train over.
            Checks.notNull("addTrain: " + train + " train characteristics", train.trainCharacteristics());
            Checks.notNull("addTrain: " + train + " host capabilities", train.hostCapabilities());
        }
        if (train instanceof DynTrain && ((DynTrain) train).dynamics() != this) {
            throw new IllegalStateException("addTrain: " + train + " belongs to another simulation, whose"
                    + " TrainDynamics moves it; call addTrain inside that simulation (Simulation.runAsCurrent), or"
                    + " on TrainDynamics.getInstance() there");
        }
        HostedTrain st = engine.add(train);
        if (train instanceof DynTrain) {
            ((DynTrain) train).dynamicsState = st;
            ((DynTrain) train).drivenByDynamics(true);
        }
    }

    /**
     * Stops moving a train (call it in the dispose's on enter).
     *
     * @param train the train
     * @throws IllegalArgumentException if it is not registered (e.g. removed twice)
     */
    public void removeTrain(TrainHost train) {
        HostedTrain st = engine.remove(train);
        if (st == null) {
            throw new IllegalArgumentException("removeTrain: " + train + " is not moved by this TrainDynamics"
                    + " (never added, or removed already)");
        }
        if (train instanceof DynTrain && ((DynTrain) train).dynamicsState == st) {
            ((DynTrain) train).dynamicsState = null;
            ((DynTrain) train).drivenByDynamics(false);
        }
    }

    /**
     * @param train a train
     * @return true if it is moved by this instance
     */
    public boolean contains(TrainHost train) {
        // The state a DynTrain keeps answers without a lookup (each supervision asks, for every train).
        return stateOf(train) != null;
    }

    /**
     * Asks for a re-plan of a registered train whose movement authority has grown, unless it holds its speed on a
     * cruise that nothing can end before the next calculation, or holds as a follower on the curve of its lead: a
     * stop point further away only lengthens such a cruise, and the next calculation checks the hold again; or
     * unless the regular calculation of this instant is still to come, which plans it anyway.
     *
     * @param train the train (ignored if not registered)
     * @param timeS model time now, s
     */
    void authorityGrew(TrainHost train, double timeS) {
        HostedTrain st = stateOf(train);
        if (st != null) {
            engine.authorityGrew(st, timeS);
        }
    }

    /**
     * A registered train was looked at by the supervision and its authority did not grow (see
     * {@link DynamicsEngine#lookedAtUnchanged}).
     *
     * @param train the train (ignored if not registered)
     * @param timeS model time now, s
     */
    void lookedAtUnchanged(TrainHost train, double timeS) {
        HostedTrain st = stateOf(train);
        if (st != null) {
            engine.lookedAtUnchanged(st, timeS);
        }
    }

    /**
     * Plans a registered train again at once: the train ahead it follows by its motion has been given a new one (see
     * {@link DynamicsEngine#trainAheadChanged}).
     *
     * @param train the train (ignored if not registered)
     * @param timeS model time now, s
     */
    void trainAheadChanged(TrainHost train, double timeS) {
        HostedTrain st = stateOf(train);
        if (st != null) {
            engine.trainAheadChanged(st, timeS);
        }
    }

    /**
     * Until when a registered train's plan needs no look at its movement authority (see
     * {@link DynamicsEngine#holdsWithoutLookUntilS}).
     *
     * @param train the train
     * @param timeS model time now, s
     * @return the time, s (now if it needs one, or is not registered)
     */
    double holdsWithoutLookUntilS(TrainHost train, double timeS) {
        HostedTrain st = stateOf(train);
        return st != null ? engine.holdsWithoutLookUntilS(st, timeS) : timeS;
    }

    /**
     * How many times a train has been planned so far: regular calculations of trains not left alone on a hold, and
     * re-plans within a period. For measuring what a simulation costs (a plan is the expensive part of a
     * train-step; a train holding its speed costs none).
     *
     * @return the number of plans since this dynamics was created
     */
    public long plans() {
        return engine.plans();
    }

    /** @return the registered trains, in the order they were added */
    public List<TrainHost> trains() {
        return engine.trains();
    }

    /**
     * Sets a new required speed: the dynamics accelerates or brakes the train to it and holds it.
     * A host braking to its stop target by itself ({@link TrainHost#brakeToStopTargetMps2}) goes on
     * braking: the new speed applies once it stands.
     *
     * @param train a registered train
     * @param speedMps required speed, m/s, not negative
     */
    public void accelerate(TrainHost train, double speedMps) {
        if (!(speedMps >= 0.0) || Double.isInfinite(speedMps)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "accelerate: required speed must be finite and >= 0 m/s, was %s", speedMps));
        }
        engine.require(state(train, "accelerate"), speedMps);
    }

    /**
     * Brakes the train with its service brake until it stands still.
     *
     * @param train a registered train
     */
    public void stop(TrainHost train) {
        engine.require(state(train, "stop"), 0.0);
    }

    /**
     * @param train a registered train
     * @return what the driver did at the last calculation
     */
    public DrivingMode mode(TrainHost train) {
        return engine.mode(state(train, "mode"));
    }

    /**
     * @param train a registered train
     * @return the forces at the last calculation, or null before the first
     */
    public ForceBreakdown lastForces(TrainHost train) {
        return engine.lastForces(state(train, "lastForces"));
    }

    /**
     * @param train a registered train
     * @return the required speed, m/s
     */
    public double requiredSpeed(TrainHost train) {
        return engine.requiredSpeedMps(state(train, "requiredSpeed"));
    }

    /** A registered train's state: the one a DynTrain keeps if this instance moves it, else looked up. */
    private HostedTrain stateOf(TrainHost train) {
        if (train instanceof DynTrain) {
            HostedTrain kept = ((DynTrain) train).dynamicsState;
            // Asked of another instance, the train is not moved by it: looked up, and not found there.
            if (kept != null && kept.isMovedBy(engine)) {
                return kept;
            }
        }
        return engine.lookUp(train);
    }

    private HostedTrain state(TrainHost train, String operation) {
        HostedTrain st = stateOf(train);
        if (st == null) {
            throw new IllegalArgumentException(operation + ": " + train + " is not moved by this TrainDynamics;"
                    + " call addTrain first");
        }
        return st;
    }

    /**
     * Runs an action for every registered train (the paper's processTrains).
     *
     * @param action the callback
     */
    public void processTrains(ActionTrain action) {
        Checks.notNull("action", action);
        for (TrainHost t : new ArrayList<>(engine.trains())) {
            action.action(t);
        }
    }

    // ---------------------------------------------------------------- calculation

    /**
     * Computes and sets every registered train's speed for the period that starts now (activity
     * scanning; call it from a cyclic event: {@code calculateSpeeds(time())}).
     *
     * @param time model time now, s
     * @throws IllegalArgumentException if the time is before the previous calculation's, or (inside
     *     one of our simulations) not the simulation's clock
     */
    public void calculateSpeeds(double time) {
        Checks.finite("calculateSpeeds: time (s)", time);
        double lastCalculationS = engine.lastCalculationS();
        if (time < lastCalculationS - 1e-9) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "calculateSpeeds(%s): time goes back; the previous calculation was at %s s", time,
                    lastCalculationS));
        }
        Simulation sim = Simulation.currentOrNull();
        if (sim != null && sim.attachmentOrNull(TrainDynamics.class) == this
                && Math.abs(sim.time() - time) > 1e-9 * Math.max(1.0, Math.abs(time))) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "calculateSpeeds(%s): the simulation's clock says %s s; pass time()", time, sim.time()));
        }
        engine.calculateAll(time);
    }

    /**
     * Plans one train again from now until the next regular calculation, for a host that asked for
     * it with {@link TrainHost#requestReplanS(double)}.
     *
     * @param train a registered train (ignored if removed meanwhile)
     * @param time model time now, s
     */
    public void recalculate(TrainHost train, double time) {
        HostedTrain st = stateOf(train);
        if (st != null) {
            engine.recalculate(st, time);
        }
    }

    /** @return a number that changes whenever a track feature is registered or a setting changes */
    long featuresVersion() {
        return engine.featuresVersion();
    }

    /**
     * The line limits along a route: each track's own and the ones registered here.
     *
     * @param route the route
     * @param maxSpeedMps the train's own maximum, m/s
     * @param lengthM the train's length, m
     * @return the limits with the rear-clearing rule
     */
    SpeedLimitProfile lineLimits(TrackRoute route, double maxSpeedMps, double lengthM) {
        return engine.lineLimits(route, maxSpeedMps, lengthM);
    }
}
