package org.traindyn.bench;

import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.TunnelType;
import org.traindyn.physics.integration.DormandPrinceIntegrator;
import org.traindyn.physics.integration.MotionEvent;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;
import org.traindyn.physics.integration.PaperEulerIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.units.Speed;

/**
 * One integration step of each integrator on the OSRD standard train (DESIGN.md §8: 850 t, ρ 1.05,
 * Davis 5525/244.8/13.2192, effort 450 kN at rest falling linearly to 180 kN at 83.33 m/s, braking
 * 0.5 m/s²) under full traction on a line with a gradient, a curve and a tunnel. The baseline is a
 * single evaluation of the acceleration, so that a step can be read as a number of force evaluations.
 *
 * <p>Every benchmark restarts from the same state so that the train does not drift to the end of the
 * tractive-effort table or of the track while it is measured.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
public class IntegratorStepBenchmark {

    private static final double START_POSITION_M = 12_000.0;
    private static final double START_SPEED_MPS = 25.0;

    private final double[] y = new double[MotionIntegrator.STATE_SIZE];
    private MotionEquation equation;
    private MotionIntegrator euler;
    private MotionIntegrator rk4;
    private MotionIntegrator dormandPrince;
    private MotionPropagator rk4Propagator;
    private MotionEvent[] events;
    private double stepS;
    private double positionM;
    private double speedMps;

    /** Builds the train, the line and the integrators once per trial. */
    @Setup
    public void setUp() {
        // A table on a uniform grid of 100 intervals, as published curves are, rather than two points.
        int n = 101;
        double[] v = new double[n];
        double[] f = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = 83.33 * i / (n - 1);
            f[i] = 450_000.0 - (450_000.0 - 180_000.0) * i / (n - 1);
        }
        TrainCharacteristics train = TrainCharacteristics.builder("OSRD standard train")
                .vehicle(Vehicle.tractionUnit("standard").massTonnes(850).rotatingMassFactor(1.05).lengthM(400)
                        .maxSpeed(Speed.ofMps(83.33)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(v, f))
                .resistance(new DavisResistance(5525.0, 244.8, 13.2192))
                .brakingDecelerationMps2(0.5)
                .build();
        TrackProfile line = TrackProfile.builder()
                .gradient(0, 5_000, 5).gradient(5_000, 15_000, -3).gradient(15_000, 30_000, 8)
                .curve(10_000, 14_000, 800).tunnel(11_000, 13_000, TunnelType.DOUBLE_TRACK)
                .build();
        equation = new MotionEquation(train, line.resistance(MassModel.POINT_MASS, train.lengthM()));
        euler = new PaperEulerIntegrator();
        rk4 = new RungeKutta4Integrator();
        dormandPrince = new DormandPrinceIntegrator();
        rk4Propagator = new MotionPropagator(new RungeKutta4Integrator());
        // Events that are watched but not reached within the step: the cost of checking them.
        events = new MotionEvent[] {MotionEvent.speedReaches(40.0), MotionEvent.positionReaches(13_500.0)};
        stepS = 1.0;
        positionM = START_POSITION_M;
        speedMps = START_SPEED_MPS;
    }

    private double[] reset() {
        y[MotionIntegrator.POSITION] = positionM;
        y[MotionIntegrator.SPEED] = speedMps;
        y[MotionIntegrator.WORK] = 0.0;
        return y;
    }

    /**
     * One evaluation of dv/dt (traction, vehicle and track resistance): the unit of the other figures.
     *
     * @return the acceleration, m/s²
     */
    @Benchmark
    public double baselineAcceleration() {
        double[] state = reset();
        return equation.acceleration(DrivingMode.ACCELERATING, state[MotionIntegrator.POSITION],
                state[MotionIntegrator.SPEED]);
    }

    /**
     * One step of the paper's Euler scheme (one force evaluation).
     *
     * @return the new speed, m/s
     */
    @Benchmark
    public double eulerStep() {
        double[] state = reset();
        euler.step(equation, DrivingMode.ACCELERATING, state, stepS);
        return state[MotionIntegrator.SPEED];
    }

    /**
     * One step of classical Runge–Kutta 4 (four force evaluations).
     *
     * @return the new speed, m/s
     */
    @Benchmark
    public double rk4Step() {
        double[] state = reset();
        rk4.step(equation, DrivingMode.ACCELERATING, state, stepS);
        return state[MotionIntegrator.SPEED];
    }

    /**
     * One RK4 step through the propagator, watching two events that do not happen in the step.
     *
     * @return the new speed, m/s
     */
    @Benchmark
    public double rk4PropagatorStep() {
        double[] state = reset();
        rk4Propagator.advance(equation, DrivingMode.ACCELERATING, state, stepS, events);
        return state[MotionIntegrator.SPEED];
    }

    /**
     * One outer step of adaptive Dormand–Prince 5(4) from Commons Math.
     *
     * @return the new speed, m/s
     */
    @Benchmark
    public double dormandPrinceStep() {
        double[] state = reset();
        dormandPrince.step(equation, DrivingMode.ACCELERATING, state, stepS);
        return state[MotionIntegrator.SPEED];
    }
}
