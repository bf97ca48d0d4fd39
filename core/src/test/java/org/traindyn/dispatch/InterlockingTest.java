package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.STOP_M;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackPosition;
import org.traindyn.testing.RegressionSeeds;
import org.traindyn.testing.TestPassingLoopLine;
import org.traindyn.testing.TestTrains;

/** Trains on shared track are kept apart by route reservation, in both directions, with no logic in the model. */
class InterlockingTest {

    /** Two DynTrains on one 3 km track, 1000 m apart, facing each other, each moved towards the other's side. */
    private static DeadlockException headOn(double cruiseMps, double targetA, double targetB, boolean signals) {
        Simulation sim = new Simulation(1);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, 3000, 0));
        if (signals) {
            // Each direction's block ends at a signal with 200 m to spare before the other's.
            net.addSignal("east 1400", line, 1400, Direction.FORWARD);
            net.addSignal("west 1600", line, 1600, Direction.BACKWARD);
        }
        RailModel model = RailModel.create(sim, net);
        TrainCharacteristics tc = TestTrains.osrdStandard();
        DynTrain a = new DynTrain(model, "eastbound", tc);
        DynTrain b = new DynTrain(model, "westbound", tc);
        List<String> arrived = new ArrayList<>();
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            a.enter(TrackPosition.of(line, 1000, Direction.FORWARD), 0.0);
            b.enter(TrackPosition.of(line, 2000, Direction.BACKWARD), 0.0);
            td.addTrain(a);
            td.addTrain(b);
            a.startMove(a.routeTo(line, targetA), cruiseMps, true, () -> arrived.add("a"));
            a.accelerate(cruiseMps);
            b.startMove(b.routeTo(line, targetB), cruiseMps, true, () -> arrived.add("b"));
            b.accelerate(cruiseMps);
        });
        sim.scheduleCyclic(0.0, 1.0, () -> {
            TrainDynamics.getInstance().calculateSpeeds(sim.time());
            assertTrue(model.occupancy().collisions().isEmpty(), "overlap at " + sim.time());
        });
        try {
            sim.runUntil(1200.0);
        } catch (DeadlockException e) {
            assertTrue(a.getSpeed() == 0.0 && b.getSpeed() == 0.0, "found once both stand");
            assertTrue(b.getOffset() - a.getOffset() >= RailModel.DEFAULT_SAFETY_MARGIN_M - STOP_M,
                    "they stand apart: " + a.getOffset() + " and " + b.getOffset());
            System.out.printf("head-on at %.1f km/h, signals %s: %s; heads at %.3f and %.3f m%n", 3.6 * cruiseMps,
                    signals, e.getMessage(), a.getOffset(), b.getOffset());
            return e;
        }
        assertEquals(List.of("a", "b"), arrived.stream().sorted().collect(java.util.stream.Collectors.toList()));
        return null;
    }

    @ParameterizedTest
    @ValueSource(doubles = {10 / 3.6, 40 / 3.6, 100 / 3.6})
    void trainsThatCannotPassEachOtherStandApartAndAreReportedAsADeadlock(double cruiseMps) {
        for (boolean signals : new boolean[] {false, true}) {
            DeadlockException e = headOn(cruiseMps, 2600, 400, signals);
            assertTrue(e != null, "reported, not left standing silently (signals: " + signals + ")");
            String m = e.getMessage();
            assertTrue(m.contains("eastbound") && m.contains("westbound") && m.contains("line"), m);
            assertEquals(2, e.deadlock().trains().size());
        }
    }

    @Test
    void trainsWhoseMovesDoNotCrossBothArrive() {
        assertEquals(null, headOn(100 / 3.6, 1400, 1600, false));
        assertEquals(null, headOn(100 / 3.6, 1400, 1600, true));
    }

    /**
     * A 20 km single line with an 800 m passing loop in its middle and signals at the loop and at both
     * ends; trains of two types enter from both ends and each runs to the far end, the eastbound ones
     * through the loop's main track, the westbound ones through its siding.
     */
    static final class PassingLoop {
        final Simulation sim;
        final TestPassingLoopLine line = new TestPassingLoopLine();
        final RailwayNetwork net = line.net;
        final RailModel model;
        final List<Train> done = new ArrayList<>();
        final List<double[]> waits = new ArrayList<>();

        PassingLoop(long seed, int trainsEachWay, double interarrivalS) {
            sim = new Simulation(seed);
            Direction east = Direction.FORWARD;
            Direction west = Direction.BACKWARD;
            TestPassingLoopLine l = line;
            model = RailModel.create(sim, net);
            TrainCharacteristics[] types = {TestTrains.osrdStandard(), TestTrains.osrdStandardForceBraking()};
            int[] made = {0};
            TrainSource<DynTrain> fromWest = new TrainSource<>(model, "from west",
                    () -> new DynTrain(model, "east " + made[0]++, types[made[0] % 2]))
                    .entry(l.westIn, 900, east).interarrival(interarrivalS).maxArrivals(trainsEachWay)
                    .onExit(t -> TrainDynamics.getInstance().addTrain(t));
            TrainSource<DynTrain> fromEast = new TrainSource<>(model, "from east",
                    () -> new DynTrain(model, "west " + made[0]++, types[made[0] % 2]))
                    .entry(l.eastIn, 100, west).interarrival(interarrivalS).maxArrivals(trainsEachWay)
                    .onExit(t -> TrainDynamics.getInstance().addTrain(t));
            TrainDispose<DynTrain> out = new TrainDispose<DynTrain>(model, "out").onEnter(t -> {
                TrainDynamics.getInstance().removeTrain(t);
                done.add(t);
            });
            fromWest.connect(new TrainMoveTo<DynTrain>(model, "east").route(List.of(l.westIn, l.line1, l.main, l.line2, l.eastOut))
                    .finish(TrainMoveTo.Finish.DO_NOT_STOP)).connect(out);
            fromEast.connect(new TrainMoveTo<DynTrain>(model, "west").route(List.of(l.eastIn, l.line2, l.siding, l.line1, l.westOut))
                    .finish(TrainMoveTo.Finish.DO_NOT_STOP)).connect(out);
            sim.scheduleCyclic(0.0, 1.0, () -> {
                TrainDynamics.getInstance().calculateSpeeds(sim.time());
                assertTrue(model.occupancy().collisions().isEmpty(), "overlap at " + sim.time());
            });
        }
    }

    @Test
    void onASingleLineWithAPassingLoopEveryTrainCrossesAtTheLoopAndLeaves() {
        PassingLoop p = new PassingLoop(1, 3, 600);
        p.sim.runUntil(4 * 3600);
        assertEquals(6, p.done.size(), "every train left");
        assertTrue(p.model.trains().isEmpty());
    }

    @Test
    void aTrainNeverEntersTrackReservedForAnother() {
        Simulation sim = new Simulation(2);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, 3000, 0));
        RailModel model = RailModel.create(sim, net);
        // The first train's route ahead (its approach distance at 20 m/s, some 450 m) is reserved for it.
        Train first = new Train(model, "first", 200);
        first.enter(TrackPosition.of(line, 2500, Direction.BACKWARD), 0.0);
        first.startMove(first.routeTo(line, 500), 20, true, () -> { });
        Train second = new Train(model, "second", 200);
        IllegalStateException e = assertThrows(IllegalStateException.class,
                () -> second.enter(TrackPosition.of(line, 2300, Direction.FORWARD), 0.0));
        assertTrue(e.getMessage().contains("second") && e.getMessage().contains("first"), e.getMessage());
        assertTrue(!second.isOnNetwork());
    }

    @Test
    void aTrainTooLongForItsTargetTrackIsRefusedNamingBothLengths() {
        PassingLoop p = new PassingLoop(3, 0, 600);
        DynTrain t = new DynTrain(p.model, "long", TestTrains.osrdStandard());
        p.sim.runAsCurrent(() -> t.enter(TrackPosition.of(p.line.westIn, 900, Direction.FORWARD), 0.0));
        TrainMoveTo<DynTrain> toLoop = new TrainMoveTo<DynTrain>(p.model, "into the loop")
                .route(List.of(p.line.westIn, p.line.line1, p.line.main)).target(p.line.main, 300.0);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> toLoop.take(t));
        assertTrue(e.getMessage().contains("long") && e.getMessage().contains("400.0 m")
                && e.getMessage().contains("loop main") && e.getMessage().contains("300.0 m"), e.getMessage());
    }

    /**
     * Two trains standing 10 m before a turnout on its two branches, on moving block (no signals), both sent on over
     * it within a few seconds of each other, never overlap beyond it: the stretch each reserves from the turnout locks
     * the turnout. Found as an overlap by the case-study timetable (traindyn simulate with seed 18 on
     * examples/data/case-study.*.json: 'R2030' and 'IC2020' on 'A-B 1'), when such a lock was never checked.
     */
    @Test
    void twoTrainsMergingOverATurnoutNeverOverlap() {
        for (double gapS : new double[] {0.0, 1.0, 3.0}) {
            Simulation sim = new Simulation(1);
            RailwayNetwork net = new RailwayNetwork();
            RailwayTrack p1 = net.addTrack("p1", ShapePolyLine.of(0, 0, 500, 0));
            RailwayTrack p2 = net.addTrack("p2", ShapePolyLine.of(0, 20, 500, 0));
            RailwayTrack line = net.addTrack("line", ShapePolyLine.of(500, 0, 5000, 0));
            net.addTurnout("merge", line.start(), p1.end(), p2.end());
            RailModel model = RailModel.create(sim, net);
            List<String> seen = new ArrayList<>();
            model.occupancy().onCollision(c -> seen.add(c.toString()));
            DynTrain a = new DynTrain(model, "a", TestTrains.osrdStandard());
            DynTrain b = new DynTrain(model, "b", TestTrains.osrdStandard());
            sim.runAsCurrent(() -> {
                a.enter(TrackPosition.of(p1, 490, Direction.FORWARD), 0.0);
                b.enter(TrackPosition.of(p2, p2.length() - 10, Direction.FORWARD), 0.0);
                TrainDynamics.getInstance().addTrain(a);
                TrainDynamics.getInstance().addTrain(b);
            });
            sim.scheduleAt(0.0, () -> {
                a.startMove(a.routeTo(line, Double.NaN), 30, false, () -> { });
                a.accelerate(30);
            });
            sim.scheduleAt(gapS, () -> {
                b.startMove(b.routeTo(line, Double.NaN), 30, false, () -> { });
                b.accelerate(30);
            });
            sim.scheduleCyclic(0.0, 1.0, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
            sim.runUntil(120);
            assertTrue(seen.isEmpty(), "gap " + gapS + " s: " + (seen.isEmpty() ? "" : seen.get(0)));
        }
    }

    /**
     * Found by the random traffic's run of 10,000 networks (fixed in b36fa08): seed 4426, two westbound trains
     * leaving a loop by its two tracks, on moving block; one had reserved up to the loop's far switch and its next
     * stretch began at the switch, whose lock was then never checked: it ran into the other. A stretch that begins
     * at a switch locks that switch.
     */
    @Test
    void twoTrainsLeavingALoopByItsTwoTracksNeverOverlapAtItsFarSwitch(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomTrafficTest.assertKept(kept);
        }
    }

    /**
     * Found by the random traffic's longer run (fixed in ce7cf5b): seed 4841, a deadlock of two trains reported with
     * a different train first in two runs, the waits looked through in identity-hash order. Deadlocks are looked for
     * in the order the waits were met, so the same cycle is reported in every run.
     */
    @Test
    void aDeadlockIsReportedWithTheSameTrainFirstInEveryRun(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomTrafficTest.assertKept(kept);
        }
    }

    /**
     * Found by the extended random traffic's run of 10,000 networks (issue 26): extended seed 5525, two westbound
     * trains leaving a loop by its two tracks on moving block, with and without dispatching. The second's authority
     * was cut a micrometre beyond the loop's switch by the rear of the train ahead, so without the switch's lock; its
     * next stretch began beyond the switch, whose lock was then not checked, and it ran into the first, which had
     * taken the switch from the other track meanwhile. A stretch beginning within twice the rounding beyond a switch
     * locks the switch ({@code Interlocking.SWITCH_REACH_M}).
     */
    @Test
    void aStretchBeginningJustBeyondASwitchLocksTheSwitch(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomTrafficTest.assertKept(kept);
        }
    }
}
