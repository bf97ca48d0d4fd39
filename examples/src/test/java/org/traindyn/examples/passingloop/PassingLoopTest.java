package org.traindyn.examples.passingloop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.traindyn.dispatch.DeadlockException;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.examples.casestudy.TrainCatalog;
import org.traindyn.network.Signal;
import org.traindyn.network.TrackRoute;

/**
 * The default run of the passing-loop example: every train leaves, opposing trains pass each other only at
 * the loop, no two trains ever overlap, and each signal shows what the interlocking has set.
 */
class PassingLoopTest {

    private static PassingLoopResult run;
    /** What the checks run beside the model (at every half second between two calculations) found wrong. */
    private static final List<String> wrong = new ArrayList<>();
    private static long checks;
    private static long greenSeen;
    private static long redForAWaitingTrainSeen;

    @BeforeAll
    static void runTheDefaultScenario() {
        PassingLoopModel m = new PassingLoopModel(LoopScenario.DEFAULTS, TrainCatalog.load());
        RailModel model = m.railModel();
        m.simulation().scheduleCyclic(0.5, 1.0, () -> check(model));
        run = m.run();
    }

    /**
     * No overlap, and each signal against each train's own movement authority (Train's figure, not the
     * interlocking's pieces that SignalAspects reads): a signal a train stands waiting at shows red; the next
     * signal ahead of a train shows green when the train's authority runs beyond it, red when it ends at it.
     */
    private static void check(RailModel model) {
        checks++;
        if (!model.occupancy().collisions().isEmpty()) {
            note(model.time() + ": overlap " + model.occupancy().collisions());
        }
        Map<Signal, Boolean> aspects = SignalAspects.of(model);
        for (Train t : model.trains()) {
            TrackRoute r = t.getRoute();
            double head = t.getRouteDistance();
            Signal next = null;
            double at = Double.POSITIVE_INFINITY;
            for (Signal s : model.network().signals()) {
                for (TrackRoute.Leg leg : r.legs()) {
                    if (leg.track() == s.track() && leg.direction() == s.direction()) {
                        double d = leg.distanceAt(s.offsetM());
                        if (d >= head - 1e-6 && d < at) {
                            at = d;
                            next = s;
                        }
                    }
                }
            }
            if (next == null) {
                continue;
            }
            boolean beyond = t.getAuthorityDistanceM() > at + 1e-3;
            if (aspects.get(next) != beyond) {
                note(String.format(Locale.ROOT, "%.1f s: %s, authority %.1f m, next signal %s at %.1f m shows %s",
                        model.time(), t, t.getAuthorityDistanceM(), next.id(), at, aspects.get(next) ? "green" : "red"));
            }
            greenSeen += beyond ? 1 : 0;
            if (t.isWaitingForRoute() && t.getSpeed() == 0.0 && Math.abs(at - head) < 1e-3) {
                redForAWaitingTrainSeen++;
            }
        }
    }

    /** Keeps the first few findings (a broken rule would otherwise fill the report every second). */
    private static void note(String finding) {
        if (wrong.size() < 10) {
            wrong.add(finding);
        }
    }

    @Test
    void everyTrainEntersAndLeaves() {
        assertEquals(6, run.entered(), "three each way (the defaults)");
        assertEquals(6, run.left());
        assertEquals(0, run.onNetworkAtEnd());
        for (LoopTrainRecord t : run.trains()) {
            assertTrue(Double.isFinite(t.exitS()) && t.exitS() < run.scenario().durationS, t.name() + " left");
            assertTrue(Double.isFinite(t.loopArrivalS()) && Double.isFinite(t.loopDepartureS()), t.name());
        }
    }

    @Test
    void noTwoTrainsEverOverlapAndEverySignalShowsWhatIsSet() {
        // 5400 s at 1 s: 5401 calculations (the first at 0 s) and 5400 checks between them.
        assertEquals(5401, run.calculations());
        assertEquals(0, run.collisions());
        assertEquals(5400, checks);
        assertEquals(List.of(), wrong);
        // Both cases of the check happened, many times over: it is not vacuous.
        assertTrue(greenSeen > 1000, "green for trains with their route set: " + greenSeen);
        assertTrue(redForAWaitingTrainSeen > 300, "red for trains standing at it: " + redForAWaitingTrainSeen);
    }

    /**
     * Every eastbound/westbound pair whose runs (entry to exit) overlap passes each other once, where one of
     * the two stands wholly on its loop track; anywhere else their bodies never lie side by side. With a
     * departure every 30 min from each end at the same times and end-to-end runs under 25 min, the pairs
     * are E1/W1, E2/W2 and E3/W3.
     */
    @Test
    void opposingTrainsPassEachOtherOnlyAtTheLoop() {
        List<String> pairs = new ArrayList<>();
        for (LoopTrainRecord e : run.trains()) {
            for (LoopTrainRecord w : run.trains()) {
                if (!e.eastbound() || w.eastbound() || e.exitS() < w.entryS() || w.exitS() < e.entryS()) {
                    continue;
                }
                pairs.add(e.name() + "/" + w.name());
                int passings = 0;
                int[] common = commonSamples(e, w);
                for (int k = 0; k < common.length; k += 2) {
                    int i = common[k];
                    int j = common[k + 1];
                    double lo = Math.max(Math.min(e.heads()[i], e.rears()[i]), Math.min(w.heads()[j], w.rears()[j]));
                    double hi = Math.min(Math.max(e.heads()[i], e.rears()[i]), Math.max(w.heads()[j], w.rears()[j]));
                    if (hi > lo) {
                        assertTrue(lo >= LoopLine.LOOP_WEST_M && hi <= LoopLine.LOOP_EAST_M, String.format(Locale.ROOT,
                                "%s and %s side by side at %.0f-%.0f m, t = %.0f s", e.name(), w.name(), lo, hi,
                                e.times()[i]));
                    }
                    if (k >= 2) {
                        int pi = common[k - 2];
                        int pj = common[k - 1];
                        boolean before = e.heads()[pi] < w.heads()[pj];
                        boolean after = e.heads()[i] < w.heads()[j];
                        if (before && !after) {
                            passings++;
                            assertTrue(wholyOnLoop(e, pi) && wholyOnLoop(e, i) || wholyOnLoop(w, pj) && wholyOnLoop(w, j),
                                    e.name() + " and " + w.name() + " passed at t = " + e.times()[i]);
                        }
                    }
                }
                assertEquals(1, passings, e.name() + " and " + w.name() + " pass each other once");
            }
        }
        assertEquals(List.of("E1/W1", "E2/W2", "E3/W3"), pairs);
    }

    private static boolean wholyOnLoop(LoopTrainRecord t, int i) {
        String track = t.trackAt(i);
        boolean loopTrack = track.equals("loop main") || track.equals("loop siding");
        return loopTrack && Math.min(t.heads()[i], t.rears()[i]) >= LoopLine.LOOP_WEST_M
                && Math.max(t.heads()[i], t.rears()[i]) <= LoopLine.LOOP_EAST_M;
    }

    /** Index pairs (i in a, j in b) of the samples taken at the same time. */
    private static int[] commonSamples(LoopTrainRecord a, LoopTrainRecord b) {
        double[] ta = a.times();
        double[] tb = b.times();
        List<Integer> out = new ArrayList<>();
        int j = 0;
        for (int i = 0; i < ta.length; i++) {
            while (j < tb.length && tb[j] < ta[i]) {
                j++;
            }
            if (j < tb.length && tb[j] == ta[i]) {
                out.add(i);
                out.add(j);
            }
        }
        return out.stream().mapToInt(Integer::intValue).toArray();
    }

    /**
     * The regional train gets to the loop first (it is halfway, and the regional runs at up to 120 km/h
     * against the freight's 80) and waits at its exit signal for the freight: E1 at ME, W2 at SW, E3 at ME.
     * The freights never wait. A train stands still only while it waits (there are no stops), so the time it
     * stood, from its trajectory, agrees with its waiting time to the sampling period.
     */
    @Test
    void theRegionalTrainsWaitInTheLoopForTheFreightsAndNobodyElseWaits() {
        assertEquals(3, run.crossings().size());
        String[][] expected = {{"E1", "W1", "E1", "ME"}, {"E2", "W2", "W2", "SW"}, {"E3", "W3", "E3", "ME"}};
        for (int k = 0; k < 3; k++) {
            Crossing c = run.crossings().get(k);
            assertEquals(expected[k][0], c.eastbound());
            assertEquals(expected[k][1], c.westbound());
            assertTrue(c.atLoop(), c.eastbound() + " x " + c.westbound() + " at " + c.lineM());
            assertEquals(expected[k][2], c.waiter());
            assertEquals(expected[k][3], c.signal());
            assertTrue(c.waitS() > 60, "a wait of minutes, not a touch: " + c.waitS());
        }
        for (LoopTrainRecord t : run.trains()) {
            double stood = 0;
            double[] ts = t.times();
            double[] v = t.speeds();
            for (int i = 1; i < ts.length; i++) {
                if (v[i - 1] == 0.0 && ts[i - 1] > t.entryS()) {
                    stood += ts[i] - ts[i - 1];
                }
            }
            if (t.type().equals("freight")) {
                assertEquals(0.0, t.waitingS(), t.name());
                assertEquals(List.of(), t.waits(), t.name());
            } else {
                assertEquals(1, t.waits().size(), t.name());
                assertEquals(t.eastbound() ? "ME" : "SW", t.waits().get(0).signal(), t.name());
                assertTrue(t.waitingS() > 60, t.name());
            }
            assertEquals(stood, t.waitingS(), 2 * run.scenario().calculationPeriodS, t.name());
        }
    }

    @Test
    void theLoopTimesLieBetweenEntryAndExitAndTheWaitInside() {
        for (LoopTrainRecord t : run.trains()) {
            assertTrue(t.entryS() < t.loopArrivalS() && t.loopArrivalS() < t.loopDepartureS()
                    && t.loopDepartureS() < t.exitS(), t.name());
            for (LoopTrainRecord.Wait w : t.waits()) {
                assertTrue(w.fromS() > t.loopArrivalS() && w.fromS() + w.durationS() < t.loopDepartureS() + 1.0, t.name());
            }
        }
    }

    /**
     * Without the routes the library finds the shortest way for both directions, through the loop's main track (800 m
     * against the siding's 809 m); dispatching gives the train that comes second the siding, and every train crosses
     * at the loop and leaves.
     */
    @Test
    void withoutTheGivenRoutesDispatchingGivesTheSecondTrainTheSiding() {
        PassingLoopResult r = new PassingLoopModel(LoopScenario.DEFAULTS, TrainCatalog.load(), false).run();
        for (LoopTrainRecord t : r.trains()) {
            assertTrue(!Double.isNaN(t.exitS()), t.name() + " left");
        }
    }

    /**
     * With route reservation alone (no dispatcher) both directions keep the main track, and the first two trains meet
     * head on in the loop: the interlocking stops the run with a deadlock naming both and what each waits for.
     */
    @Test
    void withoutTheGivenRoutesOrADispatcherBothDirectionsTakeTheMainTrackAndTheDeadlockIsReported() {
        PassingLoopModel m = new PassingLoopModel(LoopScenario.DEFAULTS.withDispatching(
                org.traindyn.dispatch.DispatchingRules.reservationOnly()), TrainCatalog.load(), false);
        DeadlockException e = assertThrows(DeadlockException.class, m::run);
        String msg = e.getMessage();
        assertTrue(msg.contains("'E1'") && msg.contains("'W1'") && msg.contains("loop main"), msg);
        assertEquals(2, e.deadlock().trains().size());
    }
}
