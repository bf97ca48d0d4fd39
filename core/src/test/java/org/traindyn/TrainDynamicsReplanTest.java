package org.traindyn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.DrivingMode;
import org.traindyn.runtime.TestTrains;
import org.traindyn.units.Speed;

/**
 * Re-plans that would change nothing are not made. On moving block a train's movement authority grows at every
 * supervision (the train ahead has run on, or the horizon of a free train has), and each growth asks for a re-plan:
 * a train holding its speed on a cruise that nothing can end before the next calculation is left alone (a stop
 * point further away only lengthens the cruise), and a re-plan at the instant of a calculation that has already
 * planned the train from the same place, speed and stop point is not made again. Counted with
 * {@link TrainDynamics#plans()}.
 */
class TrainDynamicsReplanTest {

    private static final double LINE_M = 40_000.0;
    private static final double REQUIRED_MPS = 30.0;

    /** Two trains entering at 0 s and 150 s, 30 m/s required, a calculation and a supervision every second. */
    private static final class TwoTrains {
        final Simulation sim = new Simulation(1);
        final List<DynTrain> trains = new ArrayList<>();
        final List<Double> exits = new ArrayList<>();

        TwoTrains() {
            RailwayNetwork net = new RailwayNetwork();
            RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, LINE_M, 0), Speed.ofKmh(160));
            RailModel model = RailModel.create(sim, net);
            TrainSource<DynTrain> source = new TrainSource<>(model, "source",
                    () -> new DynTrain(model, "t" + trains.size(), TestTrains.osrdStandard()))
                    .entry(line, 400.0, Direction.FORWARD).arrivalTimes(0.0, 150.0)
                    .onExit(t -> {
                        trains.add(t);
                        TrainDynamics.getInstance().addTrain(t);
                    });
            source.connect(new TrainMoveTo<DynTrain>(model, "run").target(line).cruiseSpeedMps(REQUIRED_MPS)
                            .finish(TrainMoveTo.Finish.DO_NOT_STOP))
                    .connect(new TrainDispose<DynTrain>(model, "end").onEnter(t -> {
                        TrainDynamics.getInstance().removeTrain(t);
                        exits.add(sim.time());
                    }));
            sim.scheduleCyclic(0.0, 1.0, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        }

        long plansUntil(double timeS) {
            sim.runUntil(timeS);
            return sim.attachment(TrainDynamics.class, TrainDynamics::new).plans();
        }
    }

    @Test
    void trainsHoldingTheirSpeedOnMovingBlockAreNotPlannedAtEachGrowthOfTheirAuthority() {
        TwoTrains run = new TwoTrains();
        long before = run.plansUntil(400.0);
        for (DynTrain t : run.trains) {
            assertEquals(REQUIRED_MPS, t.getSpeed(), 1e-9, t + " holds the required speed");
            assertEquals(DrivingMode.CRUISING, t.getMode());
        }
        double[] authority = {run.trains.get(0).getAuthorityDistanceM(), run.trains.get(1).getAuthorityDistanceM()};
        long during = run.plansUntil(1000.0) - before;
        for (int i = 0; i < 2; i++) {
            assertEquals(authority[i] + 600 * REQUIRED_MPS, run.trains.get(i).getAuthorityDistanceM(), 1.0,
                    "the authority of " + run.trains.get(i) + " grew with it, at every supervision");
        }
        // 1,200 train-steps; each train is planned again only where its cruise could end (the braking point for the
        // end of the authority it had at the last plan): 43 plans here, about every 28 s per train. Before: 1,200,
        // once a second each at the growth.
        assertTrue(during <= 50, "plans over 600 s of two trains holding: " + during);
        run.plansUntil(3600.0);
        assertEquals(2, run.exits.size(), "both ran through");
    }

    @Test
    void aTrainPlannedAtAnInstantIsNotPlannedAgainThereFromTheSameStopPoint() {
        TwoTrains run = new TwoTrains();
        long before = run.plansUntil(160.0);
        DynTrain follower = run.trains.get(1);
        assertEquals(DrivingMode.ACCELERATING, follower.getMode());
        long during = run.plansUntil(190.0) - before;
        assertEquals(DrivingMode.ACCELERATING, follower.getMode(), "it still accelerates at 190 s");
        assertTrue(follower.getSpeed() < REQUIRED_MPS);
        // The follower accelerates under full power through every period (one plan each); the leader holds. Before:
        // 90, the calculation's and one more after the supervision's growth for the follower, one for the leader.
        assertTrue(during >= 30 && during <= 33, "plans over 30 s of one train accelerating: " + during);
    }
}
