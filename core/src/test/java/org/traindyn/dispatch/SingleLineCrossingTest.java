package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.io.TrainCatalogue;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;

/** The single line of a new user: one passing loop, no signals, no routes given, trains from both ends. */
class SingleLineCrossingTest {

    @Test
    void everyTrainLeaves() {
        Simulation sim = new Simulation(1);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack wIn = net.addTrack("W in", ShapePolyLine.of(0, 0, 500, 0));
        RailwayTrack wOut = net.addTrack("W out", ShapePolyLine.of(0, -20, 500, 0));
        RailwayTrack l1 = net.addTrack("L1", ShapePolyLine.of(500, 0, 4500, 0));
        RailwayTrack la = net.addTrack("LA", ShapePolyLine.of(4500, 0, 5500, 0));
        RailwayTrack lb = net.addTrack("LB", ShapePolyLine.of(4500, 0, 4600, 30, 5400, 30, 5500, 0));
        RailwayTrack l2 = net.addTrack("L2", ShapePolyLine.of(5500, 0, 9500, 0));
        RailwayTrack eOut = net.addTrack("E out", ShapePolyLine.of(9500, 0, 10_000, 0));
        RailwayTrack eIn = net.addTrack("E in", ShapePolyLine.of(9500, 0, 10_000, -20));
        net.addTurnout("W throat", l1.start(), wIn.end(), wOut.end());
        net.addTurnout("loop W", l1.end(), la.start(), lb.start());
        net.addTurnout("loop E", l2.start(), la.end(), lb.end());
        net.addTurnout("E throat", l2.end(), eOut.start(), eIn.start());
        RailModel model = RailModel.create(sim, net);
        TrainCharacteristics emu = TrainCatalogue.find("RB425").orElseThrow();
        List<String> log = new ArrayList<>();
        TrainDispose<DynTrain> out = new TrainDispose<DynTrain>(model, "out").onEnter(t -> {
            TrainDynamics.getInstance().removeTrain(t);
            log.add(String.format(Locale.ROOT, "%s left at %.1f s", t.getName(), sim.time()));
        });
        int[] n = {0, 0};
        new TrainSource<DynTrain>(model, "from W", () -> new DynTrain(model, "eb" + n[0]++, emu))
                .entry(wIn, 400, Direction.FORWARD).interarrival(600).maxArrivals(3)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t))
                .connect(new TrainMoveTo<DynTrain>(model, "to E").target(eOut)).connect(out);
        new TrainSource<DynTrain>(model, "from E", () -> new DynTrain(model, "wb" + n[1]++, emu))
                .entry(eIn, 100, Direction.BACKWARD).interarrival(600).maxArrivals(3)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t))
                .connect(new TrainMoveTo<DynTrain>(model, "to W").target(wOut)).connect(out);
        java.util.Map<String, String> seen = new java.util.TreeMap<>();
        java.util.Map<String, double[]> waited = new java.util.TreeMap<>();
        java.util.Map<String, String> waitedAt = new java.util.TreeMap<>();
        sim.scheduleCyclic(0.0, 1.0, () -> {
            TrainDynamics.getInstance().calculateSpeeds(sim.time());
            for (org.traindyn.Train t : model.trains()) {
                String tr = t.getTrack().id();
                if (tr.equals("LA") || tr.equals("LB")) {
                    seen.put(t.getName(), tr);
                }
                if (t.isWaitingForRoute() && t.getSpeed() == 0.0) {
                    waited.computeIfAbsent(t.getName(), k -> new double[1])[0] += 1.0;
                    waitedAt.put(t.getName(), String.format(Locale.ROOT, "%s %.0f m", tr, t.getOffset()));
                }
            }
        });
        sim.runUntil(4 * 3600);
        System.out.println(log + " loop tracks " + seen + " waits " + waitedAt + " "
                + waited.entrySet().stream().map(e -> e.getKey() + "=" + e.getValue()[0]).collect(
                java.util.stream.Collectors.joining(", ")));
        assertEquals(6, log.size());
    }
}
