package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

/**
 * A chain of closed-form parts (what the dynamics gives a host for a whole piece of full power): each time and
 * distance answered by the part it falls in, the parts joined where they meet, the end speed held after the end.
 * The reference is the parts themselves, evaluated by hand at their own times.
 */
class MotionChainTest {

    /** Full power below and above a table point at 20 m/s (two laws meeting there), then a cruise at 30 m/s. */
    private static final MotionLaw LOW = MotionLaw.of(0.6, -0.004, -2.0e-4);
    private static final MotionLaw HIGH = MotionLaw.of(0.9, -0.020, -1.0e-4);

    @Test
    void eachTimeAndDistanceIsThePartsOwnAndTheEndSpeedIsHeldAfterTheEnd() {
        MotionPiece first = LOW.from(5.0);
        double t1 = first.timeToSpeedS(20.0);
        double s1 = first.distanceToSpeedM(20.0);
        MotionPiece second = HIGH.from(20.0);
        double t2 = second.timeToSpeedS(30.0);
        double s2 = second.distanceToSpeedM(30.0);
        MotionPiece cruise = MotionLaw.holding().from(30.0);
        // Origins as a drive gives them: 100 s and 2,000 m into the run.
        MotionChain chain = MotionChain.of(new MotionPiece[] {first, second, cruise},
                new double[] {100.0, 100.0 + t1, 100.0 + t1 + t2}, new double[] {2000.0, 2000.0 + s1, 2000.0 + s1 + s2},
                new double[] {t1, t2, 10.0}, 3);
        assertEquals(3, chain.parts());
        assertEquals(t1 + t2 + 10.0, chain.durationS(), 1e-12);
        assertEquals(s1 + s2 + 300.0, chain.lengthM(), 1e-9);
        assertEquals(30.0, chain.endSpeedMps(), 1e-12);
        for (double f : new double[] {0.1, 0.5, 0.9}) {
            double t = f * t1;
            assertEquals(first.distanceAtM(t), chain.distanceAtM(t), 0.0, "first part at " + t);
            assertEquals(first.speedAtMps(t), chain.speedAtMps(t), 0.0);
            assertEquals(first.accelerationAtMps2(t), chain.accelerationAtMps2(t), 0.0);
            double u = t1 + f * t2;
            assertEquals(s1 + second.distanceAtM(u - t1), chain.distanceAtM(u), 1e-9, "second part at " + u);
            assertEquals(second.speedAtMps(u - t1), chain.speedAtMps(u), 1e-12);
        }
        // Joined where the parts meet: the first part's end is the second's start.
        assertEquals(20.0, chain.speedAtMps(t1), 1e-12);
        assertEquals(s1, chain.distanceAtM(t1), 1e-9);
        // After the end, the end speed held.
        assertEquals(30.0, chain.speedAtMps(chain.durationS() + 5.0), 0.0);
        assertEquals(chain.lengthM() + 150.0, chain.distanceAtM(chain.durationS() + 5.0), 1e-9);
        assertEquals(0.0, chain.accelerationAtMps2(chain.durationS() + 5.0), 0.0);
    }

    @Test
    void theTimeAtADistanceInvertsTheDistanceAtATimeAcrossEveryPart() {
        MotionPiece first = LOW.from(0.0);
        double t1 = first.timeToSpeedS(20.0);
        MotionPiece second = HIGH.from(20.0);
        double t2 = second.timeToSpeedS(30.0);
        MotionChain chain = MotionChain.of(new MotionPiece[] {first, second}, new double[] {0.0, t1},
                new double[] {0.0, first.distanceToSpeedM(20.0)}, new double[] {t1, t2}, 2);
        double end = chain.durationS();
        for (int k = 1; k < 40; k++) {
            double t = end * k / 40.0;
            double s = chain.distanceAtM(t);
            // As exact as the part's own t(s): a few ulps of the distance, as a time.
            assertEquals(t, chain.timeToDistanceS(s), 64 * Math.ulp(s) / chain.speedAtMps(t), "at " + t + " s");
        }
        assertEquals(end + 10.0, chain.timeToDistanceS(chain.lengthM() + 300.0), 1e-9, "beyond the end, at 30 m/s");
    }

    @Test
    void aChainEndingAtRestNeverGetsFurther() {
        MotionPiece braking = MotionLaw.constantAcceleration(-0.5).from(10.0);
        MotionChain chain = MotionChain.of(new MotionPiece[] {braking}, new double[] {0.0}, new double[] {0.0},
                new double[] {20.0}, 1);
        assertEquals(100.0, chain.lengthM(), 1e-9);
        assertEquals(0.0, chain.endSpeedMps(), 0.0);
        assertEquals(20.0, chain.timeToDistanceS(100.0), 1e-9);
        assertEquals(Double.POSITIVE_INFINITY, chain.timeToDistanceS(100.5));
    }

    @Test
    void aChainWithoutPartsOrWithABadDurationIsRefused() {
        MotionPiece p = MotionLaw.holding().from(10.0);
        assertThrows(IllegalArgumentException.class, () -> MotionChain.of(new MotionPiece[0], new double[0],
                new double[0], new double[0], 0));
        assertThrows(IllegalArgumentException.class, () -> MotionChain.of(new MotionPiece[] {p}, new double[] {0.0},
                new double[] {0.0}, new double[] {Double.NaN}, 1));
        assertThrows(IllegalArgumentException.class, () -> MotionChain.of(new MotionPiece[] {p}, new double[] {0.0},
                new double[] {0.0}, new double[] {-1.0}, 1));
    }
}
