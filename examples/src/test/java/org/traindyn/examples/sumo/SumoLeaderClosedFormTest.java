package org.traindyn.examples.sumo;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.motion.MotionLaw;
import org.traindyn.physics.motion.MotionPiece;
import org.traindyn.physics.motion.TrainMotionLaws;

/**
 * The leader of the SUMO scenario (SUMO's ICE1 alone on the 100 km line) by the library's closed-form pieces:
 * full power from rest on level track, one piece per segment of the traction table, each to the next table
 * point, then 250 km/h to the end. The same analytic exit as {@code SumoLineScenarioTest}'s inline partial
 * fractions, 1,580.1778287347 s, now from {@link TrainMotionLaws} and {@link MotionPiece}.
 */
class SumoLeaderClosedFormTest {

    @Test
    void theLeadersExitFollowsFromTheClosedFormPiecesOfItsTable() {
        TrainCharacteristics ice1 = SumoLineScenario.ice1();
        TrainMotionLaws laws = TrainMotionLaws.of(ice1);
        double timeS = 0.0;
        double distanceM = 0.0;
        double v = 0.0;
        int pieces = 0;
        while (v < ice1.maxSpeedMps()) {
            MotionLaw law = laws.fullPower(0.0, v);
            MotionPiece piece = law.from(v);
            double top = Math.min(law.highSpeedMps(), ice1.maxSpeedMps());
            timeS += piece.timeToSpeedS(top);
            distanceM += piece.distanceToSpeedM(top);
            v = top;
            pieces++;
        }
        double exit = timeS + (SumoLineScenario.LINE_M - SumoLineScenario.ENTRY_HEAD_M - distanceM) / v;
        System.out.printf(Locale.ROOT, "SUMO leader by %d closed-form pieces: 250 km/h after %.10f s and %.6f m, exit"
                + " %.10f s%n", pieces, timeS, distanceM, exit);
        assertEquals(25, pieces, "one piece per segment of the table, 0 to 250 km/h");
        assertEquals(1580.1778287347, exit, 1e-9, "the analytic exit");
        double[] simulated = SumoLineScenario.build(1, 0.0).run().exitTimesS();
        assertEquals(exit, simulated[0], 5e-9, "the simulation's exit");
    }
}
