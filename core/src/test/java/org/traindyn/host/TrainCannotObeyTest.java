package org.traindyn.host;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.DavisResistance;
import org.traindyn.testing.TestTrains;

/**
 * Issue 26, found by fuzzing {@code traindyn simulate}: "cannot hold 0.2 km/h … its brakes are weaker than the fall
 * there" ended a simulation as an {@code IllegalStateException}. It is a domain outcome: a
 * {@link TrainCannotObeyException} naming the train, the place, the time and the figures.
 */
class TrainCannotObeyTest {

    @Test
    void aTrainWhoseBrakesAreWeakerThanTheFallIsADomainOutcomeWithItsFigures() {
        // 400 t, ρ 1.1, braking with a constant 44 kN (0.1 m/s² on the level), down a 30 permille fall (118 kN along
        // the slope) to the end of its line: braking for the end it still speeds up.
        TrainCharacteristics level = TestTrains.constantEffort(100e3, new DavisResistance(0.0, 0.0, 0.0), 0.5);
        TrainCharacteristics tc = level.withBraking(BrakingModel.constantForce(0.1 * level.equivalentMassKg()));
        Simulation sim = new Simulation(3);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack top = net.addTrack("top", ShapePolyLine.of(0, 0, 1000, 0));
        RailwayTrack fall = net.addTrack("fall", ShapePolyLine.of(1000, 0, 4000, 0));
        net.addJoint("brow", top.end(), fall.start());
        RailModel model = RailModel.create(sim, net);
        TrainCannotObeyException e = assertThrows(TrainCannotObeyException.class, () -> sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.addGradient(fall, -30.0);
            new TrainSource<DynTrain>(model, "in", () -> new DynTrain(model, "weak brakes", tc))
                    .entry(top, 300, Direction.FORWARD).arrivalTimes(0.0).onExit(td::addTrain)
                    .connect(new TrainMoveTo<DynTrain>(model, "down").target(fall))
                    .connect(new TrainDispose<DynTrain>(model, "out"));
            sim.scheduleCyclic(0.0, 1.0, () -> td.calculateSpeeds(sim.time()));
            sim.runUntil(3600.0);
        }));
        assertEquals(TrainCannotObeyException.Reason.LIMIT_NOT_HELD, e.reason(), e.getMessage());
        assertTrue(e.train().contains("weak brakes"), e.getMessage());
        // It finds out on the level, 300 m in (no standstill there can be braked to the end of the fall), and is
        // reported where the fall begins, the brow at 1,000 m of its route.
        assertEquals(1000.0, e.positionM(), 1e-9, e.getMessage());
        assertTrue(e.foundAtM() >= 300.0 && e.foundAtM() < 301.0, e.getMessage());
        assertTrue(e.onRoute(), e.getMessage());
        assertTrue(e.timeS() >= 0.0 && e.timeS() < 10.0, e.getMessage());
        assertTrue(e.speedMps() >= 0.0, e.getMessage());
        // Braking fully on the fall: (9.80665 · 0.03 · 400 t − 44 kN) / 440 t = 0.167 m/s², to rounding.
        assertEquals((9.80665 * 0.03 * 400e3 - 0.1 * 440e3) / 440e3, e.accelerationMps2(), 1e-12, e.getMessage());
        assertTrue(e.getMessage().contains("its brakes are weaker than the fall there")
                && e.getMessage().contains("braking fully it still speeds up by"), e.getMessage());
    }
}
