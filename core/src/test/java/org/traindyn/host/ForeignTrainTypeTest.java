package org.traindyn.host;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.STOP_M;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.kernel.TimeoutEvent;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackRoute;
import org.traindyn.testing.TestTrains;

/**
 * A train type that does not extend our Train at all — as an AnyLogic Train subclass would be — is
 * driven by TrainDynamics through the documented interface alone, through acceleration, a curve, a
 * climb and a stop, along the same trajectory as a DynTrain in the same situation.
 */
class ForeignTrainTypeTest {

    private static final double TARGET_M = 3500.0;

    /** Only TrainHost (re-planned within a period, as our kernel's trains), with its own kinematics. */
    static final class ForeignTrain implements TrainHost {
        private final TrainCharacteristics characteristics;
        private final Simulation sim;
        private final TrackRoute route;
        private final double stopAtRouteM;
        private double t0;
        private double s0;
        private double v0;
        private double accel;
        private double target;
        private TimeoutEvent recalculation;

        ForeignTrain(TrainCharacteristics characteristics, Simulation sim, TrackRoute route, double startRouteM,
                     double stopAtRouteM) {
            this.characteristics = characteristics;
            this.sim = sim;
            this.route = route;
            this.s0 = startRouteM;
            this.stopAtRouteM = stopAtRouteM;
        }

        private double reach() {
            return accel == 0.0 ? 0.0 : Math.max(0.0, (target - v0) / accel);
        }

        double routeDistance() {
            double dt = sim.time() - t0;
            double r = Math.min(dt, reach());
            return s0 + v0 * r + 0.5 * accel * r * r + target * (dt - r);
        }

        @Override
        public TrainCharacteristics trainCharacteristics() {
            return characteristics;
        }

        @Override
        public HostCapabilities hostCapabilities() {
            return HostCapabilities.paperHost().withReplanningWithinPeriod(true);
        }

        @Override
        public double speedMps() {
            double dt = sim.time() - t0;
            return dt >= reach() ? target : v0 + accel * dt;
        }

        @Override
        public void driveMps(double accelerationMps2, double speedMps) {
            s0 = routeDistance();
            v0 = speedMps();
            t0 = sim.time();
            accel = accelerationMps2;
            target = speedMps;
        }

        @Override
        public Object trackKey() {
            return route.trackAt(routeDistance()).shape();
        }

        @Override
        public double headOffsetM() {
            return route.offsetAt(routeDistance());
        }

        @Override
        public TrackRoute wayRoute() {
            return route;
        }

        @Override
        public double wayDistanceM() {
            return routeDistance();
        }

        @Override
        public double stopDistanceM() {
            return stopAtRouteM - routeDistance();
        }

        @Override
        public boolean requestReplanS(double delayS) {
            if (recalculation != null) {
                recalculation.cancel();
            }
            recalculation = sim.schedule(delayS, () -> {
                recalculation = null;
                TrainDynamics.getInstance().recalculate(this, sim.time());
            });
            return true;
        }
    }

    private static RailwayNetwork line(RailwayTrack[] out) {
        RailwayNetwork net = new RailwayNetwork();
        out[0] = net.addTrack("approach", ShapePolyLine.of(0, 0, 1500, 0));
        out[1] = net.addTrack("curve", ShapePolyLine.of(1500, 0, 2000, 120, 2500, 0));
        out[2] = net.addTrack("station", ShapePolyLine.of(2500, 0, 6000, 0));
        net.addSwitch("s1", out[0].end(), out[1].start());
        net.addSwitch("s2", out[1].end(), out[2].start());
        return net;
    }

    private static void register(RailwayTrack[] t) {
        TrainDynamics td = TrainDynamics.getInstance();
        td.addArc(t[1].shape(), 600);
        td.addGradient(t[2].shape(), 4.0);
    }

    /** Samples (time, route distance, speed) at every calculation. */
    private static List<double[]> foreignRun() {
        Simulation sim = new Simulation(1);
        RailwayTrack[] t = new RailwayTrack[3];
        RailwayNetwork net = line(t);
        TrackRoute route = net.route(t[0], t[1], t[2]);
        double target = route.distanceOf(t[2], TARGET_M - 2500);
        ForeignTrain train = new ForeignTrain(TestTrains.osrdStandard(), sim, route, 500.0, target);
        List<double[]> samples = new ArrayList<>();
        sim.runAsCurrent(() -> {
            register(t);
            TrainDynamics.getInstance().addTrain(train);
            TrainDynamics.getInstance().accelerate(train, 25.0);
        });
        sim.scheduleCyclic(0, 1, () -> {
            samples.add(new double[] {sim.time(), train.routeDistance(), train.speedMps()});
            TrainDynamics.getInstance().calculateSpeeds(sim.time());
        });
        sim.runUntil(400);
        return samples;
    }

    private static List<double[]> dynTrainRun() {
        Simulation sim = new Simulation(1);
        RailwayTrack[] t = new RailwayTrack[3];
        RailwayNetwork net = line(t);
        RailModel model = RailModel.create(sim, net);
        List<DynTrain> trains = new ArrayList<>();
        TrainSource<DynTrain> source = new TrainSource<>(model, "source",
                () -> new DynTrain(model, "dyn", TestTrains.osrdStandard()))
                .entry(t[0], 500, Direction.FORWARD).arrivalTimes(0.0).onExit(tr -> {
                    trains.add(tr);
                    TrainDynamics.getInstance().addTrain(tr);
                });
        source.connect(new TrainMoveTo<DynTrain>(model, "to the station").target(t[2], TARGET_M - 2500)
                .cruiseSpeedMps(25)).connect(new TrainDispose<DynTrain>(model, "exit"));
        List<double[]> samples = new ArrayList<>();
        sim.runAsCurrent(() -> register(t));
        sim.scheduleCyclic(0, 1, () -> {
            if (!trains.isEmpty() && trains.get(0).isOnNetwork()) {
                samples.add(new double[] {sim.time(), trains.get(0).getRouteDistance(), trains.get(0).getSpeed()});
            }
            TrainDynamics.getInstance().calculateSpeeds(sim.time());
        });
        sim.runUntil(400);
        return samples;
    }

    @Test
    void aForeignTrainTypeFollowsTheSameTrajectoryAsADynTrain() {
        List<double[]> foreign = foreignRun();
        List<double[]> dyn = dynTrainRun();
        int compared = 0;
        double maxDiff = 0.0;
        for (double[] d : dyn) {
            for (double[] f : foreign) {
                if (f[0] == d[0]) {
                    maxDiff = Math.max(maxDiff, Math.abs(f[1] - d[1]));
                    assertEquals(d[1], f[1], 1e-6, "route distance at " + d[0] + " s");
                    assertEquals(d[2], f[2], 1e-6, "speed at " + d[0] + " s");
                    compared++;
                }
            }
        }
        // The DynTrain leaves for the dispose on arrival, so samples run until it stands at the target.
        assertTrue(compared > 150, "compared " + compared);
        double[] end = foreign.get(foreign.size() - 1);
        assertEquals(0.0, end[2], "stands still");
        RailwayTrack[] t = new RailwayTrack[3];
        double target = line(t).route(t[0], t[1], t[2]).distanceOf(t[2], TARGET_M - 2500);
        assertEquals(target, end[1], STOP_M, "stands exactly at the stop point");
        System.out.printf("foreign train type vs DynTrain: %d samples, max position difference %.3g m%n", compared,
                maxDiff);
    }
}
