package org.traindyn.operations;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.dispatch.DispatchingRules;
import org.traindyn.io.NetworkJson;
import org.traindyn.io.TimetableJson;

/**
 * {@code examples/data/overtaking.timetable.json} on the passing-loop line: a slow freight and, four minutes behind
 * it, a faster intercity of higher priority, both from West to East, their paths naming no track of the loop.
 * Dispatched by priorities, the freight is held at the loop on one of its tracks while the intercity passes it on the
 * other, and the intercity reaches East first; first come, first served, the intercity runs behind the freight all the
 * way. A hold time shorter than the intercity's way to the line beyond the loop lets the freight go on.
 */
class OvertakingTimetableTest {

    static final Path DATA = PassingLoopTimetableTest.DATA;
    static final String FREIGHT = "F1";
    static final String INTERCITY = "IC1";

    @TempDir
    Path tmp;

    static TimetableSimulation simulation(Path timetable) {
        Infrastructure infra = NetworkJson.read(DATA.resolve("passing-loop.network.json"));
        return TimetableSimulation.of(TimetableJson.read(timetable, infra));
    }

    final TimetableSimulation simulation = simulation(DATA.resolve("overtaking.timetable.json"));

    Replication run(DispatchingRules rules) {
        Replication r = simulation.withDispatching(rules).run(1, false, true);
        assertNull(r.deadlock());
        assertTrue(r.complete(), r.failure());
        return r;
    }

    static double arrivalAtEast(Replication r, String train) {
        return PassingLoopTimetableTest.event(r, train, TimetableEvent.Kind.ARRIVAL, "East").actualS();
    }

    /** The longest time a train stood on a track of the loop: {from, to, sample index}, or null. */
    static double[] standAtTheLoop(TrainLog log) {
        double[] longest = null;
        double from = Double.NaN;
        for (int i = 0; i < log.sampleCount(); i++) {
            boolean standing = log.sampleTrack(i).startsWith("loop ") && log.sample(i)[4] == 0.0;
            if (standing && Double.isNaN(from)) {
                from = log.sample(i)[0];
            } else if (!standing && !Double.isNaN(from)) {
                double to = log.sample(i)[0];
                if (longest == null || to - from > longest[1] - longest[0]) {
                    longest = new double[] {from, to, i - 1};
                }
                from = Double.NaN;
            }
        }
        return longest;
    }

    /** The loop track a train's head ran on, and when it was there first and last: {track, from, to}. */
    static Object[] loopPassage(TrainLog log) {
        String track = null;
        double from = Double.NaN;
        double to = Double.NaN;
        for (int i = 0; i < log.sampleCount(); i++) {
            if (log.sampleTrack(i).startsWith("loop ")) {
                track = log.sampleTrack(i);
                from = Double.isNaN(from) ? log.sample(i)[0] : from;
                to = log.sample(i)[0];
            }
        }
        return new Object[] {track, from, to};
    }

    @Test
    void byPrioritiesTheIntercityPassesTheFreightStandingOnTheLoopsOtherTrack() {
        Replication r = run(DispatchingRules.priorities());
        TrainLog freight = r.train(FREIGHT);
        TrainLog intercity = r.train(INTERCITY);
        double[] stood = standAtTheLoop(freight);
        assertNotNull(stood, "the freight stands at the loop");
        String freightTrack = freight.sampleTrack((int) stood[2]);
        Object[] passed = loopPassage(intercity);
        assertNotEquals(freightTrack, passed[0], "the intercity passes on the other track");
        assertTrue(stood[0] < (double) passed[1] && (double) passed[2] < stood[1], "the freight stands from "
                + TimetableJson.clock(stood[0]) + " to " + TimetableJson.clock(stood[1]) + " while the intercity runs"
                + " through the loop, " + TimetableJson.clock((double) passed[1]) + " to "
                + TimetableJson.clock((double) passed[2]));
        assertTrue(arrivalAtEast(r, INTERCITY) < arrivalAtEast(r, FREIGHT), "the intercity reaches East first");
        // As planned: the timetable has the intercity at East at 6:22, the freight at 6:34.
        TimetableEvent fEast = PassingLoopTimetableTest.event(r, FREIGHT, TimetableEvent.Kind.ARRIVAL, "East");
        TimetableEvent icEast = PassingLoopTimetableTest.event(r, INTERCITY, TimetableEvent.Kind.ARRIVAL, "East");
        assertEquals(0.0, icEast.delayS(), 0.0, "the intercity on time");
        assertEquals(0.0, fEast.delayS(), 0.0, "the freight on time: its plan leaves room for the wait");
        System.out.printf("priorities: %s stands on %s from %s to %s (%.0f s) while %s passes on %s (%s to %s);"
                        + " at East %s arrives at %s (%+.1f s against its plan), %s at %s (%+.1f s)%n", FREIGHT,
                freightTrack, TimetableJson.clock(stood[0]), TimetableJson.clock(stood[1]), stood[1] - stood[0],
                INTERCITY, passed[0], TimetableJson.clock((double) passed[1]), TimetableJson.clock((double) passed[2]),
                INTERCITY, TimetableJson.clock(icEast.actualS()), icEast.deviationS(), FREIGHT,
                TimetableJson.clock(fEast.actualS()), fEast.deviationS());
    }

    @Test
    void firstComeFirstServedTheIntercityStaysBehindTheFreight() {
        Replication r = run(DispatchingRules.firstComeFirstServed());
        assertNull(standAtTheLoop(r.train(FREIGHT)), "the freight runs through the loop");
        assertTrue(arrivalAtEast(r, INTERCITY) > arrivalAtEast(r, FREIGHT), "the intercity reaches East after the"
                + " freight");
        double[] stood = standAtTheLoop(r.train(INTERCITY));
        assertNotNull(stood, "the intercity waits at the loop for the freight to clear the line beyond it");
        TimetableEvent east = PassingLoopTimetableTest.event(r, INTERCITY, TimetableEvent.Kind.ARRIVAL, "East");
        assertTrue(east.caughtDelayS() > 0.0, "the intercity is late, by the freight");
        assertEquals(java.util.Set.of(FREIGHT), east.caughtFromS().keySet());
        System.out.printf("first come, first served: at East %s arrives at %s, %s at %s (%.1f s late, caught from %s;"
                        + " it stood %.0f s at the loop)%n", FREIGHT, TimetableJson.clock(arrivalAtEast(r, FREIGHT)),
                INTERCITY, TimetableJson.clock(east.actualS()), east.caughtDelayS(), FREIGHT, stood[1] - stood[0]);
    }

    @Test
    void aHoldTimeShorterThanTheIntercitysWayToTheLineBeyondTheLoopLetsTheFreightGoOn() {
        // At its cruise speed the intercity needs some 240 s from West to the line beyond the loop.
        Replication r = run(DispatchingRules.priorities().withHoldS(120.0));
        assertNull(standAtTheLoop(r.train(FREIGHT)), "the freight runs through the loop");
        assertTrue(arrivalAtEast(r, INTERCITY) > arrivalAtEast(r, FREIGHT));
        System.out.printf("priorities, hold 120 s: at East %s arrives at %s, %s at %s%n", FREIGHT,
                TimetableJson.clock(arrivalAtEast(r, FREIGHT)), INTERCITY,
                TimetableJson.clock(arrivalAtEast(r, INTERCITY)));
    }

    @Test
    void aTrainHasItsTypesPriorityUnlessItGivesItsOwn() throws IOException {
        assertEquals(0, simulation.timetable().trains().get(0).priority(), "the freight's type has none");
        assertEquals(10, simulation.timetable().trains().get(1).priority(), "the intercity's type's");
        ObjectMapper m = new ObjectMapper();
        ObjectNode tt = (ObjectNode) m.readTree(DATA.resolve("overtaking.timetable.json").toFile());
        tt.withArray("trainTypes").forEach(t -> ((ObjectNode) t).put("trainFile",
                DATA.resolve(t.get("trainFile").asText()).toAbsolutePath().toString()));
        ((ObjectNode) tt.get("trains").get(0)).put("priority", 20);
        ((ObjectNode) tt.get("trains").get(1)).put("priority", -5);
        Path file = tmp.resolve("own.timetable.json");
        Files.writeString(file, m.writeValueAsString(tt));
        Timetable own = TimetableJson.read(file, simulation.timetable().infrastructure());
        assertEquals(20, own.trains().get(0).priority());
        assertEquals(-5, own.trains().get(1).priority());
        // Of higher priority now, the freight is not held for the intercity.
        Replication r = TimetableSimulation.of(own).withDispatching(DispatchingRules.priorities()).run(1, false, true);
        assertNull(standAtTheLoop(r.train(FREIGHT)));
        assertTrue(arrivalAtEast(r, INTERCITY) > arrivalAtEast(r, FREIGHT));
    }
}
