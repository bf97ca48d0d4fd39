package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.FORCE_N;
import static org.traindyn.testing.Tolerances.FORCE_ROUNDING_N;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_KMH;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.ConstantDecelerationBraking;

class OsrdRollingStockReaderTest {

    @Test
    void everyReferenceRollingStockLoads() throws IOException {
        for (Path f : Reference.files("osrd")) {
            TrainCharacteristics t = OsrdRollingStockReader.read(f);
            assertEquals(1, t.vehicles().size(), f.toString());
            assertTrue(t.vehicles().get(0).isTractionUnit());
        }
    }

    @Test
    void standardTrain() {
        TrainCharacteristics t = OsrdRollingStockReader.read(Reference.file("osrd/standard_train.json"));
        assertEquals("standard_train", t.name());
        assertEquals(850_000.0, t.massKg());
        assertEquals(1.05, t.rotatingMassFactor(), EXACT);
        assertEquals(400.0, t.lengthM());
        assertEquals(300.0, t.maxSpeedMps() * 3.6, SPEED_ROUNDING_KMH);
        assertEquals(0.5, ((ConstantDecelerationBraking) t.braking()).decelerationMps2(), EXACT);
        // Davis 5525 + 244.8·v + 13.2192·v² N.
        assertEquals(5525.0, t.vehicleResistance().forceN(0.0), FORCE_ROUNDING_N);
        assertEquals(5525.0 + 2448.0 + 1321.92, t.vehicleResistance().forceN(10.0), FORCE_ROUNDING_N);
        // Effort linear from 450 kN at rest to 180 kN at 83.33 m/s: 315 kN at half of it.
        assertEquals(450_000.0, t.tractiveEffort().maxForceN(0.0), FORCE_ROUNDING_N);
        assertEquals(315_000.0, t.tractiveEffort().maxForceN(83.333333333333333 / 2), FORCE_N);
        assertEquals(180_000.0, t.tractiveEffort().maxForceN(90.0), FORCE_ROUNDING_N);
    }

    @Test
    void electricStockUsesTheDefaultModesDefaultCurve() {
        TrainCharacteristics t = OsrdRollingStockReader.read(Reference.file("osrd/electric_rolling_stock.json"));
        assertEquals(500_000.0, t.tractiveEffort().maxForceN(0.0), FORCE_ROUNDING_N, "25000V default curve, not 1500V");
        assertEquals(900_000.0, t.massKg());
        assertEquals(80.0, t.maxSpeedMps(), EXACT);
        assertEquals(5400.0 + 200 * 10 + 12 * 100, t.vehicleResistance().forceN(10.0), FORCE_ROUNDING_N);
    }
}
