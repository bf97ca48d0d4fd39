package org.traindyn.examples.sumo;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.PRINTED_TO_MS_S;

import org.junit.jupiter.api.Test;

/**
 * The first 20 trains of issue 11's scenario (SUMO's ICE1 one every 30 s onto a 100 km line, moving block).
 * The leader runs alone: its exit is the single train's of the full run, 1,580.178 s (as in
 * {@code bench/sumo/exit-times-moving-block.csv}). Every train leaves when its head gets to the end: a train
 * planned again at that instant (the end of its course ends a piece) used to be seen arriving only at the next
 * supervision, so that most exits fell on whole seconds (310 of 400 in the full run).
 */
class SumoLineScenarioTest {

    @Test
    void twentyTrainsLeaveInOrderEachWhenItsHeadGetsToTheEnd() {
        SumoLineScenario.Result r = SumoLineScenario.build(20, 0.0).run();
        double[] exits = r.exitTimesS();
        assertEquals(1580.178, exits[0], PRINTED_TO_MS_S, "the leader, alone on the line");
        int wholeSeconds = 0;
        for (int i = 0; i < exits.length; i++) {
            assertTrue(i == 0 || exits[i] > exits[i - 1] + 30.0, "train " + i + " leaves after the one before");
            if (Math.abs(exits[i] - Math.rint(exits[i])) < 1e-9) {
                wholeSeconds++;
            }
        }
        assertTrue(wholeSeconds <= 1, wholeSeconds + " of 20 exits on whole seconds (the supervision's times)");
        // Followers are planned about once a period (issue 11: 1.97 plans per train-step before 21 December).
        assertTrue(r.plans() < 1.1 * r.trainSteps(), r.plans() + " plans for " + r.trainSteps() + " train-steps");
    }

    /**
     * The leader, alone, at full power from rest on level track to 250 km/h, then at 250 km/h to the end. Its
     * motion has a closed form: between two points of SUMO's traction table the effort is linear in the speed and
     * the resistance is quadratic, so the equation of motion is M dv/dt = p + q v + r v² there, and the time and
     * the distance over a segment are integrals of 1/(p + q v + r v²) and v/(p + q v + r v²): logarithms, by
     * partial fractions over the quadratic's two real roots. Ours (integrated, the events located) gives
     * 1,580.1778287358 s, the closed form 1,580.1778287347 s: 1.1 ns apart.
     */
    @Test
    void theLeaderRunsAsTheClosedFormOfFullPowerOnLevelTrack() {
        // Issue 11: SUMO's ICE1 traction in kN at 0, 10, ... 250 km/h, its resistance fitted as
        // 10.7 kN + 0.1536 kN/(km/h)·v + 0.001184 kN/(km/h)²·v², 876 t with ρ 1.1.
        double[] tractionKn = {400, 394, 388, 382, 377, 372, 369, 366, 363, 361, 349, 317, 290, 268, 249, 232, 217,
            205, 193, 183, 174, 165, 158, 151, 145, 139};
        double massKg = 876_000.0 * 1.1;
        double kmh = 1.0 / 3.6;
        double a0 = 10_700.0;
        double a1 = 153.6 * 3.6;
        double a2 = 1.184 * 3.6 * 3.6;
        double timeS = 0.0;
        double distanceM = 0.0;
        for (int i = 0; i + 1 < tractionKn.length; i++) {
            double lo = 10.0 * i * kmh;
            double hi = 10.0 * (i + 1) * kmh;
            double slope = 1000.0 * (tractionKn[i + 1] - tractionKn[i]) / (hi - lo);
            double p = 1000.0 * tractionKn[i] - slope * lo - a0;
            double q = slope - a1;
            double r = -a2;
            double root = Math.sqrt(q * q - 4.0 * p * r);
            double v1 = (-q - root) / (2.0 * r);
            double v2 = (-q + root) / (2.0 * r);
            double k = massKg / (r * (v1 - v2));
            timeS += k * (Math.log(Math.abs((hi - v1) / (hi - v2))) - Math.log(Math.abs((lo - v1) / (lo - v2))));
            distanceM += k * (v1 * Math.log(Math.abs((hi - v1) / (lo - v1)))
                    - v2 * Math.log(Math.abs((hi - v2) / (lo - v2))));
        }
        double vMax = 250.0 * kmh;
        double closedForm = timeS + (SumoLineScenario.LINE_M - SumoLineScenario.ENTRY_HEAD_M - distanceM) / vMax;
        double[] exits = SumoLineScenario.build(1, 0.0).run().exitTimesS();
        assertEquals(closedForm, exits[0], 5e-9, "the leader's exit, s");
        assertEquals(1580.1778287347, closedForm, 1e-9, "the closed form itself");
    }

    /**
     * Planned in closed form, the leader runs its whole run as a few exact chains (full power through the segments of
     * its tractive-effort table up to the braking point for the end of its authority, the cruise at 250 km/h from
     * there to the next), each planned once and run exactly by the DynTrain: its exit is the closed form's
     * (1,580.1778287347 s, the test above) to rounding, and the calculations each second leave it alone between
     * its chains. A plan a chain: one at the entry, one at each braking point its authority's growth moves on (every
     * 47 s at 250 km/h), 29 in all (50 when each segment of the table was a plan of its own).
     */
    @Test
    void theLeaderPlannedInClosedFormExitsAtTheClosedFormTimeAfterAPlanAChain() {
        SumoLineScenario.Result r = SumoLineScenario.build(1, 0.0, true).run();
        System.out.printf(java.util.Locale.ROOT, "leader planned in closed form: exit %.10f s, %d plans for %d"
                + " train-steps%n", r.exitTimesS()[0], r.plans(), r.trainSteps());
        assertEquals(1580.1778287347, r.exitTimesS()[0], 1e-9, "the leader's exit, s");
        assertTrue(r.plans() <= 30, r.plans() + " plans for " + r.trainSteps() + " train-steps");
    }

    /**
     * Without the cyclic calculation, planned in closed form, with a signal every 2 km: twenty trains leave when the
     * recorded run (bench/sumo/exit-times-signals-2km.csv: RK4, 1 s steps, each second's calculation) says, within
     * that run's own integration error (2 ms: RK4 at 0.1 s steps and the closed form agree to the ms on all 400
     * trains), after a tenth of its plans. Calculated every second in closed form, the run is the same.
     */
    @Test
    void withSignalsTheTrainsRunEventDrivenAsPlannedEachSecond() throws java.io.IOException {
        SumoLineScenario.Result r = SumoLineScenario.buildEventDriven(20, 2000.0).run();
        java.util.List<String> recorded = java.nio.file.Files.readAllLines(
                java.nio.file.Paths.get("bench/sumo/exit-times-signals-2km.csv"));
        double[] exits = r.exitTimesS();
        double largest = 0.0;
        for (int i = 0; i < exits.length; i++) {
            double expected = Double.parseDouble(recorded.get(i + 1).split(",")[1]);
            largest = Math.max(largest, Math.abs(exits[i] - expected));
        }
        System.out.printf(java.util.Locale.ROOT, "event-driven, signals every 2 km, 20 trains: exits within %.4f s of"
                + " the recorded run, %d plans for %d train-steps%n", largest, r.plans(), r.trainSteps());
        assertTrue(largest <= 0.002, "exits within " + largest + " s of the recorded run");
        assertTrue(r.plans() < 0.06 * r.trainSteps(), r.plans() + " plans for " + r.trainSteps() + " train-steps");
        // The paper's way, calculated every second in closed form and supervised at events: the calculations keep
        // the whole pieces, also of a train whose stop point is for a moment the rear that has just passed its signal.
        SumoLineScenario.Result cyclic = new SumoLineScenario.Run(20, 2000.0, true, false, null, true).run();
        assertEquals(SumoLineScenario.exitLines(r), SumoLineScenario.exitLines(cyclic), "calculated every second");
        assertEquals(r.plans(), cyclic.plans(), "plans, calculated every second");
    }

    /**
     * Without the cyclic calculation, planned in closed form and supervised at events, on moving block: twenty trains
     * leave when the recorded run (bench/sumo/exit-times-moving-block.csv: RK4, 1 s steps, each second's calculation
     * and supervision) says, to the millisecond as printed there (all 400 do: {@code SumoLineScenario --event-driven
     * --check}).
     */
    @Test
    void onMovingBlockTheTrainsRunEventDrivenAsPlannedEachSecond() throws java.io.IOException {
        SumoLineScenario.Result r = SumoLineScenario.buildEventDriven(20, 0.0).run();
        assertExitsAsRecorded(r, "bench/sumo/exit-times-moving-block.csv");
    }

    /**
     * Event-driven on moving block with the followers' release rule of 5 km/h ({@code SumoLineScenario --ato 5}):
     * twenty trains leave when the recorded run of 400 (bench/sumo/exit-times-moving-block-ato.csv, supervised at
     * events) says, to the millisecond (a train's run depends only on the trains ahead), planned less often than
     * without the rule, which plans a follower behind the moving rear a period at a time (24,940 plans against
     * 34,628).
     */
    @Test
    void onMovingBlockWithTheReleaseRuleTheTrainsLeaveAsRecorded() throws java.io.IOException {
        SumoLineScenario.Result r = SumoLineScenario.buildEventDriven(20, 0.0,
                org.traindyn.units.Speed.ofKmh(5)).run();
        assertExitsAsRecorded(r, "bench/sumo/exit-times-moving-block-ato.csv");
        SumoLineScenario.Result without = SumoLineScenario.buildEventDriven(20, 0.0).run();
        System.out.printf(java.util.Locale.ROOT, "event-driven, moving block, release margin 5 km/h, 20 trains: exits"
                + " as recorded to the ms, %d plans for %d train-steps (%d without the rule)%n", r.plans(),
                r.trainSteps(), without.plans());
        assertEquals(1580.178, r.exitTimesS()[0], PRINTED_TO_MS_S, "the leader, alone on the line");
        assertTrue(r.plans() < 0.75 * without.plans(), r.plans() + " plans with the rule, " + without.plans()
                + " without");
    }

    /**
     * Event-driven on moving block with the followers planned against the motion of the train ahead over 240 s
     * ({@code SumoLineScenario --follow-ahead 240}): twenty trains leave when the recorded run of 400
     * (bench/sumo/exit-times-moving-block-following.csv) says, to the millisecond, planned a thirtieth as often as
     * a period at a time (1,163 plans against 34,628): a follower is planned again only when the train ahead changes
     * its motion, when it reaches the speed it was to hold, or when the curve ahead permits 5 km/h more. Calculated
     * every second in closed form ({@code --closed-form --at-events --follow-ahead 240}), the run is the same: the
     * same exits, the same plans.
     */
    @Test
    void onMovingBlockFollowingTheMotionAheadTheTrainsLeaveAsRecordedPlannedAThirtiethAsOften()
            throws java.io.IOException {
        SumoLineScenario.Result r = SumoLineScenario.buildEventDriven(20, 0.0).followingHorizon(240.0).run();
        java.util.List<String> lines = assertExitsAsRecorded(r, "bench/sumo/exit-times-moving-block-following.csv");
        SumoLineScenario.Result without = SumoLineScenario.buildEventDriven(20, 0.0).run();
        System.out.printf(java.util.Locale.ROOT, "event-driven, moving block, following the motion ahead (240 s),"
                + " 20 trains: exits as recorded to the ms, %d plans for %d train-steps (%d a period at a time)%n",
                r.plans(), r.trainSteps(), without.plans());
        assertEquals(1580.178, r.exitTimesS()[0], PRINTED_TO_MS_S, "the leader, alone on the line");
        assertTrue(r.plans() < without.plans() / 25, r.plans() + " plans following the motion ahead, "
                + without.plans() + " a period at a time");
        // The paper's way, calculated every second in closed form: the calculations keep the followers' pieces.
        SumoLineScenario.Result cyclic = new SumoLineScenario.Run(20, 0.0, true, false, null, true)
                .followingHorizon(240.0).run();
        assertEquals(lines, SumoLineScenario.exitLines(cyclic), "calculated every second");
        assertEquals(r.plans(), cyclic.plans(), "plans, calculated every second");
    }

    /**
     * Every train's exit line as in a recorded run's file, to the ms as printed there (a train's run depends only on
     * the trains ahead, so the first trains of a run of 400 are a shorter run's).
     *
     * @return the run's exit lines
     */
    private static java.util.List<String> assertExitsAsRecorded(SumoLineScenario.Result r, String file)
            throws java.io.IOException {
        java.util.List<String> recorded = java.nio.file.Files.readAllLines(java.nio.file.Paths.get(file));
        java.util.List<String> lines = SumoLineScenario.exitLines(r);
        for (int i = 1; i < lines.size(); i++) {
            assertEquals(recorded.get(i), lines.get(i), "train " + (i - 1) + " (train,exit_s)");
        }
        return lines;
    }
}
