package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.io.TrainCatalogue;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;

/**
 * The single line of a new user: one passing loop (two tracks between two turnouts), no signals, no routes given,
 * an RB425 electric multiple unit from each end every 10 minutes, three each way, each told to go to the far end.
 * With route reservation alone both directions took the loop's shorter track and the run ended at 211 s in a
 * reported deadlock; dispatched, each direction is given the loop track free in its direction.
 */
class SingleLineCrossingTest {

    /** What a run did: who left when, which loop track each train took, who waited where, the deadlock if any. */
    static final class Run {
        final List<String> left = new ArrayList<>();
        final Map<String, String> loopTrack = new TreeMap<>();
        final Map<String, Double> waitedS = new TreeMap<>();
        final Map<String, String> waitedAt = new TreeMap<>();
        String deadlock;
    }

    static Run run(DispatchingRules rules) {
        return run(rules, false);
    }

    /** @param atEvents true to supervise at events ({@link RailModel#superviseAtEvents()}) */
    static Run run(DispatchingRules rules, boolean atEvents) {
        Run run = new Run();
        Simulation sim = new Simulation(1);
        OneLoopLine line = new OneLoopLine(500, 4000);
        RailwayNetwork net = line.net;
        RailModel model = RailModel.create(sim, net);
        model.dispatcher().setRules(rules);
        if (atEvents) {
            model.superviseAtEvents();
        }
        model.onDeadlock(d -> {
            run.deadlock = new DeadlockException(d).getMessage();
            sim.stop();
        });
        TrainCharacteristics emu = TrainCatalogue.find("RB425").orElseThrow();
        TrainDispose<DynTrain> out = new TrainDispose<DynTrain>(model, "out").onEnter(t -> {
            TrainDynamics.getInstance().removeTrain(t);
            run.left.add(String.format(Locale.ROOT, "%s left at %.1f s", t.getName(), sim.time()));
        });
        int[] n = {0, 0};
        new TrainSource<DynTrain>(model, "from W", () -> new DynTrain(model, "eb" + n[0]++, emu))
                .entry(line.westIn, 400, Direction.FORWARD).interarrival(600).maxArrivals(3)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t))
                .connect(new TrainMoveTo<DynTrain>(model, "to E").target(line.eastOut)).connect(out);
        new TrainSource<DynTrain>(model, "from E", () -> new DynTrain(model, "wb" + n[1]++, emu))
                .entry(line.eastIn, 100, Direction.BACKWARD).interarrival(600).maxArrivals(3)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t))
                .connect(new TrainMoveTo<DynTrain>(model, "to W").target(line.westOut)).connect(out);
        sim.scheduleCyclic(0.0, 1.0, () -> {
            TrainDynamics.getInstance().calculateSpeeds(sim.time());
            for (Train t : model.trains()) {
                String tr = t.getTrack().id();
                if (tr.equals("LA") || tr.equals("LB")) {
                    run.loopTrack.put(t.getName(), tr);
                }
                if (t.isWaitingForRoute() && t.getSpeed() == 0.0) {
                    run.waitedS.merge(t.getName(), 1.0, Double::sum);
                    run.waitedAt.put(t.getName(), String.format(Locale.ROOT, "%s %.0f m", tr, t.getOffset()));
                }
            }
        });
        sim.runUntil(4 * 3600);
        return run;
    }

    @Test
    void everyTrainLeavesEachDirectionOnItsOwnLoopTrack() {
        Run run = run(DispatchingRules.firstComeFirstServed());
        System.out.println("single line, dispatched: " + run.left + " loop tracks " + run.loopTrack + " waits "
                + run.waitedAt + " " + run.waitedS);
        assertNull(run.deadlock);
        assertEquals(6, run.left.size(), run.left.toString());
        // The trains of a direction all take one loop track, the other direction the other: they cross at the loop.
        for (int i = 0; i < 3; i++) {
            assertEquals(run.loopTrack.get("eb0"), run.loopTrack.get("eb" + i), run.loopTrack.toString());
            assertEquals(run.loopTrack.get("wb0"), run.loopTrack.get("wb" + i), run.loopTrack.toString());
        }
        assertNotEquals(run.loopTrack.get("eb0"), run.loopTrack.get("wb0"), run.loopTrack.toString());
    }

    @Test
    void withRouteReservationAloneBothDirectionsTakeTheShorterLoopTrackAndTheDeadlockIsReported() {
        Run run = run(DispatchingRules.reservationOnly());
        System.out.println("single line, reservation only: " + run.deadlock);
        assertTrue(run.deadlock != null && run.deadlock.contains("train 'eb0'") && run.deadlock.contains("train 'wb0'"),
                String.valueOf(run.deadlock));
        assertTrue(run.left.isEmpty(), run.left.toString());
    }
}
