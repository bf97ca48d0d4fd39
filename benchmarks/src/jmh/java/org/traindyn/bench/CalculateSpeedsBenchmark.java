package org.traindyn.bench;

import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.host.HostCapabilities;
import org.traindyn.host.TrainHost;
import org.traindyn.Vehicle;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.units.Speed;

/**
 * {@code TrainDynamics.calculateSpeeds} over 1, 100 and 10,000 trains of two types, each on its own track with
 * a curve or a gradient registered on some, required speeds changing every minute so that trains
 * accelerate, cruise and brake ({@code required=changing}), or set once so that the plans hold once the trains have
 * reached them ({@code required=steady}). One operation is one calculation of all trains (1 s of model time);
 * train-steps per second = trains × operations per second. The baseline is one RK4 step.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
public class CalculateSpeedsBenchmark {

    /** Number of trains moved by one TrainDynamics. */
    @Param({"1", "100", "10000"})
    public int trains;

    /**
     * "changing": every train's required speed changes once a minute (so that trains accelerate, cruise and brake);
     * "steady": set once, so that after a few minutes every train holds its speed and its plan holds.
     */
    @Param({"changing"})
    public String required;

    private TrainDynamics dynamics;
    private BenchHost[] hosts;
    private double time;
    private long calls;
    private boolean steady;
    private MotionEquation equation;
    private final MotionIntegrator rk4 = new RungeKutta4Integrator();
    private final double[] y = new double[MotionIntegrator.STATE_SIZE];

    /** A freight-like and a passenger-like train, alternating. */
    static TrainCharacteristics characteristics(int i) {
        double vmax = i % 2 == 0 ? 33.3 : 44.4;
        double mass = i % 2 == 0 ? 1_200_000 : 450_000;
        int n = 41;
        double[] v = new double[n];
        double[] f = new double[n];
        for (int k = 0; k < n; k++) {
            v[k] = vmax * k / (n - 1);
            f[k] = Math.min(300_000, 300_000 * 12.0 / Math.max(v[k], 1e-9));
        }
        return TrainCharacteristics.builder("bench " + i)
                .vehicle(Vehicle.tractionUnit("unit").massKg(mass).lengthM(300).maxSpeed(Speed.ofMps(vmax)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(v, f))
                .resistance(new DavisResistance(0.0015 * mass * 9.81, 0.0002 * mass / 10, 8.0))
                .brakingDecelerationMps2(0.5)
                .build();
    }

    /** Builds the trains and registers their tracks once per trial. */
    @Setup(Level.Trial)
    public void setUp() {
        dynamics = new TrainDynamics();
        if (!required.equals("changing") && !required.equals("steady")) {
            throw new IllegalArgumentException("required must be changing or steady, was " + required);
        }
        steady = required.equals("steady");
        hosts = new BenchHost[trains];
        // Trains of a model come in a few types that share their characteristics.
        TrainCharacteristics[] types = {characteristics(0), characteristics(1)};
        for (int i = 0; i < trains; i++) {
            ShapePolyLine shape = ShapePolyLine.of(0, i * 10.0, 1e7, i * 10.0);
            if (i % 3 == 0) {
                dynamics.addArc(shape, 600 + i % 7 * 100);
            }
            if (i % 3 == 1) {
                dynamics.addGradient(shape, (i % 11) - 5);
            }
            hosts[i] = new BenchHost(types[i % 2], shape, i);
            dynamics.addTrain(hosts[i]);
            dynamics.accelerate(hosts[i], 10.0 + i % 20);
        }
        equation = new MotionEquation(characteristics(0), TrackResistance.LEVEL);
    }

    /** @return the dynamics after one more calculation of every train */
    @Benchmark
    public TrainDynamics calculateSpeeds() {
        time += 1.0;
        for (BenchHost h : hosts) {
            h.clock = time;
        }
        if (++calls % 60 == 0 && !steady) {
            for (int i = 0; i < hosts.length; i++) {
                dynamics.accelerate(hosts[i], 5.0 + (calls / 60 + i) % 25);
            }
        }
        dynamics.calculateSpeeds(time);
        return dynamics;
    }

    /** @return the state after one RK4 step of 1 s, the baseline */
    @Benchmark
    public double[] baselineOneRk4Step() {
        y[0] = 1000.0;
        y[1] = 20.0;
        y[2] = 0.0;
        rk4.step(equation, DrivingMode.ACCELERATING, y, 1.0);
        return y;
    }

    /** A host that moves with constant acceleration between calculations, allocation-free. */
    static final class BenchHost implements TrainHost {
        private final TrainCharacteristics characteristics;
        private final ShapePolyLine shape;
        private final int id;
        double clock;
        private double t0;
        private double s0;
        private double v0;
        private double accel;
        private double target;

        BenchHost(TrainCharacteristics characteristics, ShapePolyLine shape, int id) {
            this.characteristics = characteristics;
            this.shape = shape;
            this.id = id;
        }

        private double reach() {
            return accel == 0.0 ? 0.0 : Math.max(0.0, (target - v0) / accel);
        }

        private double position() {
            double dt = clock - t0;
            double r = Math.min(dt, reach());
            return s0 + v0 * r + 0.5 * accel * r * r + target * (dt - r);
        }

        @Override
        public double speedMps() {
            double dt = clock - t0;
            return dt >= reach() ? target : v0 + accel * dt;
        }

        @Override
        public void driveMps(double accelerationMps2, double speedMps) {
            s0 = position();
            v0 = speedMps();
            t0 = clock;
            accel = accelerationMps2;
            target = speedMps;
        }

        @Override
        public TrainCharacteristics trainCharacteristics() {
            return characteristics;
        }

        @Override
        public HostCapabilities hostCapabilities() {
            return HostCapabilities.paperHost();
        }

        @Override
        public Object trackKey() {
            return shape;
        }

        @Override
        public double headOffsetM() {
            return position();
        }

        @Override
        public String toString() {
            return "bench train " + id;
        }
    }
}
