package org.traindyn.blocks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;
import static org.traindyn.testing.Tolerances.STOP_M;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainDynamics;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.NoRouteException;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.DrivingMode;
import org.traindyn.testing.TestTrains;

class BlocksTest {

    private Simulation sim;
    private RailModel model;
    private RailwayTrack in;
    private RailwayTrack line;
    private RailwayTrack island;

    private void build() {
        sim = new Simulation(1);
        RailwayNetwork net = new RailwayNetwork();
        in = net.addTrack("in", ShapePolyLine.of(0, 0, 1000, 0));
        line = net.addTrack("line", ShapePolyLine.of(1000, 0, 6000, 0));
        island = net.addTrack("island", ShapePolyLine.of(0, 500, 1000, 500));
        net.addSwitch("s1", in.end(), line.start());
        model = RailModel.create(sim, net);
    }

    @Test
    void plainTrainsFlowThroughTheBlocksWithCallbacksInOrder() {
        build();
        List<String> log = new ArrayList<>();
        TrainSource<Train> source = new TrainSource<Train>(model, "src", () -> new Train(model, "p", 200))
                .entry(in, 300, Direction.FORWARD).arrivalTimes(0, 1000).onExit(t -> log.add(sim.time() + " exit source"));
        TrainMoveTo<Train> move = new TrainMoveTo<Train>(model, "move").target(line, 3000).cruiseSpeedMps(20)
                .onEnter(t -> log.add("enter move")).onArrival(t -> log.add("arrival " + t.getOffset()))
                .onExit(t -> log.add("exit move"));
        TrainDispose<Train> dispose = source.connect(move).connect(new TrainDelay<Train>(model, "dwell", 10))
                .connect(new TrainDispose<Train>(model, "out").onEnter(t -> log.add(sim.time() + " dispose")));
        sim.runUntil(2000);
        assertEquals(2, dispose.disposed());
        assertEquals(List.of("0.0 exit source", "enter move", "arrival 3000.0", "exit move"), log.subList(0, 4));
        assertEquals(0, model.occupancy().size());
        assertEquals(0, move.moving());
    }

    @Test
    void aSourceWaitsWhileItsEntryIsOccupied() {
        build();
        TrainSource<Train> source = new TrainSource<Train>(model, "src", () -> new Train(model, "p", 200))
                .entry(in, 300, Direction.FORWARD);
        List<Double> arrivals = new ArrayList<>();
        source.connect(new TrainMoveTo<Train>(model, "move").target(line, 5000).cruiseSpeedMps(10)
                .onArrival(t -> arrivals.add(sim.time()))).connect(new TrainDelay<Train>(model, "hold", 1e6));
        sim.runAsCurrent(() -> {
            source.inject();
            source.inject();
        });
        assertEquals(1, source.entered());
        assertEquals(1, source.waiting());
        sim.runUntil(2000);
        assertEquals(2, source.entered());
        assertEquals(0, source.waiting());
        assertEquals(1, arrivals.size(), "the second stands behind the first, short of its target");
        Train second = model.trains().get(1);
        assertEquals(5000 - 200 - RailModel.DEFAULT_SAFETY_MARGIN_M, second.getOffset(), STOP_M);
    }

    @Test
    void aGivenRouteAndRunningOnAtSpeedIntoTheDispose() {
        build();
        double[] exitSpeed = {Double.NaN};
        TrainSource<Train> source = new TrainSource<Train>(model, "src", () -> new Train(model, "p", 200))
                .entry(in, 300, Direction.FORWARD).arrivalTimes(0);
        TrainDispose<Train> dispose = source.connect(new TrainMoveTo<Train>(model, "run through")
                        .route(List.of(in, line)).finish(TrainMoveTo.Finish.DO_NOT_STOP).cruiseSpeedMps(25))
                .connect(new TrainDispose<Train>(model, "out").onEnter(t -> exitSpeed[0] = t.getSpeed()));
        sim.runUntil(1000);
        assertEquals(1, dispose.disposed());
        assertEquals(25.0, exitSpeed[0], EXACT);
    }

    @Test
    void aRouteThatDoesNotExistIsRefusedAndTheTrainStaysWhereItWas() {
        build();
        TrainSource<DynTrain> source = new TrainSource<DynTrain>(model, "src",
                () -> new DynTrain(model, "d", TestTrains.osrdStandard())).entry(in, 500, Direction.FORWARD)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t));
        TrainMoveTo<DynTrain> move = source.connect(new TrainMoveTo<DynTrain>(model, "to island").target(island));
        NoRouteException e = assertThrows(NoRouteException.class, () -> sim.runAsCurrent(source::inject));
        assertTrue(e.getMessage().contains("island"), e.getMessage());
        assertEquals(1, source.entered());
        assertEquals(0, move.moving());
        DynTrain t = (DynTrain) model.trains().get(0);
        assertTrue(t.isOnNetwork() && t.isDrivenByDynamics());
        assertEquals(500.0, t.getOffset());
        assertSame(in, t.getTrack());
    }

    @Test
    void aTrainLongerThanTheEntryTrackIsRefusedWithNothingCounted() {
        build();
        TrainSource<Train> source = new TrainSource<Train>(model, "src", () -> new Train(model, "long", 800))
                .entry(in, 500, Direction.FORWARD);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, source::inject);
        assertTrue(e.getMessage().contains("length 800") && e.getMessage().contains("in"), e.getMessage());
        assertEquals(0, source.arrivals());
        assertEquals(0, model.trains().size());
    }

    @Test
    void aTrainRemovedTwiceIsRefusedAndStaysOnTheNetwork() {
        build();
        TrainSource<DynTrain> source = new TrainSource<DynTrain>(model, "src",
                () -> new DynTrain(model, "twice", TestTrains.osrdStandard())).entry(in, 500, Direction.FORWARD)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t));
        TrainDispose<DynTrain> dispose = source.connect(new TrainDispose<DynTrain>(model, "out").onEnter(t -> {
            TrainDynamics.getInstance().removeTrain(t);
            TrainDynamics.getInstance().removeTrain(t);
        }));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> sim.runAsCurrent(source::inject));
        assertTrue(e.getMessage().contains("twice") && e.getMessage().contains("removed already"), e.getMessage());
        assertEquals(0, dispose.disposed());
        assertEquals(1, model.trains().size());
        assertTrue(model.trains().get(0).isOnNetwork());
    }

    @Test
    void aRequiredSpeedSetInOnEnterIsKeptAndStopInACallbackHalts() {
        build();
        double[] maxSpeed = {0.0};
        TrainSource<DynTrain> source = new TrainSource<DynTrain>(model, "src",
                () -> new DynTrain(model, "d", TestTrains.osrdStandard())).entry(in, 500, Direction.FORWARD)
                .arrivalTimes(0).onExit(t -> TrainDynamics.getInstance().addTrain(t));
        TrainMoveTo<DynTrain> move = source.connect(new TrainMoveTo<DynTrain>(model, "slow").target(line, 4000)
                .cruiseSpeedMps(30).onEnter(t -> t.accelerate(12.0)));
        move.connect(new TrainDelay<DynTrain>(model, "hold", 1e6));
        sim.scheduleCyclic(0, 1, () -> {
            TrainDynamics.getInstance().calculateSpeeds(sim.time());
            for (org.traindyn.Train t : model.trains()) {
                maxSpeed[0] = Math.max(maxSpeed[0], t.getSpeed());
            }
        });
        sim.runUntil(200);
        DynTrain t = (DynTrain) model.trains().get(0);
        assertEquals(12.0, sim.callAsCurrent(() -> TrainDynamics.getInstance().requiredSpeed(t)), 0.0);
        assertEquals(12.0, maxSpeed[0], SPEED_ROUNDING_MPS);
        sim.runAsCurrent(t::stop);
        sim.runUntil(300);
        assertEquals(0.0, t.getSpeed());
        assertEquals(org.traindyn.physics.DrivingMode.STOPPED, sim.callAsCurrent(t::getMode));
    }

    @Test
    void aWaitingTrainGoesOnWhenTheModelSaysContinue() {
        build();
        TrainSource<Train> source = new TrainSource<Train>(model, "src", () -> new Train(model, "w", 200))
                .entry(in, 300, Direction.FORWARD).arrivalTimes(0);
        TrainWait<Train> hold = source.connect(new TrainMoveTo<Train>(model, "platform").target(line, 2000))
                .connect(new TrainWait<Train>(model, "hold"));
        TrainDispose<Train> dispose = hold.connect(new TrainMoveTo<Train>(model, "on").target(line))
                .connect(new TrainDispose<Train>(model, "out"));
        sim.runUntil(1000);
        assertEquals(1, hold.waiting().size());
        Train t = hold.waiting().get(0);
        assertEquals(2000.0, t.getOffset(), POSITION_ROUNDING_M);
        assertThrows(IllegalArgumentException.class, () -> hold.continueTrain(new Train(model, "stranger", 10)));
        sim.schedule(0, () -> hold.continueTrain(t));
        sim.runUntil(2000);
        assertEquals(1, dispose.disposed());
    }
}
