package org.traindyn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Refusals.assertRefused;

import org.junit.jupiter.api.Test;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.units.Speed;

/**
 * Impossible vehicle and train data (mass, length, rotating-mass coefficient) is refused at
 * construction with a message that names the field and shows the value.
 */
class TrainCharacteristicsValidationTest {

    private static Vehicle.Builder loco() {
        return Vehicle.tractionUnit("loco").massTonnes(80).lengthM(20).maxSpeed(Speed.ofKmh(140));
    }

    private static TrainCharacteristics.Builder train() {
        return TrainCharacteristics.builder("t").vehicle(loco().build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(new double[] {0}, new double[] {1e5}))
                .resistance(new DavisResistance(1000, 0, 0)).brakingDecelerationMps2(0.5);
    }

    @Test
    void negativeZeroOrNanMassIsRefused() {
        assertRefused(() -> loco().massTonnes(-1).build(), "vehicle 'loco' mass (kg)", "-1000.0");
        assertRefused(() -> loco().massKg(0).build(), "vehicle 'loco' mass (kg)", "0.0");
        assertRefused(() -> loco().massKg(Double.NaN).build(), "vehicle 'loco' mass (kg)", "NaN");
        assertRefused(() -> loco().loadKg(-5).build(), "vehicle 'loco' load (kg)", "-5.0");
        assertRefused(() -> Vehicle.hauled("wagon").lengthM(14).build(), "vehicle 'wagon' mass (kg)", "NaN");
    }

    @Test
    void rotatingMassFactorBelowOneIsRefused() {
        assertRefused(() -> loco().rotatingMassFactor(0.95).build(), "vehicle 'loco' rotating mass factor", "0.95");
        assertRefused(() -> loco().rotatingMassFactor(Double.NaN).build(), "rotating mass factor", "NaN");
        assertRefused(() -> train().rotatingMassFactor(0.9).build(), "train 't': rotating mass factor", "0.9");
        assertEquals(1.0, train().rotatingMassFactor(1.0).build().rotatingMassFactor(), 0.0, "1 itself is allowed");
    }

    @Test
    void zeroOrNanLengthIsRefused() {
        assertRefused(() -> loco().lengthM(Double.NaN).build(), "vehicle 'loco' length (m)", "NaN");
        assertRefused(() -> loco().lengthM(0).build(), "vehicle 'loco' length (m)", "0.0");
        assertRefused(() -> train().lengthM(-3).build(), "train 't': length (m)", "-3.0");
    }

    @Test
    void missingForceModelsAreNamed() {
        assertRefused(() -> TrainCharacteristics.builder("t").build(), "train 't'", "vehicles");
        assertRefused(() -> train().tractiveEffort(null).build(), "train 't': tractiveEffort");
        assertRefused(() -> train().braking(null).build(), "train 't': braking");
    }

    @org.junit.jupiter.api.Test
    void nanTrainLengthOrRotatingMassFactorIsRefusedNotTakenAsUnset() {
        // NaN must not fall back silently to the sum of lengths or the weighted mean.
        IllegalArgumentException e = org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> TrainCharacteristics.builder("t").lengthM(Double.NaN));
        org.junit.jupiter.api.Assertions.assertTrue(e.getMessage().contains("length") && e.getMessage().contains("NaN"),
                e.getMessage());
        e = org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                () -> TrainCharacteristics.builder("t").rotatingMassFactor(Double.NaN));
        org.junit.jupiter.api.Assertions.assertTrue(e.getMessage().contains("rotating mass factor"), e.getMessage());
    }
}
