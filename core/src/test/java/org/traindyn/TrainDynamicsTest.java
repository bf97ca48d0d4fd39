package org.traindyn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.FORCE_N;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;
import static org.traindyn.testing.Tolerances.STOP_M;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.integration.MotionEvent;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;
import org.traindyn.physics.integration.PaperEulerIntegrator;
import org.traindyn.testing.KinematicHost;
import org.traindyn.testing.TestTrains;

class TrainDynamicsTest {

    private static ShapePolyLine straight(double lengthM) {
        return ShapePolyLine.of(0, 0, lengthM, 0);
    }

    @Test
    void getInstanceBelongsToTheSimulationOnTheCallingThread() throws Exception {
        Simulation a = new Simulation(1);
        Simulation b = new Simulation(2);
        TrainDynamics inA = a.callAsCurrent(TrainDynamics::getInstance);
        assertSame(inA, a.callAsCurrent(TrainDynamics::getInstance));
        assertNotSame(inA, b.callAsCurrent(TrainDynamics::getInstance));
        AtomicReference<TrainDynamics> other = new AtomicReference<>();
        Thread t = new Thread(() -> other.set(TrainDynamics.getInstance()));
        t.start();
        t.join();
        assertNotSame(TrainDynamics.getInstance(), other.get());
    }

    @Test
    void withThePapersEulerAHostAcceleratesExactlyAsThePhysicsCoreAlone() {
        // Paper eqs. 21-22: V_i = V_{i-1} + h·a(V_{i-1}), L_i = L_{i-1} + (V_{i-1} + V_i)/2·h; a host
        // moving with constant acceleration between calculations follows exactly these positions.
        double period = 1.0;
        Simulation sim = new Simulation(7);
        TrainCharacteristics tc = TestTrains.osrdStandard();
        KinematicHost host = new KinematicHost(tc, sim::time, straight(100_000));
        List<double[]> hostStates = new ArrayList<>();
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.setIntegrator(PaperEulerIntegrator::new);
            td.addTrain(host);
            td.accelerate(host, 30.0);
            sim.scheduleCyclic(0.0, period, () -> {
                hostStates.add(new double[] {host.position(), host.speedMps()});
                td.calculateSpeeds(sim.time());
            });
            sim.runUntil(120.0);
        });
        MotionEquation eq = new MotionEquation(tc, TrackResistance.LEVEL);
        MotionPropagator alone = new MotionPropagator(new PaperEulerIntegrator());
        double[] y = new double[MotionIntegrator.STATE_SIZE];
        DrivingMode mode = DrivingMode.ACCELERATING;
        double t = 0.0;
        int checked = 0;
        for (double[] hs : hostStates) {
            assertEquals(y[0], hs[0], POSITION_ROUNDING_M, "position at " + t + " s");
            assertEquals(y[1], hs[1], SPEED_ROUNDING_MPS, "speed at " + t + " s");
            checked++;
            double left = period;
            while (left > 1e-12) {
                double dt = mode == DrivingMode.CRUISING ? left
                        : alone.advance(eq, mode, y, left, org.traindyn.physics.integration.MotionEvent.speedReaches(30.0));
                if (mode == DrivingMode.CRUISING) {
                    y[0] += y[1] * dt;
                }
                if (alone.lastEvent() != null && alone.lastEvent() != MotionEvent.HALT && mode == DrivingMode.ACCELERATING) {
                    mode = DrivingMode.CRUISING;
                }
                left -= dt;
            }
            t += period;
        }
        assertTrue(checked > 100);
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.1, 1.0, 2.0, 5.0})
    void aHostToldToStopAtATargetStandsThereWithoutCreeping(double period) {
        Simulation sim = new Simulation(3);
        KinematicHost host = new KinematicHost(TestTrains.osrdStandard(), sim::time, straight(20_000));
        host.stopAt(5000.0);
        List<double[]> trace = new ArrayList<>();
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.addTrain(host);
            td.accelerate(host, 40.0);
            sim.scheduleCyclic(0.0, period, () -> {
                trace.add(new double[] {sim.time(), host.position(), host.speedMps()});
                td.calculateSpeeds(sim.time());
            });
            sim.runUntil(400.0);
        });
        double[] last = trace.get(trace.size() - 1);
        System.out.printf("host of one acceleration per period, period %s s: stop error %.3e m%n", period, last[1] - 5000.0);
        assertEquals(5000.0, last[1], STOP_M, "stands at the target, period " + period);
        assertEquals(0.0, last[2]);
        // No creep: once the speed starts to fall for the stop it never rises again.
        boolean braking = false;
        for (int i = 1; i < trace.size(); i++) {
            double dv = trace.get(i)[2] - trace.get(i - 1)[2];
            if (trace.get(i)[1] > 2500 && dv < -SPEED_ROUNDING_MPS) {
                braking = true;
            }
            if (braking) {
                assertTrue(dv <= SPEED_ROUNDING_MPS, "speed rose again at t=" + trace.get(i)[0]);
            }
            assertTrue(trace.get(i)[1] <= 5000.0 + STOP_M, "passed the target at t=" + trace.get(i)[0]);
        }
    }

    @Test
    void aRegisteredCurveAddsResistanceOnlyWhileTheHeadIsOnIt() {
        Simulation sim = new Simulation(5);
        ShapePolyLine before = straight(1000);
        ShapePolyLine arc = ShapePolyLine.of(0, 0, 500, 100, 1000, 0);
        ShapePolyLine after = straight(3000);
        KinematicHost host = new KinematicHost(TestTrains.osrdStandard(), sim::time, before, arc, after);
        List<double[]> curve = new ArrayList<>();
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.addArc(arc, 500);
            td.addGradient(after, 5.0);
            td.addTrain(host);
            td.accelerate(host, 25.0);
            sim.scheduleCyclic(0.0, 1.0, () -> {
                td.calculateSpeeds(sim.time());
                curve.add(new double[] {host.position(), td.lastForces(host).curveResistanceN(),
                        td.lastForces(host).gradientResistanceN()});
            });
            sim.runUntil(200.0);
        });
        double expectedN = 650.0 / (500 - 55) * 850_000 * 9.80665 / 1000;
        boolean sawCurve = false;
        double arcLength = arc.length();
        for (double[] c : curve) {
            boolean onArc = c[0] >= 1000 && c[0] < 1000 + arcLength;
            assertEquals(onArc ? expectedN : 0.0, c[1], FORCE_N, "curve force at " + c[0] + " m");
            boolean onClimb = c[0] >= 1000 + arcLength;
            assertEquals(onClimb ? 5.0 * 850_000 * 9.80665 / 1000 : 0.0, c[2], FORCE_N, "gradient force at " + c[0]);
            sawCurve |= onArc;
        }
        assertTrue(sawCurve);
    }

    @Test
    void badCallsAreRefusedWithAClearMessage() {
        TrainDynamics td = new TrainDynamics();
        KinematicHost host = new KinematicHost(TestTrains.osrdStandard(), () -> 0.0, straight(1000));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> td.accelerate(host, 10));
        assertTrue(e.getMessage().contains("addTrain first"), e.getMessage());
        td.addTrain(host);
        e = assertThrows(IllegalArgumentException.class, () -> td.accelerate(host, -1));
        assertTrue(e.getMessage().contains("-1"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> td.addTrain(host));
        assertTrue(e.getMessage().contains("already"), e.getMessage());
        td.removeTrain(host);
        e = assertThrows(IllegalArgumentException.class, () -> td.removeTrain(host));
        assertTrue(e.getMessage().contains("removed already"), e.getMessage());
        // Röckl below 300 m is 500/(R - 30): 30 m and less is refused.
        e = assertThrows(IllegalArgumentException.class, () -> td.addArc(straight(10), 25));
        assertTrue(e.getMessage().contains("25"), e.getMessage());
        assertEquals(0, td.trains().size());
    }
}
