package org.traindyn.examples.passingloop;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.examples.casestudy.TrainCatalog;
import org.traindyn.examples.casestudy.TrainType;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.Signal;
import org.traindyn.network.TrackPosition;

/**
 * One run of the passing-loop example, written as a user builds the model: the network ({@link LoopLine}),
 * per direction TrainSource → TrainMoveTo (its route given, running on at the end) → TrainDispose, the
 * paper's recipe ({@code addTrain} in the source's on exit, {@code removeTrain} in the dispose's on enter,
 * a cyclic event calling {@code calculateSpeeds}), and nothing else: no line of it keeps trains apart or
 * decides who waits. The library's interlocking does that from the signals. The rest of this class only
 * watches: it samples every train at each calculation and takes the pictures.
 */
public final class PassingLoopModel {

    private final LoopScenario scenario;
    private final LoopLine line = new LoopLine();
    private final Simulation sim;
    private final RailModel model;
    private final Map<Train, LoopTrainRecord> records = new IdentityHashMap<>();
    private final List<LoopTrainRecord> planned = new ArrayList<>();
    private final List<LoopSnapshot> snapshots = new ArrayList<>();
    private final List<String> pictured = new ArrayList<>();
    private final TrainSource<DynTrain> fromWest;
    private final TrainSource<DynTrain> fromEast;
    private final TrainDispose<DynTrain> dispose;
    private long collisionsSeen;
    private long calculations;

    /**
     * Builds the model with each direction's route given (eastbound through the loop's main track,
     * westbound through its siding); nothing runs until {@link #run()}.
     *
     * @param scenario the settings
     * @param catalog the train characteristics (the case study's train files)
     */
    public PassingLoopModel(LoopScenario scenario, TrainCatalog catalog) {
        this(scenario, catalog, true);
    }

    /**
     * Builds the model.
     *
     * @param scenario the settings
     * @param catalog the train characteristics
     * @param givenRoutes true: each direction's route is given; false: found by the library (both directions
     *                    then take the shorter loop track, the main one, and cannot cross)
     */
    PassingLoopModel(LoopScenario scenario, TrainCatalog catalog, boolean givenRoutes) {
        this.scenario = scenario;
        this.sim = new Simulation(scenario.seed);
        this.model = RailModel.create(sim, line.network());
        model.dispatcher().setRules(scenario.dispatching);
        Random random = sim.random();
        Deque<LoopTrainRecord> east = new ArrayDeque<>();
        Deque<LoopTrainRecord> west = new ArrayDeque<>();
        double[] eastTimes = new double[scenario.trainsEachWay];
        double[] westTimes = new double[scenario.trainsEachWay];
        for (int i = 0; i < scenario.trainsEachWay; i++) {
            for (boolean eastbound : new boolean[] {true, false}) {
                String type = LoopScenario.isRegional(i, eastbound) ? TrainType.REGIONAL.label() : TrainType.FREIGHT.label();
                LoopTrainRecord r = new LoopTrainRecord((eastbound ? "E" : "W") + (i + 1), type, eastbound);
                r.plannedDepartureS = scenario.firstDepartureS + i * scenario.headwayS;
                double departure = r.plannedDepartureS + random.nextDouble() * scenario.maxDepartureDelayS;
                (eastbound ? east : west).add(r);
                (eastbound ? eastTimes : westTimes)[i] = departure;
                planned.add(r);
            }
        }
        TrackPosition w = line.departure(true);
        TrackPosition e = line.departure(false);
        fromWest = new TrainSource<DynTrain>(model, "from West", () -> make(east.removeFirst(), catalog))
                .entry(w.track(), w.offsetM(), w.direction()).onExit(this::entered);
        fromEast = new TrainSource<DynTrain>(model, "from East", () -> make(west.removeFirst(), catalog))
                .entry(e.track(), e.offsetM(), e.direction()).onExit(this::entered);
        fromWest.arrivalTimes(eastTimes);
        fromEast.arrivalTimes(westTimes);
        dispose = new TrainDispose<DynTrain>(model, "leave").onEnter(this::left);
        fromWest.connect(move("eastbound", line.route(true), givenRoutes)).connect(dispose);
        fromEast.connect(move("westbound", line.route(false), givenRoutes)).connect(dispose);
    }

    /** The one move of each direction: to the end of its arrival track, running on into the dispose. */
    private TrainMoveTo<DynTrain> move(String name, List<RailwayTrack> route, boolean given) {
        TrainMoveTo<DynTrain> m = new TrainMoveTo<>(model, name);
        if (given) {
            m.route(route);
        } else {
            m.target(route.get(route.size() - 1));
        }
        return m.finish(TrainMoveTo.Finish.DO_NOT_STOP);
    }

    private DynTrain make(LoopTrainRecord r, TrainCatalog catalog) {
        TrainType type = r.type().equals(TrainType.REGIONAL.label()) ? TrainType.REGIONAL : TrainType.FREIGHT;
        DynTrain t = new DynTrain(model, r.name(), catalog.characteristics(type));
        records.put(t, r);
        return t;
    }

    private void entered(DynTrain t) {
        TrainDynamics.getInstance().addTrain(t);
        records.get(t).entryS = sim.time();
        sample(t);
    }

    private void left(DynTrain t) {
        TrainDynamics.getInstance().removeTrain(t);
        sample(t);
        records.get(t).exitS = sim.time();
    }

    // ---------------------------------------------------------------- the run

    /**
     * Runs the scenario to its end.
     *
     * @return what happened
     * @throws org.traindyn.dispatch.DeadlockException if trains came to wait for each other in a cycle
     */
    public PassingLoopResult run() {
        sim.scheduleCyclic(0.0, scenario.calculationPeriodS, () -> {
            TrainDynamics.getInstance().calculateSpeeds(sim.time());
            calculations++;
            collisionsSeen += model.occupancy().collisions().size();
            for (Train t : model.trains()) {
                sample(t);
            }
            pictureCrossings();
        });
        sim.runUntil(scenario.durationS);
        return new PassingLoopResult(scenario, planned, snapshots, fromWest.entered() + fromEast.entered(),
                dispose.disposed(), model.trains().size(), collisionsSeen, calculations);
    }

    /** Records the train's state now, its loop times and the time it stands waiting for a route. */
    private void sample(Train t) {
        if (!t.isOnNetwork()) {
            return;
        }
        LoopTrainRecord r = records.get(t);
        double now = sim.time();
        if (r.samples() > 0 && r.lastTime() == now) {
            return;
        }
        double head = LoopLine.lineCoordinateM(t.getHeadPosition());
        double rear = LoopLine.lineCoordinateM(t.getTailPosition());
        boolean waiting = t.getSpeed() == 0.0 && t.isWaitingForRoute();
        if (r.samples() > 0) {
            double t0 = r.lastTime();
            double s0 = r.lastHead();
            double into = r.eastbound() ? LoopLine.LOOP_WEST_M : LoopLine.LOOP_EAST_M;
            double outOf = r.eastbound() ? LoopLine.LOOP_EAST_M : LoopLine.LOOP_WEST_M;
            if (Double.isNaN(r.loopArrivalS) && passed(r.eastbound(), s0, head, into)) {
                r.loopArrivalS = t0 + (into - s0) / (head - s0) * (now - t0);
            }
            if (Double.isNaN(r.loopDepartureS) && passed(r.eastbound(), s0, head, outOf)) {
                r.loopDepartureS = t0 + (outOf - s0) / (head - s0) * (now - t0);
            }
            // Standing waiting at the last sample: the whole period since counts (the wait is known to a period).
            if (r.lastWaiting()) {
                r.waitingS += now - t0;
                r.waits.get(r.waits.size() - 1).durationS += now - t0;
            }
        }
        if (waiting && (r.samples() == 0 || !r.lastWaiting())) {
            r.waits.add(new LoopTrainRecord.Wait(signalAt(t), now));
        }
        r.sample(now, head, rear, t.getSpeed(), t.getTrack().id(), waiting);
    }

    private static boolean passed(boolean eastbound, double before, double now, double x) {
        return eastbound ? before < x && now >= x : before > x && now <= x;
    }

    /** The signal the train's head stands at, or empty. */
    private String signalAt(Train t) {
        TrackPosition h = t.getHeadPosition();
        for (Signal s : line.network().signalsOn(h.track())) {
            if (s.direction() == h.direction() && Math.abs(s.offsetM() - h.offsetM()) < 1.0) {
                return s.id();
            }
        }
        return "";
    }

    /**
     * Takes a picture when a crossing is under way: one train stands waiting on its loop track while the
     * head of a train of the other direction has just come onto the other loop track. One per pair.
     */
    private void pictureCrossings() {
        for (Train waiter : model.trains()) {
            LoopTrainRecord w = records.get(waiter);
            if (!w.lastWaiting() || !line.isLoopTrack(waiter.getTrack())) {
                continue;
            }
            for (Train passer : model.trains()) {
                LoopTrainRecord p = records.get(passer);
                String pair = w.name() + "/" + p.name();
                if (p.eastbound() == w.eastbound() || !line.isLoopTrack(passer.getTrack()) || pictured.contains(pair)) {
                    continue;
                }
                pictured.add(pair);
                String at = w.waits().get(w.waits().size() - 1).signal();
                snapshots.add(LoopSnapshot.take(model, String.format(Locale.ROOT,
                        "%s %s waits at signal %s on the %s while %s %s comes into the %s", w.type(), w.name(), at,
                        waiter.getTrack().id(), p.type(), p.name(), passer.getTrack().id()), x -> records.get(x).eastbound()));
            }
        }
    }

    /** @return the network */
    public LoopLine line() {
        return line;
    }

    /** @return the rail model (for tests: its interlocking and occupancy) */
    public RailModel railModel() {
        return model;
    }

    /** @return the simulation */
    public Simulation simulation() {
        return sim;
    }
}
