package org.traindyn.examples.casestudy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;

import java.nio.file.Paths;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.traindyn.io.NetworkJson;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Platform;
import org.traindyn.operations.Station;

/**
 * {@code examples/data/case-study.network.json} describes the network that {@link Topology} builds in Java:
 * the same tracks (points to the last bit), switches, features registered by {@code registerTrackFeatures}
 * and limits by {@code registerLineLimits(140)}, and stations whose platforms stop trains where the case study does.
 */
class CaseStudyNetworkFileTest {

    @Test
    void theFileBuildsTheCaseStudysNetworkAndFeatures() {
        Topology t = new Topology();
        Infrastructure file = NetworkJson.read(Paths.get("examples/data/case-study.network.json"));
        List<RailwayTrack> a = t.network().tracks();
        List<RailwayTrack> b = file.network().tracks();
        assertEquals(a.size(), b.size());
        Map<RailwayTrack, Double> limits = t.lineLimitsKmh(140);
        for (int i = 0; i < a.size(); i++) {
            assertEquals(a.get(i).id(), b.get(i).id());
            assertEquals(a.get(i).shape().points(), b.get(i).shape().points(), a.get(i).id());
            String id = a.get(i).id();
            // Topology.registerTrackFeatures: the curves, the climb and the tunnel on it, the fall.
            double radius = id.equals("A-B curve 1") ? Topology.CURVE1_RADIUS_M : id.equals("A-B curve 2")
                    ? Topology.CURVE2_RADIUS_M : 0;
            double gradient = id.equals("A-B climb") || id.equals("A-B tunnel") ? Topology.CLIMB_PERMILLE
                    : id.equals("B-C fall") ? Topology.FALL_PERMILLE : 0.0;
            double tunnel = id.equals("A-B tunnel") ? 1 : 0; // TunnelType.SINGLE_TRACK's ordinal
            double[] f = file.featuresOf(b.get(i));
            assertArrayEquals(new double[] {radius, gradient, tunnel, limits.get(a.get(i))}, f, 0.0, id);
        }
        List<RailwaySwitch> sa = t.network().switches();
        List<RailwaySwitch> sb = file.network().switches();
        assertEquals(sa.size(), sb.size());
        for (int i = 0; i < sa.size(); i++) {
            assertEquals(sa.get(i).id(), sb.get(i).id());
            assertEquals(sa.get(i).kind(), sb.get(i).kind());
            assertEquals(sa.get(i).endpoints().toString(), sb.get(i).endpoints().toString());
        }
        List<Station> st = file.stations();
        assertEquals(Topology.STATIONS, st.stream().map(Station::id).collect(java.util.stream.Collectors.toList()));
        List<List<RailwayTrack>> platforms = List.of(t.platformsA(), List.of(t.platformB()), List.of(t.platformC()));
        for (int i = 0; i < 3; i++) {
            assertEquals(t.stopPositionM(i), st.get(i).chainageM(), 0.0);
            for (int k = 0; k < platforms.get(i).size(); k++) {
                Platform p = st.get(i).platforms().get(k);
                RailwayTrack track = platforms.get(i).get(k);
                assertEquals(track.id(), p.track().id());
                // CaseStudyModel stops every train 10 m before the end of its platform track.
                assertEquals(track.length() - Topology.STOP_BEFORE_END_M,
                        p.stopOffsetM(org.traindyn.network.Direction.FORWARD), POSITION_ROUNDING_M);
            }
        }
    }
}
