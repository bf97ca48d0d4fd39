package org.traindyn.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Refusals.assertRefused;

import org.junit.jupiter.api.Test;

/** A physical range describes itself in its units, in any other unit, and in its refusals. */
class PhysicalRangeTest {

    @Test
    void rangesDescribeThemselvesInTheirUnits() {
        assertEquals("between 100 kg and 100000000 kg", PhysicalRange.TRAIN_MASS_KG.toString());
        assertEquals("between 0.1 t and 100000 t", PhysicalRange.TRAIN_MASS_KG.describe(1000.0, "t"));
        assertEquals("between 0.277777777778 m/s and 166.666666667 m/s", PhysicalRange.SPEED_LIMIT_KMH.describe(3.6, "m/s"));
        assertEquals("must be between 1 and 2, was 3.0", PhysicalRange.ROTATING_MASS_FACTOR.refusal(3.0, 1.0, ""));
        assertTrue(PhysicalRange.SPEED_LIMIT_KMH.contains(600.0));
        assertTrue(!PhysicalRange.SPEED_LIMIT_KMH.contains(Double.NaN) && !PhysicalRange.SPEED_LIMIT_KMH.contains(601.0));
        assertRefused(() -> PhysicalRange.of("s", 2, 1), "min <= max");
    }
}
