package org.traindyn.blocks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.STOP_M;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackRoute;

/**
 * A line cut into short tracks joined end to end (where its gradient changes, as a railjson section is cut):
 * a train may enter with its body over several of them and stop with its rear over a joint, which fouls nothing;
 * a turnout behind it still does.
 */
class TrackCutByJointsTest {

    private Simulation sim;
    private RailModel model;
    private RailwayTrack a;
    private RailwayTrack b;
    private RailwayTrack c;
    private RailwayTrack branch;

    /** a (0–150 m), b (150–300 m), joined; c (300–1300 m) after a turnout whose other branch is a siding. */
    private void build() {
        sim = new Simulation(1);
        RailwayNetwork net = new RailwayNetwork();
        a = net.addTrack("a", ShapePolyLine.of(0, 0, 150, 0));
        b = net.addTrack("b", ShapePolyLine.of(150, 0, 300, 0));
        c = net.addTrack("c", ShapePolyLine.of(300, 0, 1300, 0));
        branch = net.addTrack("siding", ShapePolyLine.of(300, 0, 800, 50));
        net.addJoint("a|b", a.end(), b.start());
        net.addTurnout("t", b.end(), c.start(), branch.start());
        model = RailModel.create(sim, net);
    }

    @Test
    void aTrainEntersWithItsBodyOverTwoTracksAndOccupiesBoth() {
        build();
        TrackRoute under = model.network().route(List.of(a, b)).withMarks(0.0, 150.0 + 100.0);
        TrainSource<Train> source = new TrainSource<Train>(model, "src", () -> new Train(model, "p", 200))
                .entry(under);
        source.connect(new TrainDelay<Train>(model, "stand", 1e6));
        sim.runAsCurrent(source::inject);
        assertEquals(1, source.entered());
        Train t = model.trains().get(0);
        assertEquals(b, t.getTrack());
        assertEquals(100.0, t.getOffset(), 0.0);
        // 200 m: 100 m on b and 100 m on a behind the joint.
        assertTrue(!model.occupancy().isFree(a, 60.0, 140.0, null) && model.occupancy().isFree(a, 0.0, 49.0, null));
    }

    @Test
    void aTrainThatDoesNotFitOnItsEntryRouteIsRefused() {
        build();
        TrackRoute under = model.network().route(List.of(a, b)).withMarks(0.0, 150.0 + 20.0);
        TrainSource<Train> source = new TrainSource<Train>(model, "src", () -> new Train(model, "p", 200))
                .entry(under);
        sim.runAsCurrent(() -> assertThrows(IllegalArgumentException.class, source::inject));
    }

    @Test
    void aStopWithTheRearOverAJointFitsButNotOverATurnout() {
        build();
        TrainSource<Train> source = new TrainSource<Train>(model, "src", () -> new Train(model, "p", 100))
                .entry(a, 120, Direction.FORWARD);
        // Its head stops 50 m into b: 100 m long, its rear 50 m back on a, over the joint.
        TrainMoveTo<Train> move = new TrainMoveTo<Train>(model, "move").target(b, 50).cruiseSpeedMps(10);
        source.connect(move).connect(new TrainDelay<Train>(model, "stand", 1e6));
        sim.runAsCurrent(source::inject);
        sim.runUntil(200);
        assertEquals(50.0, model.trains().get(0).getOffset(), STOP_M);

        build();
        TrainSource<Train> again = new TrainSource<Train>(model, "src", () -> new Train(model, "p", 100))
                .entry(b, 120, Direction.FORWARD);
        // 50 m into c: the rear would stand on b, before the turnout.
        TrainMoveTo<Train> foul = new TrainMoveTo<Train>(model, "move").target(c, 50).cruiseSpeedMps(10);
        again.connect(foul);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> sim.runAsCurrent(again::inject));
        assertTrue(e.getMessage().contains("would foul the track before"), e.getMessage());
    }
}
