package org.traindyn.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.FORCE_ROUNDING_N;

import org.junit.jupiter.api.Test;

/** A tabulated resistance is linear between its points and holds its end values beyond them, as SUMO's lookup. */
class TabulatedResistanceTest {

    // SUMO's ICE1 resistance from 0 to 30 km/h (traintypes.txt): 10.7, 12.3, 14.3, 16.6 kN
    private final TabulatedResistance ice1 = TabulatedResistance.ofKmhKilonewtons(new double[] {0, 10, 20, 30},
            new double[] {10.7, 12.3, 14.3, 16.6});

    @Test
    void isLinearBetweenPoints() {
        assertEquals(10_700.0, ice1.forceN(0.0), FORCE_ROUNDING_N);
        assertEquals(12_300.0, ice1.forceN(10 / 3.6), FORCE_ROUNDING_N);
        // 15 km/h: halfway between 12.3 and 14.3 kN
        assertEquals(13_300.0, ice1.forceN(15 / 3.6), FORCE_ROUNDING_N);
        assertEquals(12_300.0 + 0.25 * 2_000.0, ice1.forceN(12.5 / 3.6), FORCE_ROUNDING_N);
    }

    @Test
    void holdsTheLastValueAboveTheTableAsSumoDoes() {
        // MSCFModel_Rail::getInterpolatedValueFromLookUpMap returns the last value above the top speed
        assertEquals(16_600.0, ice1.forceN(30 / 3.6), FORCE_ROUNDING_N);
        assertEquals(16_600.0, ice1.forceN(100.0), FORCE_ROUNDING_N);
    }

    @Test
    void isNoQuadraticAndRefusesBadTables() {
        assertNull(ice1.davisCoefficients(), "a table is no Davis polynomial");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> TabulatedResistance.ofKmhKilonewtons(new double[] {0, 10, 10}, new double[] {1, 2, 3}));
        assertTrue(e.getMessage().contains("resistance table speeds must increase strictly"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class,
                () -> TabulatedResistance.ofKmhKilonewtons(new double[] {0, 10}, new double[] {1, -2}));
        assertTrue(e.getMessage().contains("resistance[1].force"), e.getMessage());
    }

    @Test
    void addsToOtherResistances() {
        VehicleResistance sum = ice1.plus(new DavisResistance(1000.0, 0.0, 0.0));
        assertEquals(14_300.0, sum.forceN(15 / 3.6), FORCE_ROUNDING_N);
    }
}
