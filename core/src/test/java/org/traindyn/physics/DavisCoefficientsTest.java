package org.traindyn.physics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.traindyn.testing.Tolerances.FORCE_ROUNDING_N;
import static org.traindyn.testing.Tolerances.RELATIVE_ROUNDING;

import org.junit.jupiter.api.Test;

/** Every standard resistance form is a quadratic in speed; its Davis coefficients must give the same force. */
class DavisCoefficientsTest {

    private static void assertSameForce(VehicleResistance r) {
        double[] c = r.davisCoefficients();
        for (double v = 0.0; v <= 90.0; v += 7.5) {
            double expected = r.forceN(v);
            assertEquals(expected, c[0] + c[1] * v + c[2] * v * v, RELATIVE_ROUNDING * Math.max(1.0, expected),
                    r + " at " + v);
        }
    }

    @Test
    void eachModelsCoefficientsReproduceItsForce() {
        assertSameForce(new DavisResistance(5525.0, 244.8, 13.2192));
        assertSameForce(new SpecificQuadraticResistance(850_000, 1.5, 0.01, 0.0004));
        assertSameForce(new WendeTractionUnitResistance(45_333, 22_667, 3.0, 1.4, 3.9));
        assertSameForce(new StrahlFreightWagonResistance(840_000, 1.4, 3.9));
        assertSameForce(new SauthoffPassengerCarResistance(358_000, 2.0, 0.715, 3.64));
        assertSameForce(new CombinedResistance(new WendeTractionUnitResistance(80_000, 0, 2.2, 0, 10),
                new StrahlFreightWagonResistance(840_000, 1.4, 3.9)));
    }

    @Test
    void aSumWithANonQuadraticPartIsEvaluatedPartByPart() {
        VehicleResistance cubic = v -> 1000 + v * v * v;
        CombinedResistance sum = new CombinedResistance(new DavisResistance(10, 1, 0.1), cubic);
        assertNull(sum.davisCoefficients());
        assertEquals(10 + 20 + 40 + 1000 + 8000, sum.forceN(20.0), FORCE_ROUNDING_N);
    }
}
