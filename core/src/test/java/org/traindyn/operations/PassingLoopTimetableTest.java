package org.traindyn.operations;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.io.NetworkJson;
import org.traindyn.io.TimetableJson;

/**
 * The passing-loop timetable of {@code examples/data} (the line of InterlockingTest.PassingLoop): two planned
 * crossings at the loop. As planned, every train is on time everywhere and each crossing happens at the loop;
 * with a primary delay given to the train that passes the loop, the train waiting for it there catches the
 * delay that a hand calculation gives.
 */
class PassingLoopTimetableTest {

    static final Path DATA = Paths.get("examples/data");
    /** The intercity's length and top speed (examples/data/trains/longdistance.json: lengthM summed, maxSpeedKmh). */
    static final double INTERCITY_LENGTH_M = 153.37;
    static final double INTERCITY_TOP_MPS = 160 / 3.6;
    /** The loop's platform stops (passing-loop.network.json): at the exit signals, 790 m on the main track. */
    static final double MAIN_STOP_M = 790.0;
    /** How near RK4's (1 s period) the events planned in closed form are, s: 6.7 µs measured. */
    static final double CLOSED_FORM_AGREES_S = 1e-5;

    @TempDir
    Path tmp;

    static TimetableSimulation simulation(Path timetable) {
        Infrastructure infra = NetworkJson.read(DATA.resolve("passing-loop.network.json"));
        return TimetableSimulation.of(TimetableJson.read(timetable, infra));
    }

    static TimetableEvent event(Replication r, String train, TimetableEvent.Kind kind, String station) {
        for (TimetableEvent e : r.train(train).events()) {
            if (e.kind() == kind && (station == null || e.station() != null && e.station().id().equals(station))) {
                return e;
            }
        }
        throw new AssertionError(train + " has no " + kind + " at " + station);
    }

    @Test
    void asPlannedEveryTrainIsOnTimeEverywhereAndTheCrossingsHappenAtTheLoop() {
        Replication r = simulation(DATA.resolve("passing-loop.timetable.json")).run(1, false, true);
        assertNull(r.deadlock());
        int planned = 0;
        for (TimetableEvent e : r.events()) {
            assertTrue(!Double.isNaN(e.actualS()), e.train() + " " + e.kind() + " happened");
            if (!Double.isNaN(e.plannedS())) {
                assertEquals(0.0, e.delayS(), 0.0, e.train() + " " + e.kind() + " at " + e.station());
                planned++;
            }
        }
        assertEquals(4 + 10, planned, "4 entries, 2 passes, 2 arrivals and departures at the loop, 4 terminal arrivals");
        // W1 stands in the siding while E1 passes on the main track; E2 stands on the main track while W2 passes.
        for (String[] c : new String[][] {{"W1", "E1"}, {"E2", "W2"}}) {
            double arrived = event(r, c[0], TimetableEvent.Kind.ARRIVAL, "Loop").actualS();
            double passed = event(r, c[1], TimetableEvent.Kind.PASS, "Loop").actualS();
            double left = event(r, c[0], TimetableEvent.Kind.DEPARTURE, "Loop").actualS();
            assertTrue(arrived < passed && passed < left, c[1] + " passes " + c[0] + " at the loop: " + arrived + " < "
                    + passed + " < " + left);
            // The passing train never slowed down for the other: it passes at its top speed.
            assertEquals(INTERCITY_TOP_MPS, event(r, c[1], TimetableEvent.Kind.PASS, "Loop").speedMps(), 1e-6);
        }
        System.out.printf("as planned: E1 passes the loop at %s, W1 leaves it at %s (planned 6:05:00)%n",
                TimetableJson.clock(event(r, "E1", TimetableEvent.Kind.PASS, "Loop").actualS()),
                TimetableJson.clock(event(r, "W1", TimetableEvent.Kind.DEPARTURE, "Loop").actualS()));
    }

    @Test
    void aPrimaryDelayOfThePassingTrainIsCaughtByTheTrainWaitingForItAsTheHandCalculationSays() throws IOException {
        TimetableSimulation plain = simulation(DATA.resolve("passing-loop.timetable.json"));
        Replication asPlanned = plain.run(1, false, false);
        double passE1 = event(asPlanned, "E1", TimetableEvent.Kind.PASS, "Loop").actualS();
        double plannedDepartureW1 = 6 * 3600 + 5 * 60;
        double arrivalWestW1 = event(asPlanned, "W1", TimetableEvent.Kind.ARRIVAL, "West").actualS();
        double plannedArrivalWestW1 = 6 * 3600 + 12 * 60;

        // E1 is given 120 s at its entry.
        ObjectMapper m = new ObjectMapper();
        ObjectNode tt = (ObjectNode) m.readTree(DATA.resolve("passing-loop.timetable.json").toFile());
        tt.withArray("trainTypes").forEach(t -> ((ObjectNode) t).put("trainFile",
                DATA.resolve(t.get("trainFile").asText()).toAbsolutePath().toString()));
        double d = 120.0;
        ((ObjectNode) tt.get("trains").get(0).get("entry")).put("delayS", d);
        assertEquals("E1", tt.get("trains").get(0).get("id").asText());
        Path file = tmp.resolve("delayed.json");
        Files.writeString(file, m.writeValueAsString(tt));
        Replication r = simulation(file).run(1, true, false);

        // By hand: E1 runs as alone, D later; it passes the loop's main stop (790 m) at top speed, so its rear
        // (153.37 m behind) clears the loop's west turnout at the start of the main track (790 - 153.37) m / 44.44 m/s
        // = 14.32 s before. Until then E1 holds the block beyond W1's signal, through that turnout; then W1 starts.
        double clearsTurnout = passE1 + d - (MAIN_STOP_M - INTERCITY_LENGTH_M) / INTERCITY_TOP_MPS;
        double departureDelay = clearsTurnout - plannedDepartureW1;
        // W1 then runs to West as it did when on time, and arrives that much later than it did.
        double arrivalDelay = arrivalWestW1 + departureDelay - plannedArrivalWestW1;
        System.out.printf("E1 %.0f s late at its entry: it passes the loop at %s and clears its west turnout at %s;"
                + " W1 leaves %.2f s late (hand %.2f s) and reaches West %.2f s late (hand %.2f s)%n", d,
                TimetableJson.clock(passE1 + d), TimetableJson.clock(clearsTurnout),
                event(r, "W1", TimetableEvent.Kind.DEPARTURE, "Loop").delayS(), departureDelay,
                event(r, "W1", TimetableEvent.Kind.ARRIVAL, "West").delayS(), arrivalDelay);

        TimetableEvent passed = event(r, "E1", TimetableEvent.Kind.PASS, "Loop");
        assertEquals(passE1 + d, passed.actualS(), 0.01, "E1 runs as when on time, 120 s later");
        assertEquals(0.0, passed.caughtDelayS(), 0.0, "all of E1's delay is its own");
        TimetableEvent left = event(r, "W1", TimetableEvent.Kind.DEPARTURE, "Loop");
        assertEquals(departureDelay, left.delayS(), 0.01);
        assertEquals(0.0, left.primaryDelayS(), 0.0, "W1 had no delay of its own");
        assertEquals(departureDelay, left.caughtDelayS(), 0.01);
        assertEquals(java.util.Set.of("E1"), left.caughtFromS().keySet(), "caught from E1");
        assertEquals(departureDelay, left.caughtFromS().get("E1"), 0.01);
        TimetableEvent west = event(r, "W1", TimetableEvent.Kind.ARRIVAL, "West");
        assertEquals(arrivalDelay, west.delayS(), 0.01);
        assertEquals(arrivalDelay, west.caughtDelayS(), 0.01);
        // The second pair, an hour later, is not touched.
        assertEquals(0.0, event(r, "E2", TimetableEvent.Kind.ARRIVAL, "East").delayS(), 0.0);
        assertEquals(0.0, event(r, "W2", TimetableEvent.Kind.ARRIVAL, "West").delayS(), 0.0);
    }

    /**
     * Planned in closed form ({@link TimetableSimulation#withClosedForm}), the day with E1 given 120 s at its entry
     * has every event and every delay where RK4 at the timetable's 1 s period has them, supervised the same way
     * (every period, or at events), to {@value #CLOSED_FORM_AGREES_S} s (the largest difference is printed); the runs
     * alone that the delays are counted from are made in closed form too.
     */
    @Test
    void inClosedFormEveryEventOfADelayedDayIsWhereRk4HasIt() throws IOException {
        ObjectMapper m = new ObjectMapper();
        ObjectNode tt = (ObjectNode) m.readTree(DATA.resolve("passing-loop.timetable.json").toFile());
        tt.withArray("trainTypes").forEach(t -> ((ObjectNode) t).put("trainFile",
                DATA.resolve(t.get("trainFile").asText()).toAbsolutePath().toString()));
        ((ObjectNode) tt.get("trains").get(0).get("entry")).put("delayS", 120.0);
        Path file = tmp.resolve("delayed.json");
        Files.writeString(file, m.writeValueAsString(tt));
        for (boolean atEvents : new boolean[] {false, true}) {
            TimetableSimulation rk4 = simulation(file).withSupervisionAtEvents(atEvents);
            Replication reference = rk4.run(1, true, false);
            TimetableSimulation closed = rk4.withClosedForm(true);
            assertTrue(closed.plansInClosedForm() && !rk4.plansInClosedForm());
            Replication r = closed.run(1, true, false);
            assertEquals(reference.events().size(), r.events().size());
            double largest = 0.0;
            for (int i = 0; i < r.events().size(); i++) {
                TimetableEvent a = reference.events().get(i);
                TimetableEvent b = r.events().get(i);
                assertEquals(a.train() + " " + a.kind() + " " + a.station(), b.train() + " " + b.kind() + " "
                        + b.station());
                // An event without a planned time has no delay (NaN) either way.
                assertEquals(Double.isNaN(a.delayS()), Double.isNaN(b.delayS()), "a delay where RK4 has one");
                double delayDiff = Double.isNaN(a.delayS()) ? 0.0 : Math.abs(a.delayS() - b.delayS());
                largest = Math.max(largest, Math.max(Math.abs(a.actualS() - b.actualS()), delayDiff));
            }
            System.out.printf(java.util.Locale.ROOT, "passing loop, E1 120 s late, in closed form%s: every event and"
                    + " delay within %.2e s of RK4's%n", atEvents ? ", supervised at events" : "", largest);
            assertTrue(largest <= CLOSED_FORM_AGREES_S, "largest difference " + largest + " s");
        }
    }

    @Test
    void aTrainThatCannotClimbItsPathIsRefusedNamingTheTrainThePlaceAndTheFigures() throws IOException {
        // line 2 as a 150 permille climb for eastbound trains (the steepest the network file takes): 9.80665 * 0.15 =
        // 1.47 m/s^2 against the intercity E1, more than its tractive effort gives once it has slowed down. It is a
        // result of this network, the physics' own (host.TrainCannotObeyException, tested there for brakes weaker
        // than a fall), not an error of the library, and the refusal gives its figures.
        ObjectMapper m = new ObjectMapper();
        ObjectNode net = (ObjectNode) m.readTree(DATA.resolve("passing-loop.network.json").toFile());
        for (com.fasterxml.jackson.databind.JsonNode track : net.get("tracks")) {
            if (track.get("id").asText().equals("line 2")) {
                ((ObjectNode) track).putObject("features").put("gradientPermille", 150.0);
            }
        }
        Path file = tmp.resolve("fall.network.json");
        Files.writeString(file, m.writeValueAsString(net));
        Infrastructure infra = NetworkJson.read(file);
        IllegalStateException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalStateException.class,
                () -> TimetableSimulation.of(TimetableJson.read(DATA.resolve("passing-loop.timetable.json"), infra)));
        assertTrue(e.getMessage().startsWith("train 'E1' cannot run its path even alone on the network: train 'E1'"
                + " stalls at"), e.getMessage());
        assertTrue(e.getMessage().contains("its tractive effort cannot overcome the resistance there (at 0.00 m/s full"
                + " traction gives -"), e.getMessage());
    }
}
