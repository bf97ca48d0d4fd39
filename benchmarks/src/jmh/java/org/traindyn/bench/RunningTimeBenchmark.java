package org.traindyn.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.traindyn.TrainCharacteristics;
import org.traindyn.io.DataFiles;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.Trajectory;

/**
 * The whole running-time calculation of each reference train on railtoolkit's {@code realworld.yaml} (101.8 km, East
 * Saxony), point mass: with the default settings ({@code calculation=default}: the motion in closed form, the
 * trajectory kept and sampled every 2 s when read) or with RK4 at 1 s ({@code calculation=rk4-1s}); the result alone
 * ({@link #realworld}), without its trajectory ({@link #realworldWithoutTrajectory}), and with every sample of its
 * trajectory read ({@link #realworldTrajectoryRead}). The baseline is one RK4 step of the same train, so a calculation
 * reads as a number of steps. The benchmark uses only what every version of the calculator has, so that it runs
 * unchanged on an older commit for a comparison in the same minute.
 *
 * <p>Run from the project directory: the reference data is read from {@code ../shared/reference}.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class RunningTimeBenchmark {

    /** Train file under ../shared/reference. */
    @Param({"railtoolkit/trains/freight.yaml", "railtoolkit/trains/local.yaml",
            "railtoolkit/trains/longdistance.yaml", "osrd/fast_rolling_stock.json"})
    public String train;

    /** "default" ({@code RunningTimeCalculator.withDefaults()}) or "rk4-1s" (RK4, 1 s steps). */
    @Param({"default"})
    public String calculation;

    private TrainCharacteristics characteristics;
    private Route route;
    private RunningTimeCalculator calculator;
    private RunningTimeCalculator withoutTrajectory;
    private MotionEquation equation;
    private final MotionIntegrator rk4 = new RungeKutta4Integrator();
    private final double[] y = new double[MotionIntegrator.STATE_SIZE];

    /** Reads the train and the path once per trial. */
    @Setup
    public void setUp() {
        Path ref = Paths.get("").toAbsolutePath().getParent().resolve("shared/reference");
        if (!Files.isDirectory(ref)) {
            throw new IllegalStateException("run from the project directory: " + ref + " is missing");
        }
        characteristics = DataFiles.readTrain(ref.resolve(train));
        route = DataFiles.readRoute(ref.resolve("railtoolkit/paths/realworld.yaml"));
        switch (calculation) {
            case "default":
                calculator = RunningTimeCalculator.withDefaults();
                break;
            case "rk4-1s":
                calculator = RunningTimeCalculator.withDefaults().withIntegrator(RungeKutta4Integrator::new)
                        .withStepS(1.0);
                break;
            default:
                throw new IllegalArgumentException("calculation must be default or rk4-1s, was " + calculation);
        }
        withoutTrajectory = calculator.withTrajectory(false);
        equation = new MotionEquation(characteristics,
                route.trackProfile().resistance(calculator.massModel(), characteristics.lengthM()));
    }

    /** @return the fastest run over 101.8 km, its trajectory kept (not read) */
    @Benchmark
    public RunningTimeResult realworld() {
        return calculator.calculate(characteristics, route);
    }

    /** @return the fastest run over 101.8 km without its trajectory: running time, timed points, energy */
    @Benchmark
    public RunningTimeResult realworldWithoutTrajectory() {
        return withoutTrajectory.calculate(characteristics, route);
    }

    /** @return the sum of every sample's speed of the fastest run over 101.8 km: the trajectory made and read */
    @Benchmark
    public double realworldTrajectoryRead() {
        Trajectory t = calculator.calculate(characteristics, route).trajectory();
        double sum = 0.0;
        for (int i = 0; i < t.size(); i++) {
            sum += t.speedMps(i);
        }
        return sum;
    }

    /** @return the state after one RK4 step of 1 s, the baseline */
    @Benchmark
    public double[] baselineOneRk4Step() {
        y[0] = 20_000.0;
        y[1] = 20.0;
        y[2] = 0.0;
        rk4.step(equation, DrivingMode.ACCELERATING, y, 1.0);
        return y;
    }
}
