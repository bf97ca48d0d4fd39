package org.traindyn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.FORCE_N;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;
import static org.traindyn.testing.Tolerances.STOP_M;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;
import org.traindyn.dispatch.CollisionException;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackPosition;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.PaperEulerIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.testing.KinematicHost;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

class DynTrainTest {

    enum Integrator {
        EULER(PaperEulerIntegrator::new), RK4(RungeKutta4Integrator::new);

        final Supplier<MotionIntegrator> factory;

        Integrator(Supplier<MotionIntegrator> factory) {
            this.factory = factory;
        }
    }

    /** A DynTrain standing at 400 m on a straight flat track, registered with the dynamics. */
    private static DynTrain onStraightTrack(Simulation sim, double lengthM) {
        RailModel model = RailModel.create(sim, TrainTest.straightNetwork(lengthM));
        DynTrain t = new DynTrain(model, "dyn", TestTrains.osrdStandard());
        t.enter(TrackPosition.of(model.network().track("line"), 400, Direction.FORWARD), 0.0);
        return t;
    }

    @ParameterizedTest
    @EnumSource(Integrator.class)
    void onAStraightFlatTrackItAcceleratesExactlyAsTheHostContractSays(Integrator integrator) {
        List<double[]> dyn = new ArrayList<>();
        Simulation a = new Simulation(7);
        DynTrain train = onStraightTrack(a, 100_000);
        a.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.setIntegrator(integrator.factory);
            td.addTrain(train);
            train.accelerate(30.0);
            a.scheduleCyclic(0.0, 1.0, () -> {
                dyn.add(new double[] {train.getRouteDistance() - 400.0, train.getSpeed()});
                td.calculateSpeeds(a.time());
            });
            a.runUntil(120.0);
        });
        List<double[]> host = new ArrayList<>();
        Simulation b = new Simulation(7);
        KinematicHost h = new KinematicHost(TestTrains.osrdStandard(), b::time, ShapePolyLine.of(0, 0, 100_000, 0));
        h.stopAt(100_000 - 400.0);
        b.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.setIntegrator(integrator.factory);
            td.addTrain(h);
            td.accelerate(h, 30.0);
            b.scheduleCyclic(0.0, 1.0, () -> {
                host.add(new double[] {h.position(), h.speedMps()});
                td.calculateSpeeds(b.time());
            });
            b.runUntil(120.0);
        });
        assertEquals(host.size(), dyn.size());
        for (int i = 0; i < host.size(); i++) {
            assertEquals(host.get(i)[0], dyn.get(i)[0], POSITION_ROUNDING_M, "position at " + i + " s");
            assertEquals(host.get(i)[1], dyn.get(i)[1], SPEED_ROUNDING_MPS, "speed at " + i + " s");
        }
        assertEquals(30.0, dyn.get(dyn.size() - 1)[1], SPEED_ROUNDING_MPS);
    }

    /** Runs a DynTrain over before (1000 m) → curve track → climb (3000 m); returns {head, curve N, gradient N}. */
    private static List<double[]> crossCurveAndClimb(MassModel massModel, double[] arcLength) {
        Simulation sim = new Simulation(5);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack before = net.addTrack("before", ShapePolyLine.of(0, 0, 1000, 0));
        RailwayTrack arc = net.addTrack("arc", ShapePolyLine.of(1000, 0, 1500, 100, 2000, 0));
        RailwayTrack climb = net.addTrack("climb", ShapePolyLine.of(2000, 0, 5000, 0));
        net.addSwitch("s1", before.end(), arc.start());
        net.addSwitch("s2", arc.end(), climb.start());
        arcLength[0] = arc.length();
        RailModel model = RailModel.create(sim, net);
        DynTrain t = new DynTrain(model, "dyn", TestTrains.osrdStandard());
        List<double[]> samples = new ArrayList<>();
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.setMassModel(massModel);
            td.addArc(arc.shape(), 500);
            td.addGradient(climb.shape(), 5.0);
            t.enter(TrackPosition.of(before, 400, Direction.FORWARD), 0.0);
            td.addTrain(t);
            t.startMove(t.routeTo(climb, 2500), 25.0, true, () -> { });
            t.accelerate(25.0);
            sim.scheduleCyclic(0.0, 1.0, () -> {
                double s = t.getRouteDistance();
                td.calculateSpeeds(sim.time());
                samples.add(new double[] {s, t.getForces().curveResistanceN(), t.getForces().gradientResistanceN()});
            });
            sim.runUntil(300.0);
        });
        return samples;
    }

    @Test
    void aPointMassFeelsCurveAndGradientOnlyWhileItsHeadIsOnThem() {
        double[] arcLength = new double[1];
        List<double[]> samples = crossCurveAndClimb(MassModel.POINT_MASS, arcLength);
        double curveN = 650.0 / (500 - 55) * 850_000 * 9.80665 / 1000;
        double climbN = 5.0 * 850_000 * 9.80665 / 1000;
        boolean sawCurve = false;
        boolean sawClimb = false;
        for (double[] c : samples) {
            boolean onArc = c[0] >= 1000 && c[0] < 1000 + arcLength[0];
            boolean onClimb = c[0] >= 1000 + arcLength[0];
            assertEquals(onArc ? curveN : 0.0, c[1], FORCE_N, "curve force at " + c[0] + " m");
            assertEquals(onClimb ? climbN : 0.0, c[2], FORCE_N, "gradient force at " + c[0] + " m");
            sawCurve |= onArc;
            sawClimb |= onClimb;
        }
        assertTrue(sawCurve && sawClimb);
    }

    @Test
    void aHomogeneousStripFeelsThemInProportionToItsLengthOnThem() {
        double[] arcLength = new double[1];
        List<double[]> samples = crossCurveAndClimb(MassModel.HOMOGENEOUS_STRIP, arcLength);
        double curveN = 650.0 / (500 - 55) * 850_000 * 9.80665 / 1000;
        double climbN = 5.0 * 850_000 * 9.80665 / 1000;
        double a = 1000;
        double b = 1000 + arcLength[0];
        int partial = 0;
        for (double[] c : samples) {
            double head = c[0];
            double tail = head - 400;
            double onArc = Math.max(0.0, Math.min(head, b) - Math.max(tail, a)) / 400;
            double onClimb = Math.max(0.0, head - Math.max(tail, b)) / 400;
            assertEquals(onArc * curveN, c[1], 1e-6 * curveN, "curve force at " + head + " m");
            assertEquals(onClimb * climbN, c[2], 1e-6 * climbN, "gradient force at " + head + " m");
            if (onArc > 0.01 && onArc < 0.99) {
                partial++;
            }
        }
        assertTrue(partial > 5, "samples with the train partly on the curve: " + partial);
    }

    @Test
    void badInputIsRefusedAndTheStateStaysAsItWas() {
        Simulation sim = new Simulation(9);
        DynTrain t = onStraightTrack(sim, 10_000);
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> t.accelerate(10.0));
            assertTrue(e.getMessage().contains("addTrain"), e.getMessage());
            td.addTrain(t);
            t.accelerate(Speed.ofKmh(72));
            assertEquals(20.0, td.requiredSpeed(t), EXACT);
            e = assertThrows(IllegalArgumentException.class, () -> t.accelerate(-1));
            assertTrue(e.getMessage().contains("-1"), e.getMessage());
            e = assertThrows(IllegalArgumentException.class, () -> t.accelerate(Double.NaN));
            assertTrue(e.getMessage().contains("NaN"), e.getMessage());
            assertEquals(20.0, td.requiredSpeed(t), EXACT);
            assertSame(t, td.trains().get(0));
            // The train keeps its state in the dynamics that moves it; another instance does not move it.
            TrainDynamics other = new TrainDynamics();
            e = assertThrows(IllegalArgumentException.class, () -> other.requiredSpeed(t));
            assertTrue(e.getMessage().contains("addTrain"), e.getMessage());
            td.removeTrain(t);
            e = assertThrows(IllegalArgumentException.class, () -> td.requiredSpeed(t));
            assertTrue(e.getMessage().contains("addTrain"), e.getMessage());
            e = assertThrows(IllegalArgumentException.class, () -> td.removeTrain(t));
            assertTrue(e.getMessage().contains("removed already") && e.getMessage().contains("dyn"), e.getMessage());
            assertEquals(0, td.trains().size());
            assertTrue(t.isOnNetwork());
            assertFalse(t.isDrivenByDynamics());
            RailwayTrack line = t.getTrack();
            e = assertThrows(IllegalArgumentException.class, () -> t.routeTo(line, 100));
            assertTrue(e.getMessage().contains("no route"), e.getMessage());
        });
    }

    /**
     * A train the dynamics let go of moves again as a plain train: the planning at constant rates it did before it
     * was registered is dropped then (its course along the route is a kilobyte or more) and made anew. Expected,
     * with the plain train's 1 m/s² both ways: down from its speed to the cruise of 15 m/s, on at 15 m/s, and
     * braking from 15 m/s over 112.5 m to stand at the target.
     */
    @Test
    void aTrainTheDynamicsLetGoOfMovesAgainAtConstantRates() {
        Simulation sim = new Simulation(9);
        DynTrain t = onStraightTrack(sim, 10_000);
        double[] removed = new double[3];
        double[] arrival = {Double.NaN};
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.addTrain(t);
            t.accelerate(20.0);
            sim.scheduleCyclic(0.0, 1.0, () -> {
                if (td.trains().contains(t)) {
                    td.calculateSpeeds(sim.time());
                }
            });
            sim.scheduleAt(100.0, () -> {
                td.removeTrain(t);
                removed[0] = sim.time();
                removed[1] = t.getHeadPosition().offsetM();
                removed[2] = t.getSpeed();
                t.startMove(t.routeTo(t.getTrack(), 5000.0), 15.0, true, () -> arrival[0] = sim.time());
            });
            sim.runUntil(1000.0);
        });
        double v = removed[2];
        assertTrue(v > 15.0, "running faster than the cruise when let go: " + v + " m/s");
        double slowing = v - 15.0;
        double cruiseM = 5000.0 - removed[1] - (v * v - 15.0 * 15.0) / 2.0 - 112.5;
        assertEquals(removed[0] + slowing + cruiseM / 15.0 + 15.0, arrival[0], 1e-11, "arrival, s");
        assertEquals(5000.0, t.getHeadPosition().offsetM(), EXACT, "head at the target, m");
        assertEquals(0.0, t.getSpeed(), 0.0);
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.1, 1.0, 2.0, 5.0})
    void stopsAtItsTargetWithinAMicrometreWithoutCreeping(double period) {
        Simulation sim = new Simulation(3);
        DynTrain t = onStraightTrack(sim, 20_000);
        double[] arrived = {Double.NaN, Double.NaN};
        List<double[]> trace = new ArrayList<>();
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.addTrain(t);
            t.startMove(t.routeTo(t.getTrack(), 5400), 40.0, true, () -> {
                arrived[0] = sim.time();
                arrived[1] = t.getOffset();
            });
            t.accelerate(40.0);
            sim.scheduleCyclic(0.0, period, () -> {
                trace.add(new double[] {sim.time(), t.getOffset(), t.getSpeed()});
                td.calculateSpeeds(sim.time());
            });
            sim.runUntil(400.0);
        });
        assertEquals(5400.0, t.getOffset(), STOP_M, "stands at the target, period " + period);
        assertEquals(0.0, t.getSpeed());
        assertEquals(t.getOffset(), arrived[1], POSITION_ROUNDING_M, "arrival reported where it stands");
        assertEquals(DrivingMode.STOPPED, sim.callAsCurrent(t::getMode));
        System.out.printf("stop accuracy, period %s s: %.3e m, arrival at %.3f s%n", period, t.getOffset() - 5400.0, arrived[0]);
        boolean braking = false;
        for (int i = 1; i < trace.size(); i++) {
            double dv = trace.get(i)[2] - trace.get(i - 1)[2];
            if (trace.get(i)[1] > 2900 && dv < -SPEED_ROUNDING_MPS) {
                braking = true;
            }
            if (braking) {
                assertTrue(dv <= SPEED_ROUNDING_MPS, "speed rose again at t=" + trace.get(i)[0]);
            }
            assertTrue(trace.get(i)[1] <= 5400.0 + STOP_M, "passed the target at t=" + trace.get(i)[0]);
        }
    }

    @Test
    void twoDynTrainsOnOneTrackNeverOverlap() {
        Simulation sim = new Simulation(4);
        RailModel model = RailModel.create(sim, TrainTest.straightNetwork(12_000));
        RailwayTrack line = model.network().track("line");
        DynTrain leader = new DynTrain(model, "leader", TestTrains.osrdStandard());
        DynTrain follower = new DynTrain(model, "follower", TestTrains.osrdStandard());
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            leader.enter(TrackPosition.of(line, 2000, Direction.FORWARD), 0.0);
            td.addTrain(leader);
            leader.startMove(leader.routeTo(line, 5000), 20.0, true, () -> { });
            leader.accelerate(20.0);
            follower.enter(TrackPosition.of(line, 400, Direction.FORWARD), 0.0);
            td.addTrain(follower);
            follower.startMove(follower.routeTo(line, 11_000), 40.0, true, () -> { });
            follower.accelerate(40.0);
            sim.scheduleCyclic(0.0, 1.0, () -> {
                td.calculateSpeeds(sim.time());
                assertTrue(model.occupancy().collisions().isEmpty(), "overlap at " + sim.time());
                double gap = leader.getRouteDistance() - 400 - follower.getRouteDistance();
                assertTrue(gap >= RailModel.DEFAULT_SAFETY_MARGIN_M - 0.5, "gap " + gap + " at " + sim.time());
            });
            sim.runUntil(900.0);
        });
        assertEquals(0.0, follower.getSpeed());
        assertEquals(5000.0 - 400.0 - RailModel.DEFAULT_SAFETY_MARGIN_M, follower.getOffset(), 0.5);
    }

    @Test
    void aRecalculationReplacesThePendingOneAndIsCancelledWhenTheTrainLeaves() {
        Simulation sim = new Simulation(6);
        DynTrain t = onStraightTrack(sim, 10_000);
        int base = sim.pendingEvents();
        assertTrue(t.requestReplanS(5.0));
        assertTrue(t.requestReplanS(3.0));
        assertEquals(base + 1, sim.pendingEvents());
        t.leave();
        assertEquals(base, sim.pendingEvents(), "only the supervision is left");
    }

    @Test
    void aRecalculationRunsWithItsOwnSimulationCurrent() {
        Simulation sim = new Simulation(8);
        DynTrain t = onStraightTrack(sim, 10_000);
        sim.runAsCurrent(() -> {
            TrainDynamics.getInstance().addTrain(t);
            t.accelerate(10.0);
        });
        t.requestReplanS(2.0);
        sim.runUntil(2.0);
        assertEquals(DrivingMode.ACCELERATING, sim.callAsCurrent(t::getMode));
        assertTrue(sim.callAsCurrent(t::getForces).tractionN() > 0.0);
    }

    @Test
    void aCollisionThatCannotBeAvoidedIsReportedNotPassedThrough() {
        Simulation sim = new Simulation(10);
        RailModel model = RailModel.create(sim, TrainTest.straightNetwork(10_000));
        RailwayTrack line = model.network().track("line");
        DynTrain standing = new DynTrain(model, "standing", TestTrains.osrdStandard());
        DynTrain fast = new DynTrain(model, "fast", TestTrains.osrdStandard());
        sim.runAsCurrent(() -> {
            standing.enter(TrackPosition.of(line, 2000, Direction.FORWARD), 0.0);
            // Inside the safety margin already at 30 m/s: no braking can keep it off the standing train.
            fast.enter(TrackPosition.of(line, 1598, Direction.FORWARD), 30.0);
            TrainDynamics.getInstance().addTrain(standing);
            TrainDynamics.getInstance().addTrain(fast);
        });
        sim.scheduleCyclic(0, 1, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        org.traindyn.dispatch.CollisionException e = assertThrows(org.traindyn.dispatch.CollisionException.class,
                () -> sim.runUntil(100));
        assertTrue(e.getMessage().contains("fast") && e.getMessage().contains("standing"), e.getMessage());
    }
}
