package org.traindyn.host;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;
import static org.traindyn.testing.Tolerances.STOP_M;

import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.Vehicle;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.testing.KinematicHost;
import org.traindyn.units.Speed;

/**
 * Event-driven holds: a train holding its speed on a cruise that nothing can end within the period is left alone
 * by the following calculations (no command), and is calculated again as soon as anything could change its plan:
 * its cruise could end (the braking curve of a stop point), it is told a new speed, its stop point comes nearer.
 */
class CruiseHoldTest {

    private double clock;

    private static TrainCharacteristics train() {
        return TrainCharacteristics.builder("hold test")
                .vehicle(Vehicle.tractionUnit("unit").massTonnes(400).lengthM(200).maxSpeed(Speed.ofKmh(160)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofKmhKilonewtons(new double[] {0, 80, 160}, new double[] {250, 200, 100}))
                .resistance(new DavisResistance(6000, 60, 8))
                .brakingDecelerationMps2(0.5)
                .build();
    }

    /** A host of another tool that counts the speeds it is told. */
    private final class CountingHost implements TrainHost {
        final KinematicHost inner;
        int commands;

        CountingHost(ShapePolyLine track) {
            inner = new KinematicHost(train(), () -> clock, track);
        }

        @Override
        public TrainCharacteristics trainCharacteristics() {
            return inner.trainCharacteristics();
        }

        @Override
        public HostCapabilities hostCapabilities() {
            return inner.hostCapabilities();
        }

        @Override
        public double speedMps() {
            return inner.speedMps();
        }

        @Override
        public void driveMps(double accelerationMps2, double speedMps) {
            commands++;
            inner.driveMps(accelerationMps2, speedMps);
        }

        @Override
        public Object trackKey() {
            return inner.trackKey();
        }

        @Override
        public double headOffsetM() {
            return inner.headOffsetM();
        }

        @Override
        public double stopDistanceM() {
            return inner.stopDistanceM();
        }
    }

    private void run(TrainDynamics td, double untilS) {
        while (clock < untilS - 1e-9) {
            clock += 1.0;
            td.calculateSpeeds(clock);
        }
    }

    @Test
    void aTrainHoldingItsSpeedIsLeftAloneUntilItIsToldAnother() {
        TrainDynamics td = new TrainDynamics();
        CountingHost host = new CountingHost(ShapePolyLine.of(0, 0, 1e6, 0));
        td.addTrain(host);
        td.calculateSpeeds(0.0);
        td.accelerate(host, 20.0);
        run(td, 300);
        assertEquals(20.0, host.speedMps(), 0.0);
        int before = host.commands;
        double at300 = host.inner.position();
        run(td, 900);
        assertEquals(before, host.commands, "holding 20 m/s on a free level track needs no command");
        assertEquals(20.0, host.speedMps(), 0.0);
        assertEquals(DrivingMode.CRUISING, td.mode(host));
        assertEquals(at300 + 20.0 * 600, host.inner.position(), 1e-6, "it ran on at 20 m/s");
        assertTrue(td.lastForces(host) != null);
        td.accelerate(host, 30.0);
        run(td, 1000);
        assertTrue(host.commands > before, "a new required speed is calculated at once");
        assertEquals(30.0, host.speedMps(), SPEED_ROUNDING_MPS);
    }

    @Test
    void aHoldEndsBeforeTheBrakingCurveOfTheStopAndTheTrainStandsAtIt() {
        TrainDynamics td = new TrainDynamics();
        CountingHost host = new CountingHost(ShapePolyLine.of(0, 0, 1e6, 0));
        host.inner.stopAt(30_000);
        td.addTrain(host);
        td.calculateSpeeds(0.0);
        td.accelerate(host, 25.0);
        run(td, 300);
        int held = host.commands;
        run(td, 700);
        assertEquals(held, host.commands, "far from the stop the train holds its speed without commands");
        run(td, 2500);
        assertEquals(0.0, host.speedMps(), 0.0);
        assertEquals(30_000, host.inner.position(), STOP_M, "it braked in time and stands at the stop");
    }

    @Test
    void aStopPointThatComesNearerEndsTheHold() {
        TrainDynamics td = new TrainDynamics();
        CountingHost host = new CountingHost(ShapePolyLine.of(0, 0, 1e6, 0));
        td.addTrain(host);
        td.calculateSpeeds(0.0);
        td.accelerate(host, 25.0);
        run(td, 300);
        int held = host.commands;
        run(td, 400);
        assertEquals(held, host.commands);
        // Something stops ahead, nearer than the braking distance would allow with a late look.
        host.inner.stopAt(host.inner.position() + 2_000);
        double stop = host.inner.position() + 2_000;
        run(td, 401);
        assertTrue(host.commands > held, "the nearer stop point is calculated at the next calculation");
        run(td, 800);
        assertEquals(0.0, host.speedMps(), 0.0);
        assertEquals(stop, host.inner.position(), STOP_M);
    }
}
