package org.traindyn;

import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Supplier;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackRoute;
import org.traindyn.physics.Checks;
import org.traindyn.physics.CurveResistanceFormula;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.ForceBreakdown;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.RocklCurveResistance;
import org.traindyn.physics.TunnelType;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;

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
    public static final double DEFAULT_PERIOD_S = 1.0;

    private static final ThreadLocal<TrainDynamics> OUTSIDE_SIMULATION = ThreadLocal.withInitial(TrainDynamics::new);

    /** Registered curves, gradients and tunnels by track: our polylines, or a host tool's track objects. */
    private final Map<Object, TrackFeatures> features = new IdentityHashMap<>();
    private final Map<DynamicTrain, TrainState> states = new IdentityHashMap<>();
    private final List<DynamicTrain> order = new ArrayList<>();
    /** The states in the order of {@link #order}, so that a calculation does not look trains up. */
    private final List<TrainState> stateList = new ArrayList<>();
    private CurveResistanceFormula curveFormula = RocklCurveResistance.standardGauge();
    private MassModel massModel = MassModel.POINT_MASS;
    private Supplier<MotionIntegrator> integratorFactory = RungeKutta4Integrator::new;
    private double maxStepS = 1.0;
    private SpeedPlanner planner;
    private double periodS = DEFAULT_PERIOD_S;
    private double lastCalculationS = Double.NaN;
    /** True once the period has been set or measured between two calculations. */
    private boolean periodKnown;
    /** Changes whenever a curve, gradient or tunnel is registered, so cached windows are refilled. */
    private long featuresVersion;

    /** A new, empty instance; most models use {@link #getInstance()} instead. */
    public TrainDynamics() {
    }

    /**
     * The instance of the simulation running on the calling thread (one per {@link Simulation});
     * outside any simulation of ours (e.g. inside AnyLogic) one per thread, see {@link #reset()}.
     *
     * @return the instance
     */
    public static TrainDynamics getInstance() {
        return Simulation.currentIfAny()
                .map(sim -> sim.attachment(TrainDynamics.class, TrainDynamics::new))
                .orElseGet(OUTSIDE_SIMULATION::get);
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
     * {@link DynamicTrain#getTrackKey()}.
     *
     * @param track the track object, compared by identity
     * @param radius curve radius, m
     */
    public void addArc(Object track, int radius) {
        Checks.notNull("track", track);
        try {
            featuresOf(track).curve(radius, curveFormula);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("addArc: " + e.getMessage(), e);
        }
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
     * Registers a gradient on a track of a host tool, matched with {@link DynamicTrain#getTrackKey()}.
     *
     * @param track the track object, compared by identity
     * @param permille gradient, ‰, positive uphill in the track's own direction
     */
    public void addGradient(Object track, double permille) {
        Checks.notNull("track", track);
        featuresOf(track).gradient(Checks.finite("addGradient: gradient (permille)", permille));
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
     * Registers a tunnel on a track of a host tool, matched with {@link DynamicTrain#getTrackKey()}.
     *
     * @param track the track object, compared by identity
     * @param singleTrack true for a single-track tunnel
     */
    public void addTunnel(Object track, boolean singleTrack) {
        Checks.notNull("track", track);
        featuresOf(track).tunnel((singleTrack ? TunnelType.SINGLE_TRACK : TunnelType.DOUBLE_TRACK)
                .specificResistance());
    }

    /**
     * @param formula curve resistance as a function of radius (Röckl's standard gauge by default)
     */
    public void setCurveFormula(CurveResistanceFormula formula) {
        this.curveFormula = Checks.notNull("curve formula", formula);
        for (TrackFeatures f : features.values()) {
            f.recomputeCurve(formula);
        }
        featuresVersion++;
    }

    private TrackFeatures featuresOf(Object polyline) {
        featuresVersion++;
        return features.computeIfAbsent(polyline, p -> new TrackFeatures());
    }

    // ---------------------------------------------------------------- settings

    /**
     * @param model point mass at the head (the paper) or homogeneous strip (trains with a route only)
     */
    public void setMassModel(MassModel model) {
        this.massModel = Checks.notNull("mass model", model);
    }

    /**
     * @param factory the integrator for the speeds (RK4 by default; {@code PaperEulerIntegrator::new}
     *                for the paper's eqs. 21–22)
     */
    public void setIntegrator(Supplier<MotionIntegrator> factory) {
        this.integratorFactory = Checks.notNull("integrator", factory);
        this.planner = null;
    }

    /**
     * @param seconds the longest integration step inside one calculation period, s (1 by default);
     *                a host that can be planned again ({@link DynamicTrain#requestRecalculation}, as
     *                our DynTrain) gets a new constant acceleration at least this often, so that it
     *                follows the traction curve whatever the calculation period
     */
    public void setMaxStepS(double seconds) {
        this.maxStepS = Checks.positive("max step (s)", seconds);
        this.planner = null;
    }

    /**
     * @param seconds the period of the calculation event, s, used until successive calls show it
     */
    public void setCalculationPeriod(double seconds) {
        this.periodS = Checks.positive("calculation period (s)", seconds);
        this.periodKnown = true;
    }

    // ---------------------------------------------------------------- trains

    /**
     * Starts moving a train by the dynamics (call it in the source's on exit). It keeps its present
     * speed as required speed until {@link #accelerate} or {@link #stop} says otherwise.
     *
     * @param train the train
     * @throws IllegalArgumentException if it is already registered or has no characteristics
     */
    public void addTrain(DynamicTrain train) {
        Checks.notNull("train", train);
        if (states.containsKey(train)) {
            throw new IllegalArgumentException("addTrain: " + train + " is already moved by this TrainDynamics");
        }
        Checks.notNull("addTrain: " + train + " train characteristics", train.getTrainCharacteristics());
        TrainState st = new TrainState(train);
        states.put(train, st);
        order.add(train);
        stateList.add(st);
    }

    /**
     * Stops moving a train (call it in the dispose's on enter).
     *
     * @param train the train
     * @throws IllegalArgumentException if it is not registered (e.g. removed twice)
     */
    public void removeTrain(DynamicTrain train) {
        TrainState st = states.remove(train);
        if (st == null) {
            throw new IllegalArgumentException("removeTrain: " + train + " is not moved by this TrainDynamics"
                    + " (never added, or removed already)");
        }
        int i = order.indexOf(train);
        order.remove(i);
        stateList.remove(i);
    }

    /**
     * @param train a train
     * @return true if it is moved by this instance
     */
    public boolean contains(DynamicTrain train) {
        return states.containsKey(train);
    }

    /** @return the registered trains, in the order they were added */
    public List<DynamicTrain> trains() {
        return Collections.unmodifiableList(order);
    }

    /**
     * Sets a new required speed: the dynamics accelerates or brakes the train to it and holds it.
     *
     * @param train a registered train
     * @param speedMps required speed, m/s, not negative
     */
    public void accelerate(DynamicTrain train, double speedMps) {
        if (!(speedMps >= 0.0) || Double.isInfinite(speedMps)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "accelerate: required speed must be finite and >= 0 m/s, was %s", speedMps));
        }
        TrainState st = state(train, "accelerate");
        st.requiredMps = speedMps;
        st.stopping = false;
        // A host that can be planned again starts at once rather than at the next calculation.
        train.requestRecalculation(0.0);
    }

    /**
     * Brakes the train with its service brake until it stands still.
     *
     * @param train a registered train
     */
    public void stop(DynamicTrain train) {
        TrainState st = state(train, "stop");
        st.stopping = true;
        st.requiredMps = 0.0;
        train.requestRecalculation(0.0);
    }

    /**
     * @param train a registered train
     * @return what the driver did at the last calculation
     */
    public DrivingMode mode(DynamicTrain train) {
        return state(train, "mode").mode;
    }

    /**
     * @param train a registered train
     * @return the forces at the last calculation, or null before the first
     */
    public ForceBreakdown lastForces(DynamicTrain train) {
        TrainState st = state(train, "lastForces");
        // Computed on request from the state of the last calculation: the step itself allocates nothing.
        return Double.isNaN(st.lastTimeS) ? null : st.equation().breakdown(st.mode, 0.0, st.speedAtCalculation);
    }

    /**
     * @param train a registered train
     * @return the required speed, m/s
     */
    public double requiredSpeed(DynamicTrain train) {
        return state(train, "requiredSpeed").requiredMps;
    }

    private TrainState state(DynamicTrain train, String operation) {
        TrainState st = states.get(train);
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
        for (DynamicTrain t : new ArrayList<>(order)) {
            action.action(t);
        }
    }

    // ---------------------------------------------------------------- calculation

    /**
     * Computes and sets every registered train's speed for the period that starts now (activity
     * scanning; call it from a cyclic event: {@code calculateSpeeds(time())}).
     *
     * @param time model time now, s
     */
    public void calculateSpeeds(double time) {
        Checks.finite("calculateSpeeds: time (s)", time);
        if (!Double.isNaN(lastCalculationS) && time > lastCalculationS + 1e-9) {
            periodS = time - lastCalculationS;
            periodKnown = true;
        }
        lastCalculationS = time;
        for (int i = 0; i < stateList.size(); i++) {
            calculate(stateList.get(i), time, periodS, periodKnown);
        }
    }

    /**
     * Plans one train again from now until the next regular calculation, for a host that asked for
     * it with {@link DynamicTrain#requestRecalculation(double)}.
     *
     * @param train a registered train (ignored if removed meanwhile)
     * @param time model time now, s
     */
    public void recalculate(DynamicTrain train, double time) {
        TrainState st = states.get(train);
        if (st == null) {
            return;
        }
        double next = Double.isNaN(lastCalculationS) ? time + periodS : lastCalculationS + periodS;
        while (next <= time + 1e-9) {
            next += periodS;
        }
        calculate(st, time, next - time, periodKnown);
    }

    /**
     * @param periodKnown false until two regular calculations have shown the period: the horizon
     *                    is then a guess, and a host that can be planned again is asked to be
     */
    private void calculate(TrainState st, double time, double horizonS, boolean periodKnown) {
        DynamicTrain train = st.train;
        MotionEquation eq = st.equation();
        fillWindow(st, train);
        double v = Math.max(0.0, train.getSpeed());
        SpeedPlanner p = planner();
        p.plan(eq, st.window, v, st.requiredMps, st.stopping, train.getDistanceToStop(), horizonS, st.targetBraking,
                maxStepS);
        st.mode = p.firstMode;
        st.lastTimeS = time;
        st.speedAtCalculation = v;
        double speed;
        double acceleration;
        boolean partial = (p.firstPieceS < horizonS - 1e-9 || !periodKnown) && p.firstPieceS > 1e-6;
        // While the period is a guess the host holding its speed after the plan would wait too long.
        if (partial && ((p.holdsAfterFirstPiece && periodKnown)
                || (p.firstPieceEndSpeed > 0.0 && train.requestRecalculation(p.firstPieceS)))) {
            // Exact: the host runs the first piece, then holds its speed or is planned again.
            speed = p.firstPieceEndSpeed;
            acceleration = (speed - v) / p.firstPieceS;
            st.targetBraking = p.targetBrakingAfterFirstPiece;
        } else if (p.halted) {
            st.targetBraking = p.targetBraking;
            speed = 0.0;
            acceleration = p.haltS > 0.0 ? -v / p.haltS : 0.0;
        } else {
            st.targetBraking = p.targetBraking;
            speed = p.endSpeed;
            acceleration = (speed - v) / horizonS;
        }
        train.setAcceleration(acceleration);
        train.setSpeed(speed);
    }

    private SpeedPlanner planner() {
        if (planner == null) {
            planner = new SpeedPlanner(integratorFactory.get(), maxStepS);
        }
        return planner;
    }

    /** Lays out the registered features under and ahead of the train, relative to its head. */
    private void fillWindow(TrainState st, DynamicTrain train) {
        TrainCharacteristics tc = train.getTrainCharacteristics();
        TrackRoute route = train.getRoute();
        double d0 = train.getRouteDistance();
        if (route == null || Double.isNaN(d0)) {
            Object shape = train.getTrackKey();
            boolean forward = train.isMovingForward();
            if (shape == st.windowShape && forward == st.windowForward && shape != null
                    && st.windowVersion == featuresVersion) {
                // Same track as last time: the window around the head is the same stretch.
                return;
            }
            st.windowShape = shape;
            st.windowForward = forward;
            st.windowVersion = featuresVersion;
            st.window.reset(MassModel.POINT_MASS, tc.lengthM());
            TrackFeatures f = shape == null ? null : features.get(shape);
            if (f != null) {
                st.window.add(-1e12, 1e12, f.gradientPermille(forward), f.curvePermille(), f.tunnelPermille());
            }
            return;
        }
        st.windowShape = null;
        st.window.reset(massModel, tc.lengthM());
        for (int i = 0; i < route.legCount(); i++) {
            TrackRoute.Leg leg = route.leg(i);
            TrackFeatures f = features.get(leg.track().shape());
            if (f != null && leg.endM() > d0 - tc.lengthM()) {
                boolean forward = leg.direction() == org.traindyn.network.Direction.FORWARD;
                st.window.add(leg.startM() - d0, leg.endM() - d0, f.gradientPermille(forward), f.curvePermille(),
                        f.tunnelPermille());
            }
        }
    }

    /** Per-train state: the driver's command and what the last calculation found. */
    private static final class TrainState {
        final DynamicTrain train;
        final WindowTrack window = new WindowTrack();
        double requiredMps;
        boolean stopping;
        boolean targetBraking;
        DrivingMode mode = DrivingMode.STOPPED;
        double speedAtCalculation;
        Object windowShape;
        boolean windowForward;
        long windowVersion = -1;
        double lastTimeS = Double.NaN;
        private TrainCharacteristics characteristics;
        private MotionEquation equation;

        TrainState(DynamicTrain train) {
            this.train = train;
            this.requiredMps = Math.max(0.0, train.getSpeed());
        }

        MotionEquation equation() {
            TrainCharacteristics tc = train.getTrainCharacteristics();
            if (tc != characteristics) {
                characteristics = tc;
                equation = new MotionEquation(tc, window);
            }
            return equation;
        }
    }
}
