package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;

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
        assertEquals(a.massKg(), b.massKg(), 1e-9 * a.massKg());
        assertEquals(a.rotatingMassFactor(), b.rotatingMassFactor(), 1e-12);
        assertEquals(a.lengthM(), b.lengthM(), 1e-9);
        assertEquals(a.maxSpeedMps(), b.maxSpeedMps(), 1e-9);
        assertEquals(a.vehicles().size(), b.vehicles().size());
        for (int i = 0; i < a.vehicles().size(); i++) {
            Vehicle va = a.vehicles().get(i);
            Vehicle vb = b.vehicles().get(i);
            assertEquals(va.name(), vb.name());
            assertEquals(va.isTractionUnit(), vb.isTractionUnit());
            assertEquals(va.emptyMassKg(), vb.emptyMassKg(), 1e-9);
            assertEquals(va.loadKg(), vb.loadKg(), 1e-9);
            assertEquals(va.rotatingMassFactor(), vb.rotatingMassFactor(), 1e-12);
            assertEquals(va.lengthM(), vb.lengthM(), 1e-12);
        }
        for (double v = 0.0; v <= a.maxSpeedMps() + 5.0; v += 0.37) {
            double ra = a.vehicleResistance().forceN(v);
            assertEquals(ra, b.vehicleResistance().forceN(v), 1e-9 * Math.max(1.0, ra), "resistance at " + v + " m/s");
            double fa = a.tractiveEffort().maxForceN(v);
            assertEquals(fa, b.tractiveEffort().maxForceN(v), 1e-9 * Math.max(1.0, fa), "effort at " + v + " m/s");
            assertEquals(a.braking().brakingAcceleration(-ra, a.equivalentMassKg()),
                    b.braking().brakingAcceleration(-ra, b.equivalentMassKg()), 1e-9, "braking at " + v + " m/s");
        }
    }
}
