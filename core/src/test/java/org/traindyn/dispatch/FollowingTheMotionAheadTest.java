package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDelay;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

/**
 * Followers on moving block planned against the motion of the train ahead
 * ({@link TrainDynamics#setFollowingHorizon}): planned again at once when the train ahead changes its motion, so they
 * stop behind a train that stops; and no train enters in front of one that could not stop short of it.
 */
class FollowingTheMotionAheadTest {

    private static final double LINE_M = 20_000.0;
    private static final double ENTRY_M = 400.0;
    private static final double STATION_M = 10_000.0;
    /** Where the split line's two tracks meet, m: 1 km short of the station. */
    private static final double JOINT_M = 9_000.0;

    /**
     * A 20 km line at 160 km/h, supervised at events, planned in closed form without a calculation, the followers
     * planned against the motion ahead over a horizon (NaN: a period at a time).
     */
    private static RailModel lineModel(Simulation sim, double followingHorizonS) {
        RailwayNetwork net = new RailwayNetwork();
        net.addTrack("line", ShapePolyLine.of(0, 0, LINE_M, 0), Speed.ofKmh(160));
        return model(sim, net, followingHorizonS);
    }

    /** The same line as two tracks, "line" up to {@link #JOINT_M} and "beyond" after it, joined end to start. */
    private static RailModel splitLineModel(Simulation sim, double followingHorizonS) {
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack a = net.addTrack("line", ShapePolyLine.of(0, 0, JOINT_M, 0), Speed.ofKmh(160));
        RailwayTrack b = net.addTrack("beyond", ShapePolyLine.of(JOINT_M, 0, LINE_M, 0), Speed.ofKmh(160));
        net.addJoint("joint", a.end(), b.start());
        return model(sim, net, followingHorizonS);
    }

    private static RailModel model(Simulation sim, RailwayNetwork net, double followingHorizonS) {
        RailModel model = RailModel.create(sim, net);
        model.superviseAtEvents();
        sim.runAsCurrent(() -> {
            TrainDynamics.getInstance().setClosedForm(true);
            TrainDynamics.getInstance().setFollowingHorizon(followingHorizonS);
        });
        return model;
    }

    /**
     * Keeps, every 50 ms, the least gap, m, between a follower's head and the rear of the train ahead, in
     * {@code least[0]}; and in {@code least[1]} the least of that gap less the safety margin and the follower's
     * braking distance at the brakes' 0.5 m/s² (what moving block guarantees: it could always stand behind).
     */
    private static void watchGaps(Simulation sim, List<DynTrain> onLine, double[] least) {
        sim.scheduleCyclic(0.0, 0.05, () -> {
            for (int i = 0; i + 1 < onLine.size(); i++) {
                DynTrain ahead = onLine.get(i);
                DynTrain behind = onLine.get(i + 1);
                if (ahead.isOnNetwork() && behind.isOnNetwork()) {
                    double gap = ahead.getOffset() - ahead.getLengthM() - behind.getOffset();
                    double v = behind.getSpeedMps();
                    least[0] = Math.min(least[0], gap);
                    least[1] = Math.min(least[1], gap - RailModel.DEFAULT_SAFETY_MARGIN_M - v * v / (2.0 * 0.5));
                }
            }
        });
    }

    /**
     * Three trains 60 s apart, each stopping 90 s at a station half way: every follower is planned against the motion
     * of the one ahead, which brakes for the station, stands and leaves again; each stands behind the one ahead, never
     * nearer than the safety margin, and all run through, planned less than half as often as a period at a time
     * (425 plans against 965; behind a train that slows a follower is planned against its rear as it is), and never
     * nearer than its braking distance behind the rear ahead (to 1e-6 m, sampled every 50 ms). Planned a
     * period at a time, a follower is planned again at each look even when its authority has not grown: behind a
     * train that stands, the plan of the last look would otherwise have run on at its end speed (20.75 m into it).
     */
    @Test
    void followersStopBehindATrainThatStopsAtAStationAndRunOnWhenItLeaves() {
        long[] plans = new long[2];
        double[] least = new double[2];
        double[] spare = new double[2];
        for (int k = 0; k < 2; k++) {
            boolean following = k == 1;
            Simulation sim = new Simulation(1);
            RailModel model = lineModel(sim, following ? 240.0 : Double.NaN);
            RailwayTrack line = model.network().track("line");
            List<DynTrain> onLine = new ArrayList<>();
            List<Double> exits = new ArrayList<>();
            TrainSource<DynTrain> source = new TrainSource<>(model, "source",
                    () -> new DynTrain(model, "t" + onLine.size(), TestTrains.osrdStandard()))
                    .entry(line, ENTRY_M, Direction.FORWARD).arrivalTimes(0.0, 60.0, 120.0)
                    .onExit(t -> {
                        onLine.add(t);
                        TrainDynamics.getInstance().addTrain(t);
                    });
            source.connect(new TrainMoveTo<DynTrain>(model, "to the station").target(line, STATION_M))
                    .connect(new TrainDelay<DynTrain>(model, "dwell", 90.0))
                    .connect(new TrainMoveTo<DynTrain>(model, "to the end").target(line)
                            .finish(TrainMoveTo.Finish.DO_NOT_STOP))
                    .connect(new TrainDispose<DynTrain>(model, "end").onEnter(t -> {
                        TrainDynamics.getInstance().removeTrain(t);
                        exits.add(sim.time());
                    }));
            double[] gap = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
            watchGaps(sim, onLine, gap);
            sim.runUntil(7200.0);
            assertEquals(3, exits.size(), "every train ran through");
            int slot = k;
            sim.runAsCurrent(() -> plans[slot] = TrainDynamics.getInstance().plans());
            least[k] = gap[0];
            spare[k] = gap[1];
        }
        System.out.printf(Locale.ROOT, "three trains stopping at a station: least gap behind the train ahead %.3f m"
                + " following its motion (%d plans), %.3f m a period at a time (%d plans); least room beyond braking"
                + " distance %.6f m and %.6f m%n", least[1], plans[1], least[0], plans[0], spare[1], spare[0]);
        assertTrue(least[1] >= RailModel.DEFAULT_SAFETY_MARGIN_M - 1e-6, "least gap " + least[1] + " m");
        assertTrue(least[0] >= RailModel.DEFAULT_SAFETY_MARGIN_M - 1e-6, "least gap " + least[0] + " m, a period at a"
                + " time");
        assertTrue(plans[1] < plans[0] / 2, plans[1] + " plans following the motion ahead, " + plans[0]);
        // Never nearer than its braking distance behind the rear ahead: it could always stand behind it.
        assertTrue(spare[1] >= -1e-6, "room beyond braking distance " + spare[1] + " m, following the motion ahead");
        assertTrue(spare[0] >= -1e-6, "room beyond braking distance " + spare[0] + " m, a period at a time");
    }

    /**
     * A second source enters a train half way along the line, onto track the train ahead has just left, in front of
     * a follower at 160 km/h 831 m short of it: on moving block the reservations of trains running the same way are
     * shared, so the entry itself refuses while a train behind could not stop short of the new train's rear. It
     * enters once the follower has passed, and nobody collides, whether the follower is planned against the motion
     * ahead or a period at a time (before, it ran 33 m into the new train either way).
     */
    @Test
    void aTrainEnteringBetweenTheFollowerAndTheTrainAheadWaitsUntilTheFollowerHasPassed() {
        entersBehindTheFollower(240.0, false);
        entersBehindTheFollower(Double.NaN, false);
    }

    /**
     * The same entry 1 km beyond the joint of two tracks, the follower still on the track before (1.6 km short of
     * the entry at 160 km/h when the new train asks): the tracks behind the entry are looked at as well, as far back as
     * a train could need to brake, and the new train enters once the follower has passed, in both modes.
     */
    @Test
    void aTrainEnteringBeyondAJointWaitsForAFollowerApproachingOnTheTrackBefore() {
        entersBehindTheFollower(240.0, true);
        entersBehindTheFollower(Double.NaN, true);
    }

    private static void entersBehindTheFollower(double followingHorizonS, boolean split) {
        Simulation sim = new Simulation(1);
        RailModel model = split ? splitLineModel(sim, followingHorizonS) : lineModel(sim, followingHorizonS);
        RailwayTrack line = model.network().track("line");
        RailwayTrack last = split ? model.network().track("beyond") : line;
        double lineStartM = split ? JOINT_M : 0.0;
        List<DynTrain> onLine = new ArrayList<>();
        double[] followerPassed = {Double.NaN};
        double[] entered = {Double.NaN};
        TrainSource<DynTrain> west = new TrainSource<>(model, "west",
                () -> new DynTrain(model, "w" + onLine.size(), TestTrains.osrdStandard()))
                .entry(line, ENTRY_M, Direction.FORWARD).arrivalTimes(0.0, 60.0)
                .onExit(t -> {
                    onLine.add(t);
                    TrainDynamics.getInstance().addTrain(t);
                });
        // Asks to enter at the station when the first train's rear has just cleared it, the follower still behind.
        TrainSource<DynTrain> middle = new TrainSource<>(model, "middle",
                () -> new DynTrain(model, "m", TestTrains.osrdStandard()))
                .entry(last, STATION_M - lineStartM, Direction.FORWARD).arrivalTimes(300.0)
                .onExit(t -> {
                    entered[0] = sim.time();
                    TrainDynamics.getInstance().addTrain(t);
                });
        List<Double> exits = new ArrayList<>();
        TrainDispose<DynTrain> end = new TrainDispose<DynTrain>(model, "end").onEnter(t -> {
            TrainDynamics.getInstance().removeTrain(t);
            exits.add(sim.time());
        });
        west.connect(new TrainMoveTo<DynTrain>(model, "west run").target(last).finish(TrainMoveTo.Finish.DO_NOT_STOP))
                .connect(end);
        middle.connect(new TrainMoveTo<DynTrain>(model, "middle run").target(last)
                .finish(TrainMoveTo.Finish.DO_NOT_STOP)).connect(end);
        sim.scheduleCyclic(0.0, 0.05, () -> {
            if (onLine.size() == 2 && Double.isNaN(followerPassed[0]) && onLine.get(1).isOnNetwork()
                    && onLine.get(1).getTrack() == last
                    && lineStartM + onLine.get(1).getOffset() - onLine.get(1).getLengthM() > STATION_M) {
                followerPassed[0] = sim.time();
            }
        });
        sim.runUntil(7200.0);
        assertEquals(3, exits.size(), "every train ran through");
        System.out.printf(Locale.ROOT, "a train asking to enter at %.0f s between a follower and the train ahead"
                + " entered at %.3f s; the follower's rear passed the entry at %.3f s (%s%s)%n", 300.0, entered[0],
                followerPassed[0], Double.isNaN(followingHorizonS) ? "a period at a time" : "following the motion"
                        + " ahead", split ? ", the follower on the track before" : "");
        assertTrue(entered[0] >= followerPassed[0] - 0.05, "entered at " + entered[0] + " s, the follower's rear"
                + " passed at " + followerPassed[0] + " s");
    }
}
