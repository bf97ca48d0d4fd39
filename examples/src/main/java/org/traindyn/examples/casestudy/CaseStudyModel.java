package org.traindyn.examples.casestudy;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.DoubleConsumer;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainBlock;
import org.traindyn.blocks.TrainDelay;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayTrack;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.ForceBreakdown;

/**
 * One run of the case study, written the way a user builds the model: network, blocks
 * TrainSource → PlatformAllocator → SelectOutput by platform → TrainMoveTo (A1, A2 or A3) → TrainDelay →
 * SelectOutput by type → (regional: stop at B and C) → TrainMoveTo (exit) → TrainDispose, and the
 * paper's recipe: {@code addTrain} in
 * the source's on exit, {@code removeTrain} in the dispose's on enter, and a cyclic event calling
 * {@code TrainDynamics.getInstance().calculateSpeeds(time())}.
 */
public final class CaseStudyModel {

    /** Simulated seconds between two progress reports. */
    private static final double PROGRESS_EVERY_S = 60.0;

    private final Scenario scenario;
    private final Kinematics kinematics;
    private final Topology topology = new Topology();
    private final Simulation sim;
    private final RailModel model;
    private final TrafficPlan plan;
    private final Map<Train, TrainRecord> records = new IdentityHashMap<>();
    private final Map<Train, TrafficPlan.PlannedTrain> planned = new IdentityHashMap<>();
    private final Map<Train, double[]> lastSample = new IdentityHashMap<>();
    private final List<Snapshot> snapshots = new ArrayList<>();
    private final TrainSource<Train> source;
    private final TrainDispose<Train> dispose;
    private final PlatformAllocator<Train> allocator;
    private long collisionsSeen;
    private long calculations;

    /**
     * Builds the model; nothing runs until {@link #run(DoubleConsumer)}.
     *
     * @param scenario the settings
     * @param catalog the train characteristics
     * @param kinematics how the trains move
     */
    public CaseStudyModel(Scenario scenario, TrainCatalog catalog, Kinematics kinematics) {
        this.scenario = scenario;
        this.kinematics = kinematics;
        this.sim = new Simulation(scenario.seed);
        this.model = RailModel.create(sim, topology.network());
        this.plan = TrafficPlan.draw(scenario, sim.random(), topology.platformsA().size());
        List<TrafficPlan.PlannedTrain> queue = new ArrayList<>(plan.trains());
        source = new TrainSource<Train>(model, "source", () -> makeTrain(queue.remove(0), catalog))
                .entry(topology.entry(), Topology.ENTRY_OFFSET_M, Direction.FORWARD)
                .initialSpeedMps(scenario.entrySpeedKmh / 3.6)
                .onExit(this::entered);
        source.arrivalTimes(plan.arrivalTimesS());
        allocator = new PlatformAllocator<>(model, "platform of A", topology.platformsA(),
                t -> planned.get(t).platformOrder());
        dispose = new TrainDispose<Train>(model, "dispose").onEnter(this::disposed);
        TrainDelay<Train> dwellA = new TrainDelay<>(model, "dwell A", scenario.dwellStationAS);
        source.connect(allocator).connect(toPlatformOfA(dwellA));
        dwellA.connect(new SelectOutput<Train>(model, "stops at B and C?", t -> planned.get(t).type().stopsAtBAndC(),
                        regionalStops()))
                .connect(toExit("run through to exit", 0));
    }

    /**
     * One move block per platform of A, chosen by the allocator's reservation, each with its route
     * given: found automatically, the shortest way to a point near the far end of A1 or A3 runs
     * over A2 and back through the east switch (RailwayNetwork.findRoute allows that reversal).
     */
    private TrainBlock<Train> toPlatformOfA(TrainDelay<Train> dwellA) {
        List<RailwayTrack> platforms = topology.platformsA();
        TrainBlock<Train> first = null;
        SelectOutput<Train> previous = null;
        for (int i = 0; i < platforms.size(); i++) {
            RailwayTrack p = platforms.get(i);
            TrainMoveTo<Train> move = new TrainMoveTo<Train>(model, "to " + p.id())
                    .target(p, p.length() - Topology.STOP_BEFORE_END_M)
                    .route(List.of(p))
                    .finish(TrainMoveTo.Finish.STOP_AT_TARGET).onArrival(t -> arrived(t, 0));
            move.connect(dwellA);
            TrainBlock<Train> entry = i == platforms.size() - 1 ? move
                    : new SelectOutput<Train>(model, "on " + p.id() + "?", t -> allocator.platformOf(t) == p, move);
            if (previous != null) {
                previous.connect(entry);
            } else {
                first = entry;
            }
            previous = entry instanceof SelectOutput ? (SelectOutput<Train>) entry : null;
        }
        return first;
    }

    /** The stops of regional trains at B and C, then on to the exit. */
    private TrainMoveTo<Train> regionalStops() {
        TrainMoveTo<Train> toB = new TrainMoveTo<Train>(model, "to B").target(topology.platformB(), stopOffset(topology.platformB()))
                .onEnter(t -> departed(t, 0)).onArrival(t -> arrived(t, 1));
        toB.connect(new TrainDelay<Train>(model, "dwell B", scenario.dwellRegionalS))
                .connect(new TrainMoveTo<Train>(model, "to C").target(topology.platformC(), stopOffset(topology.platformC()))
                        .onEnter(t -> departed(t, 1)).onArrival(t -> arrived(t, 2)))
                .connect(new TrainDelay<Train>(model, "dwell C", scenario.dwellRegionalS))
                .connect(toExit("C to exit", 2));
        return toB;
    }

    private static double stopOffset(RailwayTrack platform) {
        return platform.length() - Topology.STOP_BEFORE_END_M;
    }

    private TrainMoveTo<Train> toExit(String name, int departingFrom) {
        TrainMoveTo<Train> m = new TrainMoveTo<Train>(model, name).target(topology.exit())
                .finish(TrainMoveTo.Finish.DO_NOT_STOP).onEnter(t -> departed(t, departingFrom));
        m.connect(dispose);
        return m;
    }

    private Train makeTrain(TrafficPlan.PlannedTrain p, TrainCatalog catalog) {
        TrainCharacteristics tc = catalog.characteristics(p.type());
        Train t;
        if (kinematics == Kinematics.DYNAMICS) {
            t = new DynTrain(model, p.name(), tc);
        } else {
            t = new Train(model, p.name(), tc.lengthM());
            t.setAccelerationMps2(scenario.constantAccelerationMps2);
            t.setDecelerationMps2(scenario.constantDecelerationMps2);
            // The same top speed as the dynamic train of its type; the line limits apply to both.
            t.setCruiseSpeedMps(tc.maxSpeedMps());
        }
        planned.put(t, p);
        records.put(t, new TrainRecord(p.name(), p.type()));
        return t;
    }

    // ---------------------------------------------------------------- callbacks

    private void entered(Train t) {
        if (t instanceof DynTrain) {
            TrainDynamics.getInstance().addTrain((DynTrain) t);
        }
        records.get(t).entryS = sim.time();
    }

    private void arrived(Train t, int station) {
        TrainRecord r = records.get(t);
        r.arrivalS[station] = sim.time();
        if (station == 0) {
            r.platform = t.getTrack().id();
            r.stopErrorAM = stopOffset(t.getTrack()) - t.getOffset();
            r.arrivalSpeedAMps = t.getSpeed();
        }
    }

    private void departed(Train t, int station) {
        records.get(t).departureS[station] = sim.time();
        if (station == 0) {
            allocator.departed(t);
        }
    }

    private void disposed(Train t) {
        if (t instanceof DynTrain) {
            TrainDynamics.getInstance().removeTrain((DynTrain) t);
        }
        sample(t);
        records.get(t).exitS = sim.time();
        lastSample.remove(t);
    }

    // ---------------------------------------------------------------- the run

    /**
     * Runs the scenario to its end.
     *
     * @param progress receives the model time now and then, s
     * @return what happened
     */
    public CaseStudyResult run(DoubleConsumer progress) {
        sim.runAsCurrent(() -> {
            topology.registerTrackFeatures();
            topology.registerLineLimits(scenario.lineSpeedKmh);
        });
        double period = scenario.calculationPeriodS;
        sim.scheduleCyclic(0.0, period, () -> {
            if (kinematics == Kinematics.DYNAMICS) {
                TrainDynamics.getInstance().calculateSpeeds(sim.time());
            }
            calculations++;
            collisionsSeen += model.occupancy().collisions().size();
            for (Train t : model.trains()) {
                sample(t);
            }
        });
        for (double ts : scenario.snapshotTimesS) {
            sim.scheduleAt(ts, () -> snapshots.add(Snapshot.take(sim.time(), new ArrayList<>(model.trains()),
                    t -> planned.get(t).type())));
        }
        sim.scheduleCyclic(0.0, PROGRESS_EVERY_S, () -> progress.accept(sim.time()));
        sim.runUntil(scenario.durationS);
        Map<String, TrainRecord> byName = new LinkedHashMap<>();
        for (TrafficPlan.PlannedTrain p : plan.trains()) {
            records.values().stream().filter(r -> r.name().equals(p.name())).findFirst()
                    .ifPresent(r -> byName.put(r.name(), r));
        }
        return new CaseStudyResult(scenario, kinematics, topology, new ArrayList<>(byName.values()), snapshots,
                plan.trains().size(), source.arrivals(), source.entered(), dispose.disposed(), model.trains().size(),
                collisionsSeen, calculations, sim.firedEvents());
    }

    /** Records the train's state; adds the traction work done since its last sample. */
    private void sample(Train t) {
        if (!t.isOnNetwork()) {
            return;
        }
        TrainRecord r = records.get(t);
        double now = sim.time();
        double v = t.getSpeed();
        double[] last = lastSample.get(t);
        DrivingMode mode = Kinematics.modeOf(t);
        double traction = 0.0;
        if (t instanceof DynTrain && t.isDrivenByDynamics()) {
            DynTrain d = (DynTrain) t;
            mode = d.getMode();
            ForceBreakdown f = d.getForces();
            traction = f == null ? 0.0 : Math.max(0.0, f.tractionN());
        }
        if (last != null && now > last[0]) {
            // The traction of the last calculation acts over the distance run since, at constant acceleration.
            r.tractionEnergyJ += last[2] * (last[1] + v) / 2.0 * (now - last[0]);
        }
        if (last != null && now == last[0]) {
            return;
        }
        lastSample.put(t, new double[] {now, v, traction});
        double pos = topology.lineCoordinateM(t.getHeadPosition());
        r.sample(now, pos, v, t.getCurrentAccelerationMps2(), mode);
        if (!planned.get(t).type().stopsAtBAndC()) {
            passings(r, pos);
        }
    }

    /** Times at which a train running through B and C passed their stop points, interpolated between samples. */
    private void passings(TrainRecord r, double pos) {
        int n = r.samples();
        if (n < 2) {
            return;
        }
        double s0 = r.positionAt(n - 2);
        double t0 = r.timeAt(n - 2);
        for (int st = 1; st <= 2; st++) {
            double x = topology.stopPositionM(st);
            if (Double.isNaN(r.arrivalS[st]) && s0 < x && pos >= x) {
                double f = (x - s0) / (pos - s0);
                r.arrivalS[st] = t0 + f * (r.timeAt(n - 1) - t0);
                r.departureS[st] = r.arrivalS[st];
            }
        }
    }
}
