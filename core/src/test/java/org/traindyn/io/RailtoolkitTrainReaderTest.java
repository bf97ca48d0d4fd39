package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.FORCE_N;
import static org.traindyn.testing.Tolerances.FORCE_ROUNDING_N;
import static org.traindyn.testing.Tolerances.MASS_ROUNDING_KG;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.RELATIVE_ROUNDING;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_KMH;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.ConstantDecelerationBraking;

class RailtoolkitTrainReaderTest {

    private static final double G = 9.80665;

    /** Wende: g·(f_td0·m_td + f_tc0·m_tc)/1000 + f_t2/1000·m_t·g·((v + 15)/100)², v in km/h, masses kg. */
    private static double wende(double mtd, double mtc, double ftd0, double ftc0, double ft2, double vKmh) {
        double x = (vKmh + 15.0) / 100.0;
        return G * (ftd0 * mtd + ftc0 * mtc) / 1000.0 + ft2 / 1000.0 * (mtd + mtc) * G * x * x;
    }

    /** Strahl: m·g·(f0 + f2·(v/100)²)/1000. */
    private static double strahl(double m, double f0, double f2, double vKmh) {
        double x = vKmh / 100.0;
        return m * G * (f0 + f2 * x * x) / 1000.0;
    }

    /** Sauthoff: m·g·(f0 + f1·v/100 + f2·((v + 15)/100)²)/1000. */
    private static double sauthoff(double m, double f0, double f1, double f2, double vKmh) {
        double y = (vKmh + 15.0) / 100.0;
        return m * G * (f0 + f1 * vKmh / 100.0 + f2 * y * y) / 1000.0;
    }

    private static double resistanceAt(TrainCharacteristics t, double kmh) {
        return t.vehicleResistance().forceN(kmh / 3.6);
    }

    private static double braking(TrainCharacteristics t) {
        return ((ConstantDecelerationBraking) t.braking()).decelerationMps2();
    }

    @Test
    void everyReferenceTrainLoads() throws IOException {
        for (Path f : Reference.files("railtoolkit/trains")) {
            TrainCharacteristics t = RailtoolkitTrainReader.read(f);
            assertTrue(t.massKg() > 0 && t.lengthM() > 0, f.toString());
            assertTrue(t.tractiveEffort().maxForceN(0.0) > 0, f.toString());
        }
    }

    @Test
    void localMultipleUnit() {
        TrainCharacteristics t = RailtoolkitTrainReader.read(Reference.file("railtoolkit/trains/local.yaml"));
        assertEquals("Regional Train", t.name());
        assertEquals(1, t.vehicles().size());
        assertEquals(88_000.0, t.massKg(), MASS_ROUNDING_KG, "68 t + 20 t load");
        assertEquals(1.08, t.rotatingMassFactor(), EXACT);
        assertEquals(41.7, t.lengthM(), EXACT);
        assertEquals(120.0, t.maxSpeedMps() * 3.6, SPEED_ROUNDING_KMH);
        assertEquals(0.4253, braking(t), EXACT, "-a_braking");
        // Wende on the empty 68 t: m_td 45.333 t, m_tc 22.667 t, f_td0 3.0, f_tc0 1.4, f_t2 3.9:
        // 1703.413 N at rest, 5084.354 N at 100 km/h.
        assertEquals(wende(45_333, 22_667, 3.0, 1.4, 3.9, 0), resistanceAt(t, 0), FORCE_ROUNDING_N);
        assertEquals(1703.413, resistanceAt(t, 0), 1e-3);
        assertEquals(wende(45_333, 22_667, 3.0, 1.4, 3.9, 100), resistanceAt(t, 100), FORCE_ROUNDING_N);
        assertEquals(5084.354, resistanceAt(t, 100), 1e-3);
        assertEquals(94_400.0, t.tractiveEffort().maxForceN(0.0), FORCE_ROUNDING_N);
        assertEquals((32_220.0 + 31_590.0) / 2, t.tractiveEffort().maxForceN(50.5 / 3.6), FORCE_N);
        assertEquals(13_380.0, t.tractiveEffort().maxForceN(150 / 3.6), FORCE_ROUNDING_N, "clamped beyond the table");
    }

    @Test
    void freightTrain() {
        TrainCharacteristics t = RailtoolkitTrainReader.read(Reference.file("railtoolkit/trains/freight.yaml"));
        assertEquals(11, t.vehicles().size(), "V 90 and 10 wagons");
        assertEquals((80 + 10 * (25 + 59)) * 1000.0, t.massKg(), MASS_ROUNDING_KG);
        assertEquals((1.09 * 80 + 1.03 * 250) / 330, t.rotatingMassFactor(), EXACT, "weighted by empty masses");
        assertEquals(14.32 + 10 * 19.04, t.lengthM(), POSITION_ROUNDING_M);
        assertEquals(80.0, t.maxSpeedMps() * 3.6, SPEED_ROUNDING_KMH, "the V 90's limit is the lowest");
        assertEquals(0.225, braking(t), EXACT, "freight default");
        for (double v : new double[] {0, 40, 80}) {
            double expected = wende(80_000, 0, 2.2, 0, 10, v) + strahl(840_000, 1.4, 3.9, v);
            assertEquals(expected, resistanceAt(t, v), RELATIVE_ROUNDING * expected, "at " + v + " km/h");
        }
        assertEquals(13_435.110, resistanceAt(t, 0), 1e-3);
        assertEquals(40_900.007, resistanceAt(t, 80), 1e-3);
        assertTrue(t.vehicles().get(0).isTractionUnit());
        assertFalse(t.vehicles().get(1).isTractionUnit());
        assertEquals(59_000.0, t.vehicles().get(1).loadKg(), MASS_ROUNDING_KG);
    }

    @Test
    void longDistanceTrainUsesSauthoffWithMeanCoefficients() {
        TrainCharacteristics t = RailtoolkitTrainReader.read(Reference.file("railtoolkit/trains/longdistance.yaml"));
        assertEquals(6, t.vehicles().size());
        double carsKg = (4 * (50 + 20) + (58 + 20)) * 1000.0;
        assertEquals(85_000 + carsKg, t.massKg(), MASS_ROUNDING_KG);
        assertEquals((1.09 * 85 + 1.06 * (4 * 50 + 58)) / (85 + 4 * 50 + 58), t.rotatingMassFactor(), EXACT);
        assertEquals(18.9 + 4 * 26.8 + 27.27, t.lengthM(), POSITION_ROUNDING_M);
        assertEquals(160.0, t.maxSpeedMps() * 3.6, SPEED_ROUNDING_KMH);
        assertEquals(0.375, braking(t), EXACT, "passenger default");
        // All five coaches have f0 2.0, f1 0.715, f2 3.64, so the means are those.
        for (double v : new double[] {0, 100, 160}) {
            double expected = wende(85_000, 0, 2.5, 0, 6.0, v) + sauthoff(carsKg, 2.0, 0.715, 3.64, v);
            assertEquals(expected, resistanceAt(t, v), RELATIVE_ROUNDING * expected, "at " + v + " km/h");
        }
        assertEquals(67_574.997, resistanceAt(t, 160), 1e-3);
    }

    @Test
    void carCoefficientsArePlainMeansOverTheFormation(@TempDir Path dir) throws IOException {
        // Three cars A (f0 1, f1 0.5, f2 2) and one car B (f0 3, f1 1.5, f2 6): each repetition counts,
        // so the means are 1.5, 0.75, 3 (not 2, 1, 4 as over the distinct vehicle types).
        Path f = dir.resolve("mix.yaml");
        Files.writeString(f, String.join("\n",
                "schema: https://railtoolkit.org/schema/rolling-stock.json",
                "schema_version: \"2022.05\"",
                "trains:",
                "  - {name: mix, id: mix, formation: [L, A, A, A, B]}",
                "vehicles:",
                "  - {id: L, name: L, vehicle_type: traction unit, length: 20, mass: 80, speed_limit: 140,",
                "     base_resistance: 2.5, air_resistance: 6, tractive_effort: [[0, 200000], [100, 100000]]}",
                "  - {id: A, name: A, vehicle_type: passenger, length: 26, mass: 40, load_limit: 5,",
                "     base_resistance: 1, rolling_resistance: 0.5, air_resistance: 2, rotation_mass: 1.04}",
                "  - {id: B, name: B, vehicle_type: passenger, length: 26, mass: 40, load_limit: 5,",
                "     base_resistance: 3, rolling_resistance: 1.5, air_resistance: 6}",
                ""));
        TrainCharacteristics t = RailtoolkitTrainReader.read(f);
        double carsKg = 4 * 45_000.0;
        for (double v : new double[] {0, 50, 140}) {
            double expected = wende(80_000, 0, 2.5, 0, 6, v) + sauthoff(carsKg, 1.5, 0.75, 3.0, v);
            assertEquals(expected, resistanceAt(t, v), RELATIVE_ROUNDING * expected);
        }
        assertEquals((1.09 * 80 + 1.04 * 120 + 1.06 * 40) / 240, t.rotatingMassFactor(), EXACT);
        assertEquals(0.375, braking(t), EXACT);
    }
}
