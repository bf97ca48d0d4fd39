package org.traindyn.blocks;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.LIMIT_MPS;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackEndpoint;
import org.traindyn.network.TrackRoute;
import org.traindyn.testing.TestTrains;

/**
 * A random model for the property tests: an entry track, a chain of random segments (some with
 * curves and gradients), a station with random platforms, an exit track; random trains from a
 * source stop on a random free platform, dwell, and leave. Checks the invariants at every calculation.
 */
final class StationModel {

    static final double MAX_CRUISE_MPS = 40.0;

    final Simulation sim;
    final RailModel model;
    final TrainSource<DynTrain> source;
    final TrainDispose<DynTrain> dispose;
    /** time, train number, route distance, speed at every calculation, in order. */
    final List<double[]> trajectory = new ArrayList<>();
    private final Map<Train, TrackRoute> lastRoute = new IdentityHashMap<>();
    private final Map<Train, Double> lastDistance = new IdentityHashMap<>();
    private final Map<Train, Integer> numbers = new IdentityHashMap<>();
    private int made;

    StationModel(long seed, int trains, double periodS) {
        this(seed, trains, periodS, true);
    }

    /** @param dynamics false: the trains are never added to the dynamics and move at constant rates */
    StationModel(long seed, int trains, double periodS, boolean dynamics) {
        sim = new Simulation(seed);
        Random r = sim.random();
        RailwayNetwork net = new RailwayNetwork();
        double x = 0;
        RailwayTrack in = net.addTrack("in", ShapePolyLine.of(x, 0, x += 800, 0));
        RailwayTrack prev = in;
        List<RailwayTrack> chain = new ArrayList<>();
        int segments = 1 + r.nextInt(4);
        for (int i = 0; i < segments; i++) {
            double len = 500 + 1500 * r.nextDouble();
            RailwayTrack t = net.addTrack("c" + i, ShapePolyLine.of(x, 0, x + len / 2, 50, x += len, 0));
            net.addSwitch("sc" + i, prev.end(), t.start());
            chain.add(t);
            prev = t;
        }
        int platforms = 1 + r.nextInt(3);
        List<RailwayTrack> platform = new ArrayList<>();
        List<org.traindyn.network.TrackEndpoint> entryEnds = new ArrayList<>(List.of(prev.end()));
        for (int i = 0; i < platforms; i++) {
            double len = 450 + 500 * r.nextDouble();
            RailwayTrack p = net.addTrack("p" + i, ShapePolyLine.of(x, 20 * i, x + len, 20 * i));
            platform.add(p);
            entryEnds.add(p.start());
        }
        joinFan(net, "station in", entryEnds);
        RailwayTrack out = net.addTrack("out", ShapePolyLine.of(x + 1000, 0, x + 2500, 0));
        List<org.traindyn.network.TrackEndpoint> exitEnds = new ArrayList<>(List.of(out.start()));
        for (RailwayTrack p : platform) {
            exitEnds.add(p.end());
        }
        joinFan(net, "station out", exitEnds);
        model = RailModel.create(sim, net);
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            for (RailwayTrack c : chain) {
                if (r.nextBoolean()) {
                    td.addArc(c.shape(), 400 + r.nextInt(1500));
                } else {
                    td.addGradient(c.shape(), -6 + 12 * r.nextDouble());
                }
            }
        });
        source = new TrainSource<DynTrain>(model, "source", () -> newTrain(r))
                .entry(in, 700, Direction.FORWARD).interarrival(() -> 30 + 300 * r.nextDouble()).maxArrivals(trains)
                .onExit(t -> {
                    if (dynamics) {
                        TrainDynamics.getInstance().addTrain(t);
                    }
                });
        dispose = source.connect(new TrainMoveTo<DynTrain>(model, "to platform")
                        .target(t -> platform.get(r.nextInt(platform.size()))).checkFreeSpaceOnTarget(true))
                .connect(new TrainDelay<DynTrain>(model, "dwell", t -> 20 + 40 * r.nextDouble()))
                .connect(new TrainMoveTo<DynTrain>(model, "leave").target(out).checkFreeSpaceOnTarget(true)
                        .finish(TrainMoveTo.Finish.DO_NOT_STOP).cruiseSpeedMps(25))
                .connect(new TrainDispose<DynTrain>(model, "exit").onEnter(t -> {
                    if (dynamics) {
                        TrainDynamics.getInstance().removeTrain(t);
                    }
                }));
        sim.scheduleCyclic(0, periodS, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        sim.scheduleCyclic(0, periodS, this::check);
    }

    /** One end to the others: a turnout for two or more, a joint for one. */
    private static void joinFan(RailwayNetwork net, String id, List<org.traindyn.network.TrackEndpoint> ends) {
        if (ends.size() == 2) {
            net.addJoint(id, ends.get(0), ends.get(1));
        } else {
            net.addTurnout(id, ends.get(0), ends.subList(1, ends.size()).toArray(new org.traindyn.network.TrackEndpoint[0]));
        }
    }

    private DynTrain newTrain(Random r) {
        TrainCharacteristics tc = TestTrains.osrdStandardLike("t" + made, 300_000 + 900_000 * r.nextDouble(),
                150_000 + 300_000 * r.nextDouble(), 0.3 + 0.6 * r.nextDouble(), 100 + 300 * r.nextDouble());
        DynTrain t = new DynTrain(model, "t" + made, tc);
        t.setCruiseSpeedMps(15 + (MAX_CRUISE_MPS - 15) * r.nextDouble());
        t.setAccelerationMps2(0.2 + 0.8 * r.nextDouble());
        t.setDecelerationMps2(0.3 + 0.7 * r.nextDouble());
        numbers.put(t, made++);
        return t;
    }

    private void check() {
        assertTrue(model.occupancy().collisions().isEmpty(), () -> "overlap at " + sim.time() + ": "
                + model.occupancy().collisions());
        for (Train t : model.trains()) {
            double v = t.getSpeed();
            double limit = Math.min(((DynTrain) t).getTrainCharacteristics().maxSpeedMps(), t.getMoveCruiseSpeedMps());
            assertTrue(v >= 0.0 && v <= limit + LIMIT_MPS, () -> t + " at speed " + v + " m/s, limit " + limit);
            double s = t.getRouteDistance();
            if (lastRoute.get(t) == t.getRoute()) {
                double before = lastDistance.get(t);
                assertTrue(s >= before - POSITION_ROUNDING_M,
                        () -> t + " went back from " + before + " to " + s + " m");
            }
            lastRoute.put(t, t.getRoute());
            lastDistance.put(t, s);
            trajectory.add(new double[] {sim.time(), numbers.get(t), s, v});
        }
    }

    double[] flatTrajectory() {
        double[] all = new double[trajectory.size() * 4];
        for (int i = 0; i < trajectory.size(); i++) {
            System.arraycopy(trajectory.get(i), 0, all, 4 * i, 4);
        }
        return all;
    }
}
