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

/**
 * The whole running-time calculation of each reference train on railtoolkit's {@code realworld.yaml}
 * (101.8 km, East Saxony), with default settings (point mass, RK4, 1 s steps, exact events). The
 * baseline is one RK4 step of the same train, so a calculation reads as a number of steps.
 *
 * <p>Run from the project directory: the reference data is read from {@code ../shared/reference}.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class RunningTimeBenchmark {

    /** Train file under ../shared/reference. */
    @Param({"railtoolkit/trains/freight.yaml", "railtoolkit/trains/local.yaml",
            "railtoolkit/trains/longdistance.yaml", "osrd/standard_train.json"})
    public String train;

    private TrainCharacteristics characteristics;
    private Route route;
    private RunningTimeCalculator calculator;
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
        calculator = RunningTimeCalculator.withDefaults();
        equation = new MotionEquation(characteristics,
                route.trackProfile().resistance(calculator.massModel(), characteristics.lengthM()));
    }

    /** @return the fastest run over 101.8 km */
    @Benchmark
    public RunningTimeResult realworld() {
        return calculator.calculate(characteristics, route);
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
