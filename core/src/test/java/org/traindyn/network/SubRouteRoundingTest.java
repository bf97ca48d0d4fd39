package org.traindyn.network;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** Regression: subRoute of a route marked to its end threw when the leg sums rounded differently. */
class SubRouteRoundingTest {

    @Test
    void aSubRouteToTheEndKeepsItsEndMarkWithinItsLength() {
        Random r = new Random(8);
        for (int trial = 0; trial < 200; trial++) {
            RailwayNetwork net = new RailwayNetwork();
            List<RailwayTrack> tracks = new ArrayList<>();
            double x = 0;
            for (int i = 0; i < 4; i++) {
                double len = 100 + 1000 * r.nextDouble();
                RailwayTrack t = net.addTrack("t" + i, ShapePolyLine.of(x, 0, x + len / 2, 37.3, x += len, 0));
                if (i > 0) {
                    net.addSwitch("s" + i, tracks.get(i - 1).end(), t.start());
                }
                tracks.add(t);
            }
            TrackRoute route = net.route(tracks);
            for (int from = 0; from < 4; from++) {
                TrackRoute sub = route.subRoute(from, 4);
                assertTrue(sub.endDistanceM() <= sub.length());
                assertEquals(sub.length(), sub.endDistanceM(), POSITION_ROUNDING_M);
            }
        }
    }
}
