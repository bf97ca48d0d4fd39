package org.traindyn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;
import static org.traindyn.testing.Tolerances.STOP_M;
import static org.traindyn.testing.Tolerances.TIME_ROUNDING_S;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackPosition;
import org.traindyn.network.TrackRoute;

class TrainTest {

    static RailwayNetwork straightNetwork(double lengthM) {
        RailwayNetwork net = new RailwayNetwork();
        net.addTrack("line", ShapePolyLine.of(0, 0, lengthM, 0));
        return net;
    }

    @Test
    void movesAsTheConstantAccelerationModelPredicts() {
        Simulation sim = new Simulation(1);
        RailModel model = RailModel.create(sim, straightNetwork(10_000));
        RailwayTrack line = model.network().track("line");
        Train train = new Train(model, "A", 100);
        train.setAccelerationMps2(0.5);
        train.setDecelerationMps2(0.8);
        double[] arrival = {Double.NaN};
        List<double[]> trace = new ArrayList<>();
        train.enter(TrackPosition.of(line, 200, Direction.FORWARD), 0.0);
        train.startMove(train.routeTo(line, 5000), 20.0, true, () -> arrival[0] = sim.time());
        sim.scheduleCyclic(0, 0.1, () -> trace.add(new double[] {sim.time(), train.getOffset(), train.getSpeed()}));
        sim.runUntil(40.0);
        // Time to cruise speed v/a = 40 s over v²/(2a) = 400 m.
        assertEquals(20.0, train.getSpeed(), EXACT);
        assertEquals(600.0, train.getOffset(), POSITION_ROUNDING_M);
        sim.runUntil(400.0);
        // Braking distance v²/(2d) = 250 m; cruise 4800 − 400 − 250 = 4150 m at 20 m/s; braking v/d = 25 s.
        assertEquals(40.0 + 207.5 + 25.0, arrival[0], TIME_ROUNDING_S);
        assertEquals(5000.0, train.getOffset(), POSITION_ROUNDING_M);
        assertEquals(0.0, train.getSpeed());
        double lastOffset = 0.0;
        for (double[] p : trace) {
            assertTrue(p[2] >= 0.0 && p[2] <= 20.0 + EXACT, "speed at " + p[0]);
            assertTrue(p[1] >= lastOffset - 1e-12 && p[1] <= 5000.0 + POSITION_ROUNDING_M, "position at " + p[0]);
            lastOffset = p[1];
            if (p[0] > 247.5 + TIME_ROUNDING_S && p[0] < 272.5) {
                assertEquals(20.0 - 0.8 * (p[0] - 247.5), p[2], SPEED_ROUNDING_MPS, "braking speed at " + p[0]);
            }
        }
        assertEquals(0, model.occupancy().collisions().size());
        assertEquals(train, model.occupancy().occupantsOn(line).get(0));
    }

    @Test
    void aFollowerBrakesToStandTheSafetyMarginBehindTheLeader() {
        Simulation sim = new Simulation(2);
        RailModel model = RailModel.create(sim, straightNetwork(10_000));
        RailwayTrack line = model.network().track("line");
        Train leader = new Train(model, "leader", 300);
        Train follower = new Train(model, "follower", 200);
        leader.enter(TrackPosition.of(line, 2000, Direction.FORWARD), 0.0);
        leader.startMove(leader.routeTo(line, 3000), 15.0, true, () -> { });
        follower.enter(TrackPosition.of(line, 400, Direction.FORWARD), 0.0);
        follower.setCruiseSpeedMps(30.0);
        follower.startMove(follower.routeTo(line, 9000), 30.0, true, () -> { });
        List<Double> gaps = new ArrayList<>();
        sim.scheduleCyclic(0, 0.5, () -> {
            assertTrue(model.occupancy().collisions().isEmpty(), "overlap at " + sim.time());
            gaps.add(leader.getRouteDistance() - leader.getLengthM() - follower.getRouteDistance());
        });
        sim.runUntil(600.0);
        assertEquals(3000.0 - 300.0 - RailModel.DEFAULT_SAFETY_MARGIN_M, follower.getOffset(), STOP_M);
        assertEquals(0.0, follower.getSpeed());
        for (double g : gaps) {
            assertTrue(g >= RailModel.DEFAULT_SAFETY_MARGIN_M - STOP_M, "gap " + g);
        }
    }

    @Test
    void aTrainLongerThanTheTrackBehindItsHeadIsRefused() {
        Simulation sim = new Simulation(3);
        RailModel model = RailModel.create(sim, straightNetwork(1000));
        Train t = new Train(model, "long", 300);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> t.enter(TrackPosition.of(model.network().track("line"), 200, Direction.FORWARD), 0.0));
        assertTrue(e.getMessage().contains("length 300") && e.getMessage().contains("line"), e.getMessage());
        assertEquals(0, model.trains().size());
        assertEquals(0, model.occupancy().size());
        assertThrows(IllegalStateException.class, t::leave);
    }

    @Test
    void aShortMoveBrakesBeforeReachingTheCruiseSpeed() {
        Simulation sim = new Simulation(4);
        RailModel model = RailModel.create(sim, straightNetwork(10_000));
        RailwayTrack line = model.network().track("line");
        Train train = new Train(model, "short", 100);
        train.setAccelerationMps2(0.5);
        train.setDecelerationMps2(0.8);
        double[] arrival = {Double.NaN};
        double[] peak = {0.0};
        train.enter(TrackPosition.of(line, 1000, Direction.FORWARD), 0.0);
        train.startMove(train.routeTo(line, 2000), 40.0, true, () -> arrival[0] = sim.time());
        sim.scheduleCyclic(0, 0.01, () -> peak[0] = Math.max(peak[0], train.getSpeed()));
        sim.runUntil(200);
        // Peak v² = 2·a·d·D/(a + d); time v/a + v/d.
        double vPeak = Math.sqrt(2 * 0.5 * 0.8 * 1000 / 1.3);
        assertEquals(vPeak / 0.5 + vPeak / 0.8, arrival[0], TIME_ROUNDING_S);
        assertEquals(vPeak, peak[0], 0.01 * 0.8);
        assertEquals(2000.0, train.getOffset(), POSITION_ROUNDING_M);
    }

    @Test
    void aNewMoveKeepsTheTracksUnderTheTailOnTheRoute() {
        Simulation sim = new Simulation(5);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack in = net.addTrack("in", ShapePolyLine.of(0, 0, 1000, 0));
        RailwayTrack mid = net.addTrack("mid", ShapePolyLine.of(1000, 0, 1100, 0));
        RailwayTrack line = net.addTrack("line", ShapePolyLine.of(1100, 0, 5000, 0));
        net.addSwitch("a", in.end(), mid.start());
        net.addSwitch("b", mid.end(), line.start());
        RailModel model = RailModel.create(sim, net);
        assertSame(model, sim.callAsCurrent(RailModel::current));
        Train t = new Train(model, "across", 300);
        t.enter(TrackPosition.of(in, 900, Direction.FORWARD), 0.0);
        t.startMove(t.routeTo(line, 50), 10.0, true, () -> { });
        sim.runUntil(300);
        assertSame(line, t.getTrack());
        assertEquals(50.0, t.getOffset(), POSITION_ROUNDING_M);
        // Head 50 m into line, tail 150 m back on in: the next route starts on in.
        org.traindyn.network.TrackRoute next = t.routeTo(line, 3000);
        assertEquals(List.of(in, mid, line), next.tracks());
        assertEquals(t.getLengthM(), next.startDistanceM() - (in.length() - 150.0), POSITION_ROUNDING_M);
        t.startMove(next, 10.0, true, () -> { });
        assertEquals(List.of(in, mid, line), model.occupancy().routeOf(t).tracks());
        assertTrue(model.occupancy().occupantsOn(in).contains(t) && model.occupancy().occupantsOn(mid).contains(t));
        sim.runUntil(700);
        assertEquals(3000.0, t.getOffset(), POSITION_ROUNDING_M);
        assertTrue(model.occupancy().occupantsOn(in).isEmpty());
    }
    @Test
    void theDistanceToTheStopAskedAgainAtTheSameInstantFollowsWhatChangedMeanwhile() {
        // The answer is kept for the instant while nothing is recorded or reserved anywhere (a calculation and a
        // re-plan ask for it at the same second); a train leaving and another entering closer within the instant
        // change it at once.
        Simulation sim = new Simulation(3);
        RailModel model = RailModel.create(sim, straightNetwork(10_000));
        RailwayTrack line = model.network().track("line");
        Train leader = new Train(model, "leader", 300);
        Train follower = new Train(model, "follower", 200);
        leader.enter(TrackPosition.of(line, 1300, Direction.FORWARD), 0.0);
        follower.enter(TrackPosition.of(line, 500, Direction.FORWARD), 0.0);
        follower.startMove(follower.routeTo(line, 9000), 30.0, true, () -> { });
        double margin = RailModel.DEFAULT_SAFETY_MARGIN_M;
        assertEquals(1300.0 - 300.0 - margin - 500.0, follower.distanceToStopM(), POSITION_ROUNDING_M,
                "behind the leader's rear");
        assertEquals(1300.0 - 300.0 - margin - 500.0, follower.distanceToStopM(), POSITION_ROUNDING_M, "asked again");
        leader.leave();
        Train closer = new Train(model, "closer", 300);
        closer.enter(TrackPosition.of(line, 1100, Direction.FORWARD), 0.0);
        assertEquals(1100.0 - 300.0 - margin - 500.0, follower.distanceToStopM(), POSITION_ROUNDING_M,
                "behind the new rear, nearer");
        closer.leave();
        follower.updateAuthority();
        assertEquals(follower.getAuthorityDistanceM() - 500.0, follower.distanceToStopM(), POSITION_ROUNDING_M,
                "nothing ahead: the end of its authority");
        assertTrue(follower.getAuthorityDistanceM() > 1300.0, "which has grown past where the leader was");
    }

    /**
     * A train that the train ahead holds 0.43 m short of its target has not arrived (the 0.5 m arrival tolerance took it
     * for arrived); once the train ahead moves on it runs the 0.43 m and arrives at its target exactly.
     */
    @Test
    void aTrainHeldShortOfItsTargetByTheTrainAheadHasNotArrived() {
        Simulation sim = new Simulation(1);
        RailModel model = RailModel.create(sim, straightNetwork(5000));
        RailwayTrack line = model.network().track("line");
        Train ahead = new Train(model, "ahead", 200);
        ahead.enter(TrackPosition.of(line, 2000, Direction.FORWARD), 0.0);
        Train follower = new Train(model, "follower", 100);
        follower.enter(TrackPosition.of(line, 500, Direction.FORWARD), 0.0);
        // The follower stands the safety margin behind the tail of the train ahead, at 1795 m: 0.43 m short of 1795.43 m.
        double target = 2000 - 200 - RailModel.DEFAULT_SAFETY_MARGIN_M + 0.43;
        double[] arrived = {Double.NaN};
        follower.startMove(follower.routeTo(line, target), 20.0, true, () -> arrived[0] = sim.time());
        sim.runUntil(300.0);
        assertEquals(0.0, follower.getSpeed());
        assertEquals(target - 0.43, follower.getOffset(), 1e-9, "held behind the train ahead");
        assertTrue(Double.isNaN(arrived[0]), "not arrived 0.43 m short of its target: arrival at " + arrived[0]);
        ahead.startMove(ahead.routeTo(line, 4800), 20.0, true, () -> { });
        sim.runUntil(600.0);
        assertTrue(arrived[0] > 300.0, "arrived once the way was free: " + arrived[0]);
        assertEquals(target, follower.getOffset(), 1e-9, "at its target");
    }
}
