package org.traindyn.dispatch;

import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;

/**
 * A single line with one passing loop and no signals, for the dispatching tests: a track in and out at each end, a
 * line west of the loop (L1, 4 km), the loop's two tracks (LA straight, 1 km; LB diverging), a line east of it (L2),
 * turnouts at the throats and the loop's ends. Polylines run west to east.
 */
final class OneLoopLine {

    final RailwayNetwork net = new RailwayNetwork();
    final RailwayTrack westIn;
    final RailwayTrack westOut;
    final RailwayTrack l1;
    final RailwayTrack la;
    final RailwayTrack lb;
    final RailwayTrack l2;
    final RailwayTrack eastOut;
    final RailwayTrack eastIn;

    /**
     * @param westInM the length of the track trains come in by at the west end, m (the other end tracks are 500 m)
     * @param l2M the length of the line east of the loop, m
     */
    OneLoopLine(double westInM, double l2M) {
        westIn = net.addTrack("W in", ShapePolyLine.of(500 - westInM, 0, 500, 0));
        westOut = net.addTrack("W out", ShapePolyLine.of(0, -20, 500, 0));
        l1 = net.addTrack("L1", ShapePolyLine.of(500, 0, 4500, 0));
        la = net.addTrack("LA", ShapePolyLine.of(4500, 0, 5500, 0));
        lb = net.addTrack("LB", ShapePolyLine.of(4500, 0, 4600, 30, 5400, 30, 5500, 0));
        double e = 5500 + l2M;
        l2 = net.addTrack("L2", ShapePolyLine.of(5500, 0, e, 0));
        eastOut = net.addTrack("E out", ShapePolyLine.of(e, 0, e + 500, 0));
        eastIn = net.addTrack("E in", ShapePolyLine.of(e, 0, e + 500, -20));
        net.addTurnout("W throat", l1.start(), westIn.end(), westOut.end());
        net.addTurnout("loop W", l1.end(), la.start(), lb.start());
        net.addTurnout("loop E", l2.start(), la.end(), lb.end());
        net.addTurnout("E throat", l2.end(), eastOut.start(), eastIn.start());
    }
}
