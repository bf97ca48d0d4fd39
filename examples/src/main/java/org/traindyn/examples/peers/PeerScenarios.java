package org.traindyn.examples.peers;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.traindyn.network.Direction;

/**
 * The peers' scenarios, rebuilt on the network files of {@code examples/data/peers}: SUMO's rail tests
 * two_passing_loops, headonconflict and siding/siding_both_ways (eclipse-sumo/sumo, tests/sumo/rail, EPL-2.0), and
 * MATSim railsim's integration tests microSimpleBiDirectionalTrack and microTrackOppositeTraffic (matsim-org/matsim-libs,
 * contribs/railsim, GPL-2.0). The trains are as the peers' inputs give them; what each peer's published output says of
 * them (tripinfos.sumo, fcd.sumo, RailsimIntegrationTest.java) is kept beside them for the comparison. No route is given
 * unless the peer gives it; SUMO's default rail vehicle (135 m, 160 km/h, 0.25 m/s² up, 1.3 m/s² down, SUMO's
 * SUMOVTypeParameter defaults for vClass rail) and railsim's trains (0.5 m/s² both ways, its default) move at constant
 * rates, SUMO's REDosto7 by the dynamics with our catalogue's REDosto7.
 */
public final class PeerScenarios {

    private static final Direction E = Direction.FORWARD;
    private static final Direction W = Direction.BACKWARD;
    /** SUMO's default rail vehicle: length, acceleration, deceleration, maximum speed (SI). */
    private static final double[] SUMO_RAIL = {135.0, 0.25, 1.3, 160.0 / 3.6};

    private PeerScenarios() {
    }

    /** @return the five scenarios, in the order of the report */
    public static List<PeerScenario> all() {
        return List.of(twoPassingLoops(), headOnConflict(), sidingBothWays(), microSimpleBiDirectionalTrack(),
                microTrackOppositeTraffic());
    }

    private static PeerTrain.Builder sumoRail(String name, double departS, String track, double offsetM,
                                              Direction d, double speedMps) {
        return PeerTrain.at(name, departS, track, offsetM, d).speed(speedMps)
                .rates(SUMO_RAIL[0], SUMO_RAIL[1], SUMO_RAIL[2], SUMO_RAIL[3]);
    }

    private static Map<String, PeerScenario.Expected> expected(Object... rows) {
        Map<String, PeerScenario.Expected> m = new LinkedHashMap<>();
        for (int i = 0; i < rows.length; i += 4) {
            m.put((String) rows[i], new PeerScenario.Expected(((Number) rows[i + 1]).doubleValue(),
                    ((Number) rows[i + 2]).doubleValue(), (String) rows[i + 3]));
        }
        return m;
    }

    /**
     * Six trains on a single track with two loops: five eastbound (rail1 at 10 s, rail3 at 42 s, rail4-6 every 50 s
     * from 300 s), one westbound (rail2 at 20 s), entering at speed. SUMO: rail2 waits 9 s (it brakes at once on T18),
     * rail3 73 s; the others do not wait (tripinfos.sumo: waitingTime, arrival).
     */
    static PeerScenario twoPassingLoops() {
        List<PeerTrain> t = new ArrayList<>();
        t.add(sumoRail("rail1", 10, "T7", 135.1, E, 44.44).leavesAt("T18").build());
        t.add(sumoRail("rail2", 20, "T18", 408.12 - 135.1, W, 44.44).leavesAt("T7").build());
        t.add(sumoRail("rail3", 42, "T7", 135.1, E, 25.83).leavesAt("T18").build());
        t.add(sumoRail("rail4", 300, "T7", 135.1, E, 44.44).leavesAt("T18").build());
        t.add(sumoRail("rail5", 350, "T7", 135.1, E, 44.44).leavesAt("T18").build());
        t.add(sumoRail("rail6", 400, "T7", 135.1, E, 44.44).leavesAt("T18").build());
        Map<String, List<String>> waits = new LinkedHashMap<>();
        waits.put("T18", List.of("rail2"));
        waits.put("T9", List.of("rail3"));
        return new PeerScenario("sumo-two-passing-loops", "SUMO",
                "tests/sumo/rail/two_passing_loops (tripinfos.sumo, railsignalblocks.sumo)",
                "sumo-two-passing-loops.network.json", t,
                expected("rail1", 115, 0, "", "rail2", 238, 9, "T18 (before loop w3-w4)", "rail3", 341, 73,
                        "loop w1-w2 (before T11)", "rail4", 403, 0, "", "rail5", 453, 0, "", "rail6", 503, 0, ""),
                "T11", List.of("rail1", "rail2", "rail3", "rail4", "rail5", "rail6"), waits,
                "SUMO's net.net.xml of this test is not public in the index used: the layout follows its"
                        + " railsignal_blocks output, the lengths its route lengths; where SUMO's rail2 waited is read"
                        + " from its emergency braking on T18 at 21 s (errors.sumo), rail3's from the order of the"
                        + " trains through T11");
    }

    /**
     * Two REDosto7 from both ends at 16250 s towards each other over one single track: SUMO gives it to RE2 (its
     * signal is 4.18 m nearer), RE1 brakes to 2.7 m/s before cluster_gneJ19_gneJ21 and goes on once RE2 is in gneE15
     * (fcd.sumo).
     */
    static PeerScenario headOnConflict() {
        List<PeerTrain> t = new ArrayList<>();
        t.add(PeerTrain.at("RE1", 16250, "gneE20", 207.1, E).type("REDosto7").leavesAt("gneE17").build());
        t.add(PeerTrain.at("RE2", 16250, "gneE19", 207.1, E).type("REDosto7").leavesAt("gneE15").build());
        Map<String, List<String>> waits = new LinkedHashMap<>();
        waits.put("gneE14", List.of("RE1"));
        return new PeerScenario("sumo-headonconflict", "SUMO", "tests/sumo/rail/headonconflict (fcd.sumo)",
                "sumo-headonconflict.network.json", t,
                expected("RE1", 16546, 0, "gneE14, slowed to 2.7 m/s (16347-16426 s), not standing", "RE2", 16468, 0,
                        ""),
                "gneE16", List.of("RE2", "RE1"), waits,
                "SUMO's RE1 slows down early and never quite stops (waitingTime counts speeds below 0.1 m/s); ours"
                        + " stands at the signal until gneE16 is its own");
    }

    /**
     * A loop of a main track and a siding: t0 eastbound through the siding (via d2), t1 westbound through the main
     * track (via -d), both at 0 s; t2 eastbound stopping 1 s on d, t3 westbound stopping 1 s on d2, both at 200 s. SUMO:
     * nobody waits (tripinfos.sumo).
     */
    static PeerScenario sidingBothWays() {
        List<PeerTrain> t = new ArrayList<>();
        double[] r = {50.0, SUMO_RAIL[1], SUMO_RAIL[2], SUMO_RAIL[3]};
        t.add(PeerTrain.at("t0", 0, "a", 50.1, E).speed(13.89).rates(r[0], r[1], r[2], r[3])
                .via(List.of("a", "b", "c2", "d2", "e2", "f", "g")).leavesAt("g").build());
        t.add(PeerTrain.at("t1", 0, "g", 100 - 50.1, W).speed(13.89).rates(r[0], r[1], r[2], r[3])
                .via(List.of("g", "f", "e", "d", "c", "b", "a")).leavesAt("a").build());
        t.add(PeerTrain.at("t2", 200, "a", 50.1, E).speed(13.89).rates(r[0], r[1], r[2], r[3]).stop("d", 99, 1)
                .leavesAt("g").build());
        t.add(PeerTrain.at("t3", 200, "g", 100 - 50.1, W).speed(13.89).rates(r[0], r[1], r[2], r[3]).stop("d2", 1, 1)
                .leavesAt("a").build());
        return new PeerScenario("sumo-siding-both-ways", "SUMO",
                "tests/sumo/rail/siding/siding_both_ways (input_routes.rou.xml, tripinfos.sumo)",
                "sumo-siding-both-ways.network.json", t,
                expected("t0", 73, 0, "", "t1", 47, 0, "", "t2", 280, 0, "", "t3", 292, 0, ""),
                "b", List.of("t0", "t1", "t2", "t3"), new LinkedHashMap<>(),
                "SUMO's stops on d and -d2 are at the edges' ends; ours 1 m before their signals");
    }

    /** Six trains, one every 10 min, from t1 to t3 over one track, stopping at t2: nobody waits (railsim). */
    static PeerScenario microSimpleBiDirectionalTrack() {
        List<PeerTrain> t = new ArrayList<>();
        Map<String, PeerScenario.Expected> exp = new LinkedHashMap<>();
        List<String> order = new ArrayList<>();
        for (int i = 1; i <= 6; i++) {
            String name = "train" + i;
            t.add(PeerTrain.at(name, 28800 + 600 * (i - 1), "l1-2", 1000, E).rates(200, 0.5, 0.5, 55)
                    .stop("l4-5", 400, 0).endsAt("l7-8", 600).build());
            exp.put(name, new PeerScenario.Expected(29180 + 600 * (i - 1), 0, ""));
            order.add(name);
        }
        return new PeerScenario("matsim-micro-simple-bidirectional-track", "MATSim railsim",
                "contribs/railsim RailsimIntegrationTest.testMicroSimpleBiDirectionalTrack",
                "matsim-micro-simple-bidirectional-track.network.json", t, exp, "l4-5", order, new LinkedHashMap<>(),
                "railsim's times are whole seconds (its steps); a stop without passengers takes no time");
    }

    /**
     * Two trains towards each other at 8:00 over 50 km lines with a track each way, meeting at the middle station t2,
     * one track for both: train1 passes, train2 waits on t3_A-t2_B (railsim: more than 40 s standing there).
     */
    static PeerScenario microTrackOppositeTraffic() {
        List<PeerTrain> t = new ArrayList<>();
        t.add(PeerTrain.at("train1", 28800, "t1_A-t1_B", 200, E).rates(100, 0.5, 0.5, 50)
                .stop("t2_A-t2_B", 200, 0).endsAt("t3_A-t3_B", 200).build());
        t.add(PeerTrain.at("train2", 28800, "t3_B-t3_A", 200, E).rates(100, 0.5, 0.5, 50)
                .stop("t2_A-t2_B", 0, 0).endsAt("t1_B-t1_A", 200).build());
        Map<String, List<String>> waits = new LinkedHashMap<>();
        waits.put("t3_A-t2_B", List.of("train2"));
        return new PeerScenario("matsim-micro-track-opposite-traffic", "MATSim railsim",
                "contribs/railsim RailsimIntegrationTest.testMicroTrackOppositeTraffic",
                "matsim-micro-track-opposite-traffic.network.json", t,
                expected("train1", 36845, 0, "", "train2", 37253, 40, "t3_A-t2_B (more than 40 s)"),
                "t2_A-t2_B", List.of("train1", "train2"), waits,
                "built on the network of railsim's 1_oppositeTraffic (the test's own is not public in the index"
                        + " used): its arrival times are not comparable, the order and the wait are");
    }
}
