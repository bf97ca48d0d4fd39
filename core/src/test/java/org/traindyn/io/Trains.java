package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.MASS_ROUNDING_KG;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.RELATIVE_ROUNDING;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;

import java.nio.file.Path;
import java.nio.file.Paths;
import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;

/** Comparisons of trains read from different files. */
final class Trains {

    private Trains() {
    }

    static Path example(String name) {
        return Paths.get("examples/data").resolve(name).toAbsolutePath();
    }

    /** Same numbers to a relative 1e-9: masses, ρ, length, limits, braking and the forces over the speed range. */
    static void assertSameTrain(TrainCharacteristics a, TrainCharacteristics b) {
        assertEquals(a.name(), b.name());
        assertEquals(a.massKg(), b.massKg(), RELATIVE_ROUNDING * a.massKg());
        assertEquals(a.rotatingMassFactor(), b.rotatingMassFactor(), EXACT);
        assertEquals(a.lengthM(), b.lengthM(), POSITION_ROUNDING_M);
        assertEquals(a.maxSpeedMps(), b.maxSpeedMps(), SPEED_ROUNDING_MPS);
        assertEquals(a.vehicles().size(), b.vehicles().size());
        for (int i = 0; i < a.vehicles().size(); i++) {
            Vehicle va = a.vehicles().get(i);
            Vehicle vb = b.vehicles().get(i);
            assertEquals(va.name(), vb.name());
            assertEquals(va.isTractionUnit(), vb.isTractionUnit());
            assertEquals(va.emptyMassKg(), vb.emptyMassKg(), MASS_ROUNDING_KG);
            assertEquals(va.loadKg(), vb.loadKg(), MASS_ROUNDING_KG);
            assertEquals(va.rotatingMassFactor(), vb.rotatingMassFactor(), EXACT);
            assertEquals(va.lengthM(), vb.lengthM(), EXACT);
        }
        for (double v = 0.0; v <= a.maxSpeedMps() + 5.0; v += 0.37) {
            double ra = a.vehicleResistance().forceN(v);
            assertEquals(ra, b.vehicleResistance().forceN(v), RELATIVE_ROUNDING * Math.max(1.0, ra),
                    "resistance at " + v + " m/s");
            double fa = a.tractiveEffort().maxForceN(v);
            assertEquals(fa, b.tractiveEffort().maxForceN(v), RELATIVE_ROUNDING * Math.max(1.0, fa),
                    "effort at " + v + " m/s");
            assertEquals(a.braking().brakingAcceleration(-ra, a.equivalentMassKg()),
                    b.braking().brakingAcceleration(-ra, b.equivalentMassKg()), 1e-9, "braking at " + v + " m/s");
        }
    }
}
