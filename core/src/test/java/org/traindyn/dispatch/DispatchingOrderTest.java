package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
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
import org.traindyn.network.RailwayTrack;

/**
 * The order in which dispatching gives a single line to two trains that want it from opposite ends: first come,
 * first served, or by priority within the hold time. A single line of 4 km between a loop (east) and a 6 km approach
 * track (west); a regional train (priority 0) runs west through the loop, an intercity (priority 1) comes from the
 * west, entering the far end of the approach track at 30 m/s at 30 s (the regional enters at 60 s): it is several
 * kilometres from the line when the regional, nearer, asks for it. No signals, no routes given.
 */
class DispatchingOrderTest {

    static final double INTERCITY_ENTRY_S = 30.0;

    /** Who entered the single line when, who waited where, and the deadlock if any. */
    static final class Run {
        final List<String> ontoLine = new ArrayList<>();
        final Map<String, Double> enteredLineS = new TreeMap<>();
        final Map<String, Double> waitedS = new TreeMap<>();
        final Map<String, String> waitedOn = new TreeMap<>();
        final List<String> left = new ArrayList<>();
        String deadlock;
    }

    static Run run(DispatchingRules rules) {
        Run run = new Run();
        Simulation sim = new Simulation(1);
        OneLoopLine net = new OneLoopLine(6000, 1000);
        RailwayTrack line = net.l1;
        RailModel model = RailModel.create(sim, net.net);
        model.dispatcher().setRules(rules);
        model.onDeadlock(d -> {
            run.deadlock = new DeadlockException(d).getMessage();
            sim.stop();
        });
        TrainCharacteristics emu = TrainCatalogue.find("RB425").orElseThrow();
        TrainDispose<DynTrain> out = new TrainDispose<DynTrain>(model, "out").onEnter(t -> {
            TrainDynamics.getInstance().removeTrain(t);
            run.left.add(t.getName());
        });
        new TrainSource<DynTrain>(model, "west", () -> new DynTrain(model, "intercity", emu))
                .entry(net.westIn, 100, Direction.FORWARD).arrivalTimes(INTERCITY_ENTRY_S).initialSpeedMps(30.0)
                .onExit(t -> {
                    TrainDynamics.getInstance().addTrain(t);
                    model.dispatcher().setPriority(t, 1, Double.NaN);
                })
                .connect(new TrainMoveTo<DynTrain>(model, "to E").target(net.eastOut)).connect(out);
        new TrainSource<DynTrain>(model, "east", () -> new DynTrain(model, "regional", emu))
                .entry(net.eastIn, 100, Direction.BACKWARD).arrivalTimes(60.0)
                .onExit(t -> {
                    TrainDynamics.getInstance().addTrain(t);
                    model.dispatcher().setPriority(t, 0, Double.NaN);
                })
                .connect(new TrainMoveTo<DynTrain>(model, "to W").target(net.westOut)).connect(out);
        sim.scheduleCyclic(0.0, 1.0, () -> {
            TrainDynamics.getInstance().calculateSpeeds(sim.time());
            for (Train t : model.trains()) {
                // On the line: the head more than a metre into it (a train waiting at its end stands on the boundary).
                boolean inside = t.getTrack() == line && t.getOffset() > 1.0 && t.getOffset() < line.length() - 1.0;
                if (inside && !run.enteredLineS.containsKey(t.getName())) {
                    run.enteredLineS.put(t.getName(), sim.time());
                    run.ontoLine.add(t.getName());
                }
                if (t.isWaitingForRoute() && t.getSpeed() == 0.0) {
                    run.waitedS.merge(t.getName(), 1.0, Double::sum);
                    run.waitedOn.put(t.getName(), String.format(Locale.ROOT, "%s %.0f m", t.getTrack().id(),
                            t.getOffset()));
                }
            }
        });
        sim.runUntil(3600.0);
        System.out.printf(Locale.ROOT, "dispatching order, %s: onto the line %s at %s; waited %s on %s; left %s%n",
                rules, run.ontoLine, run.enteredLineS, run.waitedS, run.waitedOn, run.left);
        return run;
    }

    @Test
    void firstComeFirstServedGivesTheLineToTheTrainThatAsksFirst() {
        Run run = run(DispatchingRules.firstComeFirstServed());
        assertNull(run.deadlock);
        assertEquals(List.of("regional", "intercity"), run.ontoLine);
        assertEquals(2, run.left.size(), run.left.toString());
        assertEquals(List.of("regional", "intercity"), run.left);
        // The intercity reaches the line while the regional is on it: it waits at the line's west end.
        assertEquals("L1 0 m", run.waitedOn.get("intercity"), run.waitedOn.toString());
        assertTrue(!run.waitedOn.containsKey("regional"), run.waitedOn.toString());
    }

    @Test
    void byPriorityTheRegionalWaitsInTheLoopForTheIntercityWithinTheHoldTime() {
        Run run = run(DispatchingRules.priorities());
        assertNull(run.deadlock);
        assertEquals(List.of("intercity", "regional"), run.ontoLine);
        assertEquals(2, run.left.size(), run.left.toString());
        assertEquals(List.of("intercity", "regional"), run.left);
        // The regional stands in the loop, its head at the loop's west turnout (the line's east end), until the
        // intercity has come off the line; the intercity never waits.
        assertEquals("L1 4000 m", run.waitedOn.get("regional"), run.waitedOn.toString());
        assertEquals(105.0, run.waitedS.get("regional"), 1.0, run.waitedS.toString());
        assertTrue(!run.waitedOn.containsKey("intercity"), run.waitedOn.toString());
    }

    @Test
    void byPriorityWithAShortHoldTheRegionalDoesNotWaitForAnIntercityThatComesLater() {
        // When the regional asks for the line the intercity is more than 30 s from it: with a hold of 30 s it is not
        // waited for.
        Run run = run(DispatchingRules.priorities().withHoldS(30.0));
        assertNull(run.deadlock);
        assertEquals(List.of("regional", "intercity"), run.ontoLine);
        assertEquals(List.of("regional", "intercity"), run.left);
    }

    @Test
    void theRulesAreNamedAsOnTheCommandLineAndRefuseABadHoldTime() {
        for (String name : new String[] {"first-come-first-served", "priorities", "reservation-only"}) {
            assertEquals(name, DispatchingRules.named(name).name());
        }
        assertEquals(DispatchingRules.priorities(), DispatchingRules.named("priorities"));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> DispatchingRules.named("fifo"));
        assertEquals("dispatching must be first-come-first-served, priorities or reservation-only, was 'fifo'",
                e.getMessage());
        for (double bad : new double[] {-1.0, Double.NaN, Double.POSITIVE_INFINITY}) {
            assertThrows(IllegalArgumentException.class, () -> DispatchingRules.priorities().withHoldS(bad));
        }
        assertEquals(300.0, DispatchingRules.priorities().holdS());
    }
}
