package org.traindyn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.DrivingMode;
import org.traindyn.testing.TestTrains;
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
            this(150.0, 1.0);
        }

        TwoTrains(double gapS, double periodS) {
            RailwayNetwork net = new RailwayNetwork();
            RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, LINE_M, 0), Speed.ofKmh(160));
            RailModel model = RailModel.create(sim, net);
            TrainSource<DynTrain> source = new TrainSource<>(model, "source",
                    () -> new DynTrain(model, "t" + trains.size(), TestTrains.osrdStandard()))
                    .entry(line, 400.0, Direction.FORWARD).arrivalTimes(0.0, gapS)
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
            sim.scheduleCyclic(0.0, periodS, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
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
            assertEquals(REQUIRED_MPS, t.getSpeed(), SPEED_ROUNDING_MPS, t + " holds the required speed");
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

    /**
     * A follower closing up on a leader that holds 30 m/s ends up holding 30 m/s itself, its braking distance
     * (30² / (2 · 0.5) = 900 m) and the run to the next calculation (30 m at a period of 1 s, at most 1 s's run
     * with longer periods) short of its stop point behind the leader, never braking, and left alone while the rear
     * ahead runs on as it does.
     */
    @ParameterizedTest
    @ValueSource(doubles = {1.0, 5.0})
    void aFollowerBehindALeaderAtConstantSpeedHoldsItsSpeedAtItsBrakingDistanceAndOneRun(double periodS) {
        TwoTrains run = new TwoTrains(40.0, periodS);
        run.plansUntil(600.0);
        DynTrain follower = run.trains.get(1);
        long before = run.plansUntil(600.0);
        double minSpeed = Double.POSITIVE_INFINITY;
        double maxSpeed = 0.0;
        for (double t = 600.0 + periodS; t <= 900.0; t += periodS) {
            run.plansUntil(t);
            assertTrue(follower.stopDistanceM() < follower.stopTargetDistanceM() - 1.0, "it follows");
            assertTrue(follower.getMode() != DrivingMode.BRAKING, "it never brakes, at " + t + " s");
            minSpeed = Math.min(minSpeed, follower.getSpeed());
            maxSpeed = Math.max(maxSpeed, follower.getSpeed());
        }
        long plans = run.plansUntil(900.0) - before;
        double braking = REQUIRED_MPS * REQUIRED_MPS / (2.0 * 0.5);
        System.out.printf(java.util.Locale.ROOT, "period %.0f s: follower %.6f-%.6f m/s, %.3f m to its stop point,"
                + " %d plans%n", periodS, minSpeed, maxSpeed, follower.stopDistanceM(), plans);
        // It holds where it is within a ten-thousandth of its speed of the curve of its lead (Driver.LEAD_CURVE_BAND):
        // at most 3 mm/s slower than the leader, and 3 mm/s · (v / b + 1 s) = 0.18 m further back.
        assertEquals(REQUIRED_MPS, minSpeed, 1e-4 * REQUIRED_MPS, "the leader's speed");
        assertTrue(maxSpeed <= REQUIRED_MPS + SPEED_ROUNDING_MPS, "never above its required speed");
        double lead = Math.min(periodS, 1.0);
        assertEquals(braking + REQUIRED_MPS * lead + 0.09, follower.stopDistanceM(), 0.09);
        // Both trains: at a period of 1 s the follower's hold on the curve of its lead is kept from period to period
        // while the rear ahead runs on as it does (13 plans in 300 s; 311 when it was planned every period); at
        // 5 s it is planned again within the period at its braking point about once a second (the lead is at most
        // 1 s): 360.
        assertTrue(plans <= (periodS <= 1.0 ? 20 : 1.25 * 300.0), "plans of both trains over 300 s: " + plans);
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

    /**
     * Planned in closed form and calculated every second, a train that stands at a signal waiting for the block
     * beyond is left alone until its authority grows (it was planned again every second, to stand on), and then
     * leaves at once.
     */
    @Test
    void aTrainStandingAtASignalIsNotPlannedAgainEveryPeriod() {
        Simulation sim = new Simulation(1);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, LINE_M, 0), Speed.ofKmh(160));
        for (int k = 1; k < 13; k++) {
            net.addSignal("S" + k, line, 3000.0 * k, Direction.FORWARD);
        }
        RailModel model = RailModel.create(sim, net);
        sim.runAsCurrent(() -> TrainDynamics.getInstance().setClosedForm(true));
        List<DynTrain> trains = new ArrayList<>();
        TrainSource<DynTrain> source = new TrainSource<>(model, "source",
                () -> new DynTrain(model, "t" + trains.size(), TestTrains.osrdStandard()))
                .entry(line, 3400.0, Direction.FORWARD).arrivalTimes(0.0, 10.0)
                .onExit(t -> {
                    trains.add(t);
                    TrainDynamics.getInstance().addTrain(t);
                });
        source.connect(new TrainMoveTo<DynTrain>(model, "run").target(line).cruiseSpeedMps(REQUIRED_MPS)
                        .finish(TrainMoveTo.Finish.DO_NOT_STOP))
                .connect(new TrainDispose<DynTrain>(model, "end").onEnter(t -> TrainDynamics.getInstance()
                        .removeTrain(t)));
        sim.scheduleCyclic(0.0, 1.0, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        TrainDynamics td = sim.attachment(TrainDynamics.class, TrainDynamics::new);
        double[] standing = {Double.NaN, Double.NaN};
        long[] plans = {0};
        sim.scheduleCyclic(0.5, 1.0, () -> {
            if (trains.size() == 2 && trains.get(1).getSpeed() == 0.0 && Double.isNaN(standing[1])) {
                if (Double.isNaN(standing[0])) {
                    standing[0] = sim.time();
                    plans[0] = td.plans();
                }
            } else if (!Double.isNaN(standing[0]) && Double.isNaN(standing[1])) {
                standing[1] = sim.time();
                plans[0] = td.plans() - plans[0];
            }
        });
        sim.runUntil(400.0);
        DynTrain follower = trains.get(1);
        assertTrue(standing[1] - standing[0] > 60.0, "it waits at the signal: " + standing[0] + "-" + standing[1] + " s");
        // Planned once to stand, once as the rear ahead clears the signal (its stop point is then the margin behind
        // that rear, planned a period at a time as a follower on moving block is), once to leave (before: once a
        // second, 92 plans over the 91 s).
        assertTrue(plans[0] <= 3, "plans while it stood: " + plans[0]);
        assertEquals(REQUIRED_MPS, follower.getSpeed(), SPEED_ROUNDING_MPS, "and it has left");
    }
}
