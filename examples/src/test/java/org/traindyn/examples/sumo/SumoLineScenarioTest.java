package org.traindyn.examples.sumo;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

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
        assertEquals(1580.178, exits[0], 5e-4, "the leader, alone on the line");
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
}
