package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.traindyn.io.Trains.assertSameTrain;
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
import org.traindyn.Vehicle;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.ConstantDecelerationBraking;
import org.traindyn.physics.SpecificQuadraticResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.WendeTractionUnitResistance;
import org.traindyn.units.Speed;

class TrainJsonTest {

    @TempDir
    Path dir;

    @Test
    void exampleFile() {
        TrainCharacteristics t = TrainJson.read(Trains.example("train.json"));
        assertEquals(3, t.vehicles().size());
        assertEquals(84_000 + 2 * 80_000, t.massKg(), MASS_ROUNDING_KG);
        // No train-level ρ: the mean weighted by loaded masses.
        assertEquals((1.09 * 84_000 + 1.03 * 160_000) / 244_000, t.rotatingMassFactor(), EXACT);
        assertEquals(19.0 + 2 * 19.04, t.lengthM(), POSITION_ROUNDING_M);
        assertEquals(100.0, t.maxSpeedMps() * 3.6, SPEED_ROUNDING_KMH, "the wagons' limit");
        assertEquals(0.3, ((ConstantDecelerationBraking) t.braking()).decelerationMps2());
        // No train-level resistance: the sum of the vehicles' own, the specific one on each wagon's loaded mass.
        double v = 80 / 3.6;
        double expected = new WendeTractionUnitResistance(84_000, 0, 2.5, 0, 6.0).forceN(v)
                + 2 * new SpecificQuadraticResistance(80_000, 1.4, 0.0, 0.00039).forceN(v);
        assertEquals(expected, t.vehicleResistance().forceN(v), RELATIVE_ROUNDING * expected);
        assertEquals(215_000.0, t.tractiveEffort().maxForceN(50 / 3.6), FORCE_N);
    }

    @Test
    void exampleRoundTrip() throws IOException {
        TrainCharacteristics a = TrainJson.read(Trains.example("train.json"));
        Path f = dir.resolve("train.json");
        TrainJson.write(a, f);
        TrainCharacteristics b = TrainJson.read(f);
        assertSameTrain(a, b);
        // Writing what was read back gives the same text: the written form is a fixed point.
        Path g = dir.resolve("again.json");
        TrainJson.write(b, g);
        assertEquals(Files.readString(f), Files.readString(g));
    }

    @Test
    void importedTrainsRoundTrip() throws IOException {
        for (String sub : new String[] {"railtoolkit/trains", "osrd"}) {
            for (Path src : Reference.files(sub)) {
                TrainCharacteristics a = DataFiles.readTrain(src);
                Path f = dir.resolve(src.getFileName() + ".traindyn.json");
                TrainJson.write(a, f);
                assertSameTrain(a, TrainJson.read(f));
                assertSameTrain(a, DataFiles.readTrain(f));
            }
        }
    }

    @Test
    void constantForceBrakingAndTrainLevelValuesRoundTrip() {
        TrainCharacteristics a = TrainCharacteristics.builder("built in code")
                .vehicle(Vehicle.tractionUnit("unit").massTonnes(60).lengthM(25).build())
                .vehicle(Vehicle.hauled("car").massTonnes(40).loadTonnes(8).lengthM(26).build())
                .tractiveEffort(TabulatedTractiveEffort.ofKmhKilonewtons(new double[] {0, 50, 100},
                        new double[] {150, 120, 60}))
                .resistance(new SpecificQuadraticResistance(108_000, 2.0, 0.01, 0.0003))
                .braking(BrakingModel.constantForce(90_000))
                .maxSpeed(Speed.ofKmh(110))
                .rotatingMassFactor(1.07)
                .lengthM(52.5)
                .build();
        Path f = dir.resolve("built.json");
        TrainJson.write(a, f);
        TrainCharacteristics b = TrainJson.read(f);
        assertSameTrain(a, b);
        assertEquals(90_000.0, b.braking().brakingForceN(-1000.0, 1.0), FORCE_ROUNDING_N);
    }
}
