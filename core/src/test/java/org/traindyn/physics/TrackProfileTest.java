package org.traindyn.physics;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.traindyn.testing.Tolerances.EXACT;

import org.junit.jupiter.api.Test;

/** Track resistance against the formulas of DESIGN.md §2 (paper eqs. 14–15, Röckl, tunnel figures). */
class TrackProfileTest {

    private static double pointMass(TrackProfile profile, double headM) {
        return profile.resistance(MassModel.POINT_MASS, 200.0).specificResistance(headM);
    }

    @Test
    void wideCurveFollowsRockl650OverRMinus55() {
        TrackProfile p = TrackProfile.builder().curve(0, 1000, 500).build();
        // Röckl, R ≥ 300 m: o = 650/(R − 55) N/kN.
        assertEquals(650.0 / (500.0 - 55.0), pointMass(p, 500), EXACT);
        double[] parts = new double[3];
        p.resistance(MassModel.POINT_MASS, 200.0).components(500, parts);
        assertArrayEquals(new double[] {0.0, 650.0 / 445.0, 0.0}, parts, EXACT);
    }

    @Test
    void tightCurveFollowsRockl500OverRMinus30() {
        TrackProfile p = TrackProfile.builder().curve(0, 1000, 250).build();
        // Röckl, R < 300 m: o = 500/(R − 30) N/kN.
        assertEquals(500.0 / (250.0 - 30.0), pointMass(p, 500), EXACT);
    }

    @Test
    void radiusOf300mTakesTheWideFormula() {
        // DESIGN.md §2: 650/(R − 55) "for R ≥ 300 m", so 300 m itself is wide.
        assertEquals(650.0 / 245.0, RocklCurveResistance.standardGauge().specificResistance(300), EXACT);
        assertEquals(500.0 / 269.0, RocklCurveResistance.standardGauge().specificResistance(299), EXACT);
    }

    @Test
    void climbOf10PermilleResists10NPerKn() {
        // Paper eq. 14: a gradient of i ‰ gives o = i N/kN.
        assertEquals(10.0, pointMass(TrackProfile.builder().gradient(0, 1000, 10).build(), 500), EXACT);
        assertEquals(-10.0, pointMass(TrackProfile.builder().gradient(0, 1000, -10).build(), 500), EXACT);
    }

    @Test
    void tunnelsAdd2NPerKnSingleTrackAnd1DoubleTrack() {
        assertEquals(2.0, pointMass(TrackProfile.builder().tunnel(0, 1000, TunnelType.SINGLE_TRACK).build(), 500), EXACT);
        assertEquals(1.0, pointMass(TrackProfile.builder().tunnel(0, 1000, TunnelType.DOUBLE_TRACK).build(), 500), EXACT);
    }

    @Test
    void partsOnOneStretchAddUpAndOpenLineIsZero() {
        TrackProfile p = TrackProfile.builder().gradient(0, 1000, 10).curve(200, 800, 500)
                .tunnel(400, 600, TunnelType.SINGLE_TRACK).build();
        assertEquals(10.0 + 650.0 / 445.0 + 2.0, pointMass(p, 500), EXACT);
        assertEquals(10.0 + 650.0 / 445.0, pointMass(p, 300), EXACT);
        assertEquals(10.0, pointMass(p, 100), EXACT);
        assertEquals(0.0, pointMass(p, -1), EXACT);
        assertEquals(0.0, pointMass(p, 1000), EXACT);
        assertEquals(0.0, pointMass(p, 5000), EXACT);
    }

    @Test
    void homogeneousStripAveragesOverTheTrainsLength() {
        TrackProfile p = TrackProfile.builder().gradient(1000, 2000, 10).build();
        TrackResistance strip = p.resistance(MassModel.HOMOGENEOUS_STRIP, 200.0);
        // Mean gradient under a 200 m train: (metres on the 10 ‰ stretch / 200) · 10 N/kN.
        assertEquals(5.0, strip.specificResistance(1100), EXACT, "half on the climb, head first");
        assertEquals(2.5, strip.specificResistance(1050), EXACT, "a quarter on the climb");
        assertEquals(10.0, strip.specificResistance(1500), EXACT, "wholly on the climb");
        assertEquals(5.0, strip.specificResistance(2100), EXACT, "half off the climb, tail last");
        assertEquals(0.0, strip.specificResistance(2300), EXACT, "clear of it");
        double[] parts = new double[3];
        strip.components(1100, parts);
        assertArrayEquals(new double[] {5.0, 0.0, 0.0}, parts, EXACT);
        // The paper's point mass feels the whole gradient as soon as the head is on it.
        assertEquals(10.0, p.resistance(MassModel.POINT_MASS, 200.0).specificResistance(1100), EXACT);
    }

    @Test
    void stripViewGivesTheSameAnswerWhicheverWayItIsQueried() {
        // The views remember the last interval as a hint; a jump backwards must not confuse them.
        TrackProfile p = TrackProfile.builder().gradient(0, 100, 4).gradient(100, 300, -6).curve(250, 900, 400).build();
        TrackResistance strip = p.resistance(MassModel.HOMOGENEOUS_STRIP, 150.0);
        double forward = strip.specificResistance(700);
        strip.specificResistance(120);
        strip.specificResistance(5000);
        assertEquals(forward, strip.specificResistance(700), EXACT);
        // Head at 700 m, tail at 550 m: only the curve is under the train.
        assertEquals(650.0 / 345.0, forward, EXACT);
    }

    @Test
    void aProfileWithNoStretchIsTheLevelOneSharedByEveryTrain() {
        TrackProfile none = TrackProfile.builder().build();
        assertSame(TrackProfile.level(), none);
        assertEquals(0, none.breakpointsM().length);
        assertEquals(0.0, none.resistance(MassModel.POINT_MASS, 200.0).specificResistance(1234.5), EXACT);
    }
}
