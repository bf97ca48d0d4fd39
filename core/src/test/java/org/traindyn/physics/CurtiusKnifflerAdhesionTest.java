package org.traindyn.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.traindyn.testing.Tolerances.FORCE_N;

import org.junit.jupiter.api.Test;

/** The Curtius–Kniffler cap μ(v) = 0.161 + 7.5/(v + 44), v in km/h (Wende 2003), against values worked out by hand. */
class CurtiusKnifflerAdhesionTest {

    @Test
    void theCoefficientIsCurtiusAndKnifflersFormula() {
        // 0.161 + 7.5/44 = 0.331455; 0.161 + 7.5/94 = 0.240787; 0.161 + 7.5/144 = 0.213083
        assertEquals(0.33145454545454545, CurtiusKnifflerAdhesion.adhesionCoefficient(0.0), 1e-15);
        assertEquals(0.2407872340425532, CurtiusKnifflerAdhesion.adhesionCoefficient(50 / 3.6), 1e-15);
        assertEquals(0.21308333333333335, CurtiusKnifflerAdhesion.adhesionCoefficient(100 / 3.6), 1e-15);
    }

    @Test
    void itCapsTractionWhereAdhesionIsLowerAndOnlyThere() {
        // An 84 t locomotive: the adhesion limit μ·m·g is 273,038.5 N at rest, 198,350.6 N at 50 km/h,
        // 175,529.2 N at 100 km/h and 164,471.5 N at 150 km/h; its motors give 300 kN falling linearly to 150 kN.
        TractiveEffort motors = TabulatedTractiveEffort.ofKmhKilonewtons(new double[] {0, 150}, new double[] {300, 150});
        CurtiusKnifflerAdhesion capped = new CurtiusKnifflerAdhesion(motors, 84_000);
        assertEquals(273_038.5323272727, capped.maxForceN(0.0), FORCE_N, "adhesion limits at rest");
        assertEquals(198_350.55481276594, capped.maxForceN(50 / 3.6), FORCE_N, "and at 50 km/h (motors: 250 kN)");
        assertEquals(175_529.22835, capped.maxForceN(100 / 3.6), FORCE_N, "and at 100 km/h (motors: 200 kN)");
        assertEquals(150_000.0, capped.maxForceN(150 / 3.6), FORCE_N, "the motors limit at 150 km/h (adhesion 164 kN)");
        assertThrows(IllegalArgumentException.class, () -> new CurtiusKnifflerAdhesion(motors, 0.0));
    }
}
