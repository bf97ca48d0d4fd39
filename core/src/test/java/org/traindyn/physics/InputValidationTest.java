package org.traindyn.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.traindyn.testing.Refusals.assertRefused;
import static org.traindyn.testing.Tolerances.EXACT;

import org.junit.jupiter.api.Test;

/**
 * Impossible physics data is refused at construction with an {@link IllegalArgumentException}
 * whose message names the field and shows the offending value (DESIGN.md §6.1).
 */
class InputValidationTest {

    private static TabulatedTractiveEffort table(double[] v, double[] f) {
        return TabulatedTractiveEffort.ofMpsNewtons(v, f);
    }

    @Test
    void emptyTractiveEffortTableIsRefused() {
        assertRefused(() -> table(new double[0], new double[0]), "tractiveEffort", "at least one point");
        assertRefused(() -> table(null, null), "tractiveEffort", "at least one point");
    }

    @Test
    void unsortedTractiveEffortTableIsRefused() {
        assertRefused(() -> table(new double[] {0, 10, 5}, new double[] {3e5, 2e5, 1e5}),
                "tractiveEffort", "point 2", "5.0 m/s", "10.0 m/s");
        assertRefused(() -> table(new double[] {0, 10, 10}, new double[] {3e5, 2e5, 1e5}),
                "tractiveEffort", "increase strictly", "10.0 m/s");
    }

    @Test
    void negativeOrNanTractiveEffortEntriesAreRefused() {
        assertRefused(() -> table(new double[] {0, 10}, new double[] {3e5, -5}), "tractiveEffort[1].force (N)", "-5.0");
        assertRefused(() -> table(new double[] {-1, 10}, new double[] {3e5, 2e5}), "tractiveEffort[0].speed (m/s)",
                "-1.0");
        assertRefused(() -> table(new double[] {0, Double.NaN}, new double[] {3e5, 2e5}),
                "tractiveEffort[1].speed (m/s)", "NaN");
        assertRefused(() -> table(new double[] {0, 10}, new double[] {Double.NaN, 2e5}),
                "tractiveEffort[0].force (N)", "NaN");
        assertRefused(() -> table(new double[] {0, 10}, new double[] {3e5}), "tractiveEffort", "2 speeds", "1 forces");
        assertRefused(() -> TabulatedTractiveEffort.ofKmhKilonewtons(new double[] {0, 50}, new double[] {300, -1}),
                "tractiveEffort[1].force (N)", "-1000.0");
    }

    @Test
    void curveRadiusAtOrBelowTheFormulasBIsRefused() {
        // Röckl standard gauge: below 300 m the formula is 500/(R − 30), so b = 30 m.
        assertRefused(() -> TrackProfile.builder().curve(0, 100, 30), "curve radius", "30.0 m");
        assertRefused(() -> TrackProfile.builder().curve(0, 100, 25), "curve radius", "25.0 m");
        assertRefused(() -> TrackProfile.builder().curve(0, 100, Double.NaN), "curve radius", "NaN");
        assertRefused(() -> TrackProfile.builder().curve(0, 100, Double.POSITIVE_INFINITY), "curve radius", "Infinity");
        // A single formula 650/(R − 55) for every radius has b = 55 m.
        TrackProfile.Builder wide = TrackProfile.builder(RocklCurveResistance.of(650, 55));
        assertRefused(() -> wide.curve(0, 100, 55), "curve radius", "55.0 m");
        assertRefused(() -> RocklCurveResistance.of(650, 55).specificResistance(40), "curve radius", "40.0 m");
        // 55 m is above the standard-gauge formula's b = 30 m, so it is allowed there: 500/(55 − 30).
        assertEquals(20.0, RocklCurveResistance.standardGauge().specificResistance(55), EXACT);
    }

    @Test
    void badCurveFormulaCoefficientsAreRefused() {
        assertRefused(() -> RocklCurveResistance.of(Double.NaN, 55), "curve formula a", "NaN");
        assertRefused(() -> RocklCurveResistance.of(650, -1), "curve formula b", "-1.0");
        assertRefused(() -> RocklCurveResistance.of(650, 55, 500, 30, 50), "threshold radius", "50.0");
    }

    @Test
    void nanGradientAndStretchBoundsAreRefused() {
        assertRefused(() -> TrackProfile.builder().gradient(0, 100, Double.NaN), "gradient (permille)", "NaN");
        assertRefused(() -> TrackProfile.builder().gradient(Double.NaN, 100, 5), "stretch start (m)", "NaN");
        assertRefused(() -> TrackProfile.builder().gradient(0, Double.NaN, 5), "stretch end (m)", "NaN");
        assertRefused(() -> TrackProfile.builder().gradient(100, 100, 5), "stretch end", "100.0 m");
        assertRefused(() -> TrackProfile.level().resistance(MassModel.HOMOGENEOUS_STRIP, Double.NaN),
                "train length (m)", "NaN");
    }

    @Test
    void nanOrNegativeDavisCoefficientsAreRefused() {
        assertRefused(() -> new DavisResistance(Double.NaN, 0, 0), "davis A (N)", "NaN");
        assertRefused(() -> new DavisResistance(0, Double.NaN, 0), "davis B (N*s/m)", "NaN");
        assertRefused(() -> new DavisResistance(0, 0, Double.NaN), "davis C (N*s^2/m^2)", "NaN");
        assertRefused(() -> new DavisResistance(-1, 0, 0), "davis A (N)", "-1.0");
        assertRefused(() -> new DavisResistance(0, 0, -2), "davis C (N*s^2/m^2)", "-2.0");
    }

    @Test
    void badBrakingIsRefused() {
        assertRefused(() -> BrakingModel.constantDeceleration(0), "braking deceleration (m/s^2)", "0.0");
        assertRefused(() -> BrakingModel.constantDeceleration(Double.NaN), "braking deceleration (m/s^2)", "NaN");
        assertRefused(() -> BrakingModel.constantForce(-1), "braking force (N)", "-1.0");
    }
}
