package org.traindyn.driving;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.traindyn.runtime.RandomRuns;
import org.traindyn.testing.RegressionSeeds;

/**
 * Braking along a limit's curve: a train commits to a curve only near it, a train put back on a curve stays on it
 * where the curve rises along the line (brakes weaker than the fall), meets its target speed once, runs a curve
 * settled at an unstable balance in one piece, and a curve to a halt keeps its accuracy where the brakes barely beat
 * the fall. The cases are the random suite's ({@link RandomRuns}), from the seeds file ({@link RegressionSeeds}).
 */
class BrakingTest {

    /**
     * Found by the long run of seeds 1-402,084 at commit 1f0bd91 (fixed in 79a9059): Davis resistance with a
     * negative linear term on a −14.8 ‰ fall, the brakes beating the fall only below 0.0186 m/s (seed 300093): a
     * train far below that braking curve (half its speed) stayed committed to it, since braking on would meet the
     * target within the distance band, and halted 2.5 km short of its stop. A commitment now also needs the speed
     * within 1 % of the curve's.
     */
    @Test
    void aTrainFarBelowItsBrakingCurveIsNotHeldToIt(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by the long run of seeds 1-402,084 at commit 1f0bd91 (fixed in 770aaad): braking along a curve where the
     * brakes are weaker than the fall, a step put back on the curve landed above it again, the curve rising along
     * the line: 32981 (5.5e-4 m/s above it after each 10 s step of Euler), 50319, 103538, 182000, 199864, 200092,
     * 308493, 320084. A braking step is now put where the curve is after the correction.
     */
    @Test
    void aTrainPutBackOnABrakingCurveThatRisesAlongTheLineStaysOnIt(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by a long run of the random suite (fixed in 1f0bd91): brakes weaker than the fall, a train at the target
     * speed on its braking curve met that speed again after every femtosecond until the leg's cap of 2·10^7 pieces
     * (seed 35166). Braking for a lower limit where the speed rises along the curve does not end on meeting the
     * target speed from below.
     */
    @Test
    void aTrainAtItsTargetSpeedOnARisingBrakingCurveMeetsThatSpeedOnce(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }

    /**
     * Found by a long run of the random suite, of 10^6 cases (fixed in bdeace6 and 513bb19): a 676 kg vehicle
     * with 11.7 N of brakes on −13 ‰, its Davis B negative (−949 N/(m/s)), braking for a stop 20 km ahead (seed
     * 594001, RK4, point mass, 1 s). Its braking curve settles at the 4.9 mm/s at which the brakes balance the fall;
     * there the resistance falls as the speed rises, so the balance is unstable: integrated, the train dropped below
     * the curve, accelerated back to it and braked again (205,629 pieces more than a step each, 4·10^6 samples). Now
     * full braking at that speed runs in one piece to where the curve leaves it (the checker: the brakes balance at
     * both ends of a piece braking at constant speed). Its braking curve, under the grid's stiffness rule, stayed at
     * the 1 mm floor for kilometres, more than the curve's cap of points: where it has settled it now takes full grid
     * steps, E unchanged (BrakingCurve). 512 samples now, 4,003,886 before.
     */
    @Test
    void brakingAlongACurveSettledAtAnUnstableBalanceIsOnePiece(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.Report r = RandomRuns.assertKept(kept);
            assertTrue(r.samples < 1000, kept + ": " + r.samples + " samples");
        }
    }

    /**
     * Found by a later long run of the random suite (fixed in 3864e91): a braking curve to a halt whose brakes
     * barely beat the fall (2.3e-5 m/s² at rest), integrated on a grid no finer than 1 mm where E grows with d²:
     * 6e-5 of the speed off at 0.1 mm/s (seed 171218). The bending rule may refine the grid to 0.1 µm where E is
     * tiny.
     */
    @Test
    void aBrakingCurveToAHaltWhoseBrakesBarelyBeatTheFallKeepsItsSpeed(TestInfo test) {
        for (RegressionSeeds.Seed kept : RegressionSeeds.coveredBy(test)) {
            RandomRuns.assertKept(kept);
        }
    }
}
