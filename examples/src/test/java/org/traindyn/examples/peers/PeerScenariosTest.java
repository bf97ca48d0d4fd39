package org.traindyn.examples.peers;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.traindyn.dispatch.DispatchingRules;

/**
 * The peers' scenarios on our network files, against the peers' published outputs: every train arrives, the trains
 * take the contested track in the peer's order, and the trains that wait in the peer's run wait in ours (where the
 * layout is the peer's own, at the same place). The tables are printed for the report.
 */
class PeerScenariosTest {

    private static final Path DATA = Path.of("examples", "data", "peers");
    private static final Map<String, Map<String, PeerRun.Record>> RUNS = new LinkedHashMap<>();

    @BeforeAll
    static void runAll() {
        for (PeerScenario sc : PeerScenarios.all()) {
            Map<String, PeerRun.Record> r = PeerRun.run(sc, DATA, DispatchingRules.firstComeFirstServed());
            RUNS.put(sc.id(), r);
            System.out.print(PeerRun.table(sc, r));
        }
    }

    @Test
    void everyTrainArrivesAndTheContestedTrackIsTakenInThePeersOrder() {
        for (PeerScenario sc : PeerScenarios.all()) {
            Map<String, PeerRun.Record> r = RUNS.get(sc.id());
            for (Map.Entry<String, PeerRun.Record> e : r.entrySet()) {
                assertTrue(!Double.isNaN(e.getValue().arrivedS()), sc.id() + ": " + e.getKey() + " arrives");
            }
            assertEquals(sc.peerOrder(), PeerRun.orderOn(r, sc.contested()), sc.id() + ": order onto " + sc.contested());
        }
    }

    @Test
    void theTrainsThatWaitInThePeersRunsWaitInOurs() {
        // railsim's microTrackOppositeTraffic: train2 stands before t2 (on t3_A-t2_B) while train1 uses it.
        assertTrue(RUNS.get("matsim-micro-track-opposite-traffic").get("train2").waitsByTrack().get("t3_A-t2_B") > 40);
        assertEquals(0.0, RUNS.get("matsim-micro-track-opposite-traffic").get("train1").waitedS());
        // SUMO's two_passing_loops: rail3 waits in the first loop for rail2 to clear T11; rail2 waits for rail1 (in
        // SUMO before the second loop, in ours in it: the layout is reconstructed), rail1 never.
        Map<String, PeerRun.Record> two = RUNS.get("sumo-two-passing-loops");
        assertTrue(two.get("rail3").waitsByTrack().getOrDefault("T9", 0.0) > 60, "rail3 waits at the first loop");
        assertTrue(two.get("rail2").waitedS() > 0 && two.get("rail2").firstOnS("T11") > two.get("rail1").firstOnS("T4"),
                "rail2 waits for rail1 to clear T11");
        assertEquals(0.0, two.get("rail1").waitedS());
        // SUMO's siding_both_ways: the four trains cross at the loop, nobody waits.
        for (PeerRun.Record t : RUNS.get("sumo-siding-both-ways").values()) {
            assertEquals(0.0, t.waitedS(), "nobody waits in siding_both_ways");
        }
        // SUMO's headonconflict: RE2 takes the single track, RE1 is held at the west signal and enters after RE2 has
        // left it; neither stands (SUMO's RE1 slows to 2.7 m/s).
        Map<String, PeerRun.Record> head = RUNS.get("sumo-headonconflict");
        assertTrue(head.get("RE1").firstOnS("gneE16") > head.get("RE2").firstOnS("gneE15"));
        assertEquals(0.0, head.get("RE2").waitedS());
    }

    /**
     * railsim's microSimpleBiDirectionalTrack in closed form: from rest at 0.5 m/s² up and down, 4400 m to t2 and 4600 m
     * to t3 take 2·√(4400/0.5) + 2·√(4600/0.5) = 379.449 s (the trains never reach 55 m/s); railsim's whole seconds
     * give 380 s (29180 s for the first train, then one every 600 s).
     */
    @Test
    void theSimpleBidirectionalTrackRunsAsTheClosedFormAndAsRailsimToTheSecond() {
        double alone = 2 * Math.sqrt(4400 / 0.5) + 2 * Math.sqrt(4600 / 0.5);
        Map<String, PeerRun.Record> r = RUNS.get("matsim-micro-simple-bidirectional-track");
        for (int i = 1; i <= 6; i++) {
            double arrived = r.get("train" + i).arrivedS();
            assertEquals(28800 + 600 * (i - 1) + alone, arrived, 1e-6, "train" + i);
            assertEquals(29180 + 600 * (i - 1), Math.ceil(arrived), 0.0, "train" + i + " in railsim's seconds");
        }
    }
}
