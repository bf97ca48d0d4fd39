package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;
import static org.traindyn.testing.Tolerances.TIME_ROUNDING_S;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.network.Direction;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Punctuality;
import org.traindyn.operations.Replication;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableEvent;
import org.traindyn.operations.TimetablePoint;
import org.traindyn.operations.TimetableSimulation;
import org.traindyn.operations.TimetableTrain;
import org.traindyn.operations.TrainLog;

class OsrdScheduleReaderTest {

    private static Timetable synthetic() {
        Infrastructure infra = DataFiles.readInfrastructure(OsrdInfraReaderTest.synthetic("synthetic_infra.json"));
        // The rolling stock lies beside the schedules: the default folder.
        return DataFiles.readTimetable(OsrdInfraReaderTest.synthetic("synthetic_schedules.json"), infra, null);
    }

    private static TimetableEvent event(TrainLog log, TimetableEvent.Kind kind, String station) {
        for (TimetableEvent e : log.events()) {
            if (e.kind() == kind && e.station() != null && e.station().id().equals(station)) {
                return e;
            }
        }
        throw new AssertionError(log.train() + " has no " + kind + " at " + station);
    }

    @Test
    void pathItemsByUicTrackOffsetAndTrigramBecomeTheEntryAStopAndTheEnd() {
        Timetable tt = synthetic();
        TimetableTrain t = tt.trains().get(0);
        assertEquals("tagged", t.id());
        assertEquals("test_dual_mode", t.type());
        // Model time 0 is midnight of the first train's day, in its offset (+01:00): 6:00 is 21,600 s.
        assertEquals(21_600.0, t.plannedEntryS(), 0.0);
        assertEquals("A@0", t.entry().track().id(), "uic 11 (BV): Alpha, A at 300 m");
        assertEquals(300.0, t.entry().offsetM(), POSITION_ROUNDING_M);
        assertEquals(Direction.FORWARD, t.entry().direction());
        assertEquals("FRET", t.characteristics().speedLimitTag());
        assertEquals("25000V", t.traction().modeOn(t.entry().track()));
        assertEquals(2, t.points().size());
        TimetablePoint place = t.points().get(0);
        // offset 600000: millimetres, so B at 600 m, on the piece B@500 at 100 m.
        assertEquals("B@600", place.station().id());
        assertEquals("B@500", place.platform().track().id());
        assertEquals(100.0, place.stopOffsetM(), POSITION_ROUNDING_M);
        assertTrue(place.stops());
        assertEquals(60.0, place.minDwellS(), 0.0, "stop_for PT60S");
        TimetablePoint end = t.points().get(1);
        assertEquals("Beta", end.station().id(), "trigram BET");
        assertEquals("B", end.platform().id(), "the way on from B at 600 m reaches Beta's part on B");
        assertTrue(end.stops(), "a train stops at the end of its path");

        TimetableTrain u = tt.trains().get(1);
        assertNull(u.characteristics().speedLimitTag());
        assertEquals(10.0, u.entrySpeedMps(), 0.0, "initial_speed, m/s");
        assertEquals(25_200.0, u.plannedEntryS(), 0.0);
        TimetablePoint beta = u.points().get(0);
        assertEquals("C", beta.platform().id(), "Beta's part on C (1700 + 800 m) is nearer than on B (1700 + 1200 m)");
        assertEquals(25_200.0 + 1800.0, beta.plannedArrivalS(), 0.0, "arrival PT30M from the start");
    }

    @Test
    void plannedTimesAreTheFastestRunWithItsSupplements() {
        Timetable tt = synthetic();
        Replication r = TimetableSimulation.of(tt).run(1L, false, true);
        assertTrue(r.complete(), r.deadlock() + " " + r.failure());
        TrainLog log = r.train("tagged");
        TimetableTrain t = log.train();
        TimetableEvent entry = log.events().get(0);
        TimetableEvent arr = event(log, TimetableEvent.Kind.ARRIVAL, "B@600");
        TimetableEvent dep = event(log, TimetableEvent.Kind.DEPARTURE, "B@600");
        TimetableEvent last = event(log, TimetableEvent.Kind.ARRIVAL, "Beta");
        // Alone, the train runs its fastest: the plan is that running time plus 10 %.
        double fastest = arr.actualS() - entry.actualS();
        assertEquals(1.10 * fastest, t.points().get(0).plannedArrivalS() - t.plannedEntryS(), 1e-6);
        // It waits for its planned departure, then runs its fastest again; the plan adds 2 min per 100 km.
        double planDep = t.points().get(0).plannedDepartureS();
        assertEquals(t.points().get(0).plannedArrivalS() + 60.0, planDep, TIME_ROUNDING_S);
        assertEquals(planDep, dep.actualS(), 0.5, "departs when planned (as the recorder sees it)");
        double metres = last.journeyM() - arr.journeyM();
        assertEquals(600.0, metres, 1e-6, "from B at 600 m to Beta at B 1200 m");
        // The fastest second run, from the planned departure: the same physics as the planner's run alone.
        double second = last.actualS() - planDep;
        assertEquals(second + 120.0 * metres / 100_000.0, t.points().get(1).plannedArrivalS() - planDep, 0.05);
        assertEquals(0.0, last.delayS(), 0.0, "early: the supplement is not driven, the train runs its fastest");
    }

    @Test
    void aTrainObeysTheLimitsOfItsTagAndDrivesWithTheModeItsTrackGives() {
        Timetable tt = synthetic();
        Replication r = TimetableSimulation.of(tt).run(1L, false, true);
        TrainLog tagged = r.train("tagged");
        double max = 0.0;
        for (int i = 0; i < tagged.sampleCount(); i++) {
            double v = tagged.sample(i)[4];
            max = Math.max(max, v);
            String track = tagged.sampleTrack(i);
            if (track.equals("B@500")) {
                assertTrue(v <= 20.0 + SPEED_ROUNDING_MPS, "S_curve_up: 20 m/s on B 500–1000 m forward, was " + v);
            }
            double offset = tagged.sample(i)[3];
            // A mode change takes effect at the next calculation (1 s, at most 25 m at 25 m/s).
            if (track.equals("A@1200") || track.equals("A@1000") && offset > 30.0) {
                assertEquals("thermal", tagged.sampleTraction(i), track + " is not electrified");
            }
            if (track.startsWith("B@") && offset > 30.0 || track.equals("A@0")) {
                assertEquals("25000V", tagged.sampleTraction(i), track);
            }
        }
        assertTrue(max <= 25.0 + SPEED_ROUNDING_MPS, "FRET: 25 m/s, was " + max);
        assertTrue(max > 24.0, "it reaches its tag's limit: " + max);
        TrainLog untagged = r.train("untagged");
        double umax = 0.0;
        for (int i = 0; i < untagged.sampleCount(); i++) {
            umax = Math.max(umax, untagged.sample(i)[4]);
            if (untagged.sampleTrack(i).equals("C") && untagged.sample(i)[3] > 40.0) {
                assertEquals("thermal", untagged.sampleTraction(i));
            }
        }
        assertTrue(umax > 26.0 && umax <= 33.34, "no tag: 40 m/s on the line, its own 33.3 m/s: " + umax);
    }

    /** small_infra's 20 OSRD trains run to their ends; the figures of each are printed for the report. */
    @Test
    void theTwentyTrainsOfSmallInfraRunToTheirEnds() {
        Infrastructure infra = DataFiles.readInfrastructure(Reference.file("osrd/infras/small_infra.json"));
        Path schedules = Reference.file("osrd/timetables/small_infra_train_schedules.json");
        Timetable tt = DataFiles.readTimetable(schedules, infra, Reference.dir("osrd"));
        assertEquals(20, tt.trains().size());
        Replication r = TimetableSimulation.of(tt).run(1L, false, true);
        assertNull(r.deadlock(), "deadlock");
        assertNull(r.failure(), "failure");
        List<String> lines = new ArrayList<>();
        lines.add(String.format(Locale.ROOT, "%-9s %-32s %8s %8s %9s %9s %8s %8s %9s", "train", "rolling stock", "entry",
                "end", "running", "at stops", "waiting", "held", "end delay"));
        for (TrainLog log : r.trains()) {
            assertTrue(log.finished(), log.train() + " reached its end");
            TimetableTrain t = log.train();
            int stops = 0;
            for (TimetablePoint p : t.points()) {
                if (p.stops()) {
                    stops++;
                    event(log, TimetableEvent.Kind.ARRIVAL, p.station().id());
                    if (p != t.points().get(t.points().size() - 1)) {
                        event(log, TimetableEvent.Kind.DEPARTURE, p.station().id());
                    }
                }
            }
            double entry = log.events().get(0).actualS();
            TimetableEvent end = log.events().get(log.events().size() - 2);
            double standing = 0.0;
            double minimum = 0.0;
            TimetableEvent arrived = null;
            for (TimetableEvent e : log.events()) {
                if (e.kind() == TimetableEvent.Kind.ARRIVAL) {
                    arrived = e;
                } else if (e.kind() == TimetableEvent.Kind.DEPARTURE) {
                    standing += e.actualS() - arrived.actualS();
                }
            }
            for (TimetablePoint p : t.points()) {
                minimum += p.stops() && p != t.points().get(t.points().size() - 1) ? p.minDwellS() : 0.0;
            }
            double held = 0.0;
            for (int i = 1; i < log.sampleCount(); i++) {
                double[] s = log.sample(i);
                boolean atStop = false;
                for (TimetableEvent e : log.events()) {
                    atStop |= e.kind() == TimetableEvent.Kind.ARRIVAL && Math.abs(e.journeyM() - s[1]) < 1.0;
                }
                if (s[4] == 0.0 && log.sample(i - 1)[4] == 0.0 && !atStop) {
                    held += s[0] - log.sample(i - 1)[0];
                }
            }
            assertTrue(stops >= 1);
            lines.add(String.format(Locale.ROOT, "%-9s %-32s %8s %8s %8.1fs %8.1fs %7.1fs %7.1fs %8.1fs", t.id(), t.type(),
                    TimetableJson.clock(entry), TimetableJson.clock(end.actualS()), end.actualS() - entry - standing,
                    standing, standing - minimum, held, end.delayS()));
        }
        Punctuality p = Punctuality.of(tt, List.of(r));
        System.out.println("small_infra, 20 OSRD trains, one run (running: moving or held on the line; at stops:"
                + " standing at stops; waiting: at stops beyond stop_for; held: standing off a stop):\n"
                + String.join("\n", lines) + "\n" + OperationsOutput.summary(tt, List.of(r), p));
    }
}
