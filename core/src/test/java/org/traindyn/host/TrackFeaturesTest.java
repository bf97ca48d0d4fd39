package org.traindyn.host;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.FORCE_N;
import static org.traindyn.testing.Tolerances.LIMIT_MPS;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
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
import org.traindyn.physics.RocklCurveResistance;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

/** Tunnels, curve formulas and line speed limits registered with TrainDynamics, and the train's own maximum. */
class TrackFeaturesTest {

    private static final double G = 9.80665;

    /** A line of tracks laid end to end: entry (1000 m), feature (1000 m), exit (6000 m). */
    private static final class Line {
        final Simulation sim = new Simulation(1);
        final RailwayNetwork net = new RailwayNetwork();
        final RailwayTrack entry = net.addTrack("entry", ShapePolyLine.of(0, 0, 1000, 0));
        final RailwayTrack feature;
        final RailwayTrack exit = net.addTrack("exit", ShapePolyLine.of(2000, 0, 8000, 0));
        final RailModel model;
        final DynTrain train;
        /** {time, head route distance, speed, curve N, tunnel N}, every 0.5 s. */
        final List<double[]> samples = new ArrayList<>();

        Line(Speed featureLimit) {
            feature = featureLimit == null ? net.addTrack("feature", ShapePolyLine.of(1000, 0, 2000, 0))
                    : net.addTrack("feature", ShapePolyLine.of(1000, 0, 2000, 0), featureLimit);
            net.addSwitch("a", entry.end(), feature.start());
            net.addSwitch("b", feature.end(), exit.start());
            model = RailModel.create(sim, net);
            train = new DynTrain(model, "t", TestTrains.osrdStandard());
        }

        /** Registers features, enters the train with its head at 500 m, moves it to the exit's end. */
        void run(Consumer<TrainDynamics> features, double requiredMps) {
            sim.runAsCurrent(() -> {
                TrainDynamics td = TrainDynamics.getInstance();
                features.accept(td);
                train.enter(TrackPosition.of(entry, 500, Direction.FORWARD), 0.0);
                td.addTrain(train);
                train.startMove(train.routeTo(exit, Double.NaN), requiredMps, true, () -> { });
                train.accelerate(requiredMps);
            });
            sim.scheduleCyclic(0.0, 0.5, () -> sim.runAsCurrent(() -> {
                TrainDynamics.getInstance().calculateSpeeds(sim.time());
                if (train.isOnNetwork() && train.getForces() != null) {
                    samples.add(new double[] {sim.time(), train.getRouteDistance(), train.getSpeed(),
                        train.getForces().curveResistanceN(), train.getForces().tunnelResistanceN()});
                }
            }));
            sim.runUntil(600.0);
        }
    }

    @Test
    void aTunnelAddsTwoNewtonsPerKilonewtonSingleTrackAndOneDoubleTrack() {
        for (boolean single : new boolean[] {true, false}) {
            Line line = new Line(null);
            line.run(td -> td.addTunnel(line.feature.shape(), single), 20.0);
            double expected = (single ? 2.0 : 1.0) * 850_000 * G / 1000;
            int inside = 0;
            for (double[] s : line.samples) {
                boolean inTunnel = s[1] >= 1000 && s[1] < 2000;
                assertEquals(inTunnel ? expected : 0.0, s[4], FORCE_N, "tunnel force at " + s[1] + " m");
                inside += inTunnel ? 1 : 0;
            }
            assertTrue(inside > 10, "samples in the tunnel: " + inside);
        }
    }

    @Test
    void aCurveFormulaSetBeforeOrAfterRegisteringTheCurveIsTheOneFelt() {
        // Röckl: 650/(R − 55) at R = 400 m is 1.884058 N/kN; the formula 400/(R − 20) gives 1.052632 N/kN.
        double rockl = 650.0 / (400 - 55) * 850_000 * G / 1000;
        double other = 400.0 / (400 - 20) * 850_000 * G / 1000;
        Line before = new Line(null);
        before.run(td -> td.addArc(before.feature.shape(), 400), 20.0);
        Line after = new Line(null);
        after.run(td -> {
            td.addArc(after.feature.shape(), 400);
            td.setCurveFormula(RocklCurveResistance.of(400, 20));
        }, 20.0);
        for (Line l : List.of(before, after)) {
            double expected = l == before ? rockl : other;
            boolean seen = false;
            for (double[] s : l.samples) {
                boolean onCurve = s[1] >= 1000 && s[1] < 2000;
                assertEquals(onCurve ? expected : 0.0, s[3], FORCE_N, "curve force at " + s[1] + " m");
                seen |= onCurve;
            }
            assertTrue(seen);
        }
    }

    /** Checks a run under a 60 km/h limit on the feature track, from its start until the rear has left it. */
    private static void obeysTheLimit(Line line) {
        double limit = 60 / 3.6;
        double length = 400.0;
        double fastestAfter = 0.0;
        boolean reachedLimit = false;
        for (double[] s : line.samples) {
            double head = s[1];
            if (head >= 1000 && head - length < 2000) {
                assertTrue(s[2] <= limit + SPEED_ROUNDING_MPS, s[2] + " m/s at " + head + " m, over the 60 km/h limit");
                reachedLimit |= s[2] > limit - LIMIT_MPS;
            }
            if (head - length >= 2000) {
                fastestAfter = Math.max(fastestAfter, s[2]);
            }
        }
        assertTrue(reachedLimit, "ran at the limit on the restriction");
        assertTrue(fastestAfter > limit + 5, "sped up again once the rear had left the restriction: " + fastestAfter);
    }

    @Test
    void aRegisteredLimitIsObeyedFromItsStartUntilTheRearHasLeftIt() {
        Line line = new Line(null);
        line.run(td -> td.addSpeedLimit(line.feature.shape(), 60), 40.0);
        obeysTheLimit(line);
    }

    @Test
    void aLimitCarriedByTheTrackIsObeyedTheSameWay() {
        Line line = new Line(Speed.ofKmh(60));
        line.run(td -> { }, 40.0);
        obeysTheLimit(line);
    }

    @Test
    void aTrainNeverRunsAboveItsOwnMaximumWhateverItIsAskedFor() {
        Line line = new Line(null);
        line.run(td -> { }, 1e6);
        double max = TestTrains.osrdStandard().maxSpeedMps();
        double fastest = 0.0;
        for (double[] s : line.samples) {
            assertTrue(s[2] <= max + SPEED_ROUNDING_MPS, s[2] + " m/s above the train's " + max);
            fastest = Math.max(fastest, s[2]);
        }
        assertTrue(fastest > 40.0, "it accelerated: " + fastest);
    }

    @Test
    void aMoveWithoutACruiseSpeedRunsAtTheTrainsMaximumAndNeverInheritsAnotherMovesSpeed() {
        Line line = new Line(null);
        RailModel model = line.model;
        double[] cruise = new double[2];
        TrainSource<DynTrain> source = new TrainSource<>(model, "source",
                () -> new DynTrain(model, "fast", TestTrains.osrdStandard()))
                .entry(line.entry, 500, Direction.FORWARD).arrivalTimes(0.0)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t));
        source.connect(new TrainMoveTo<DynTrain>(model, "slow").target(line.feature).cruiseSpeedMps(10)
                        .onArrival(t -> cruise[0] = t.getMoveCruiseSpeedMps()))
                .connect(new TrainMoveTo<DynTrain>(model, "on").target(line.exit)
                        .onArrival(t -> cruise[1] = t.getMoveCruiseSpeedMps()))
                .connect(new org.traindyn.blocks.TrainDispose<DynTrain>(model, "out")
                        .onEnter(t -> TrainDynamics.getInstance().removeTrain(t)));
        line.sim.scheduleCyclic(0.0, 1.0, () -> TrainDynamics.getInstance().calculateSpeeds(line.sim.time()));
        line.sim.runUntil(900.0);
        assertEquals(10.0, cruise[0], 0.0, "the first move's own cruise speed");
        assertEquals(TestTrains.osrdStandard().maxSpeedMps(), cruise[1], 0.0, "the second move: the train's maximum");
    }

    @Test
    void aSpeedLimitMustBePositiveAndAFeatureMustBeOnATrack() {
        TrainDynamics td = new TrainDynamics();
        ShapePolyLine shape = ShapePolyLine.of(0, 0, 100, 0);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> td.addSpeedLimit(shape, 0));
        assertTrue(e.getMessage().contains("speed limit"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> td.addArc((Object) "track 7", 500));
        assertTrue(e.getMessage().contains("'track 7'"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class,
                () -> new RailwayTrack("t", shape, Speed.ZERO));
        assertTrue(e.getMessage().contains("speed limit"), e.getMessage());
    }
}
