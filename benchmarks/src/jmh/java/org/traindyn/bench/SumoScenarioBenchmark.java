package org.traindyn.bench;

import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;
import org.traindyn.examples.sumo.SumoLineScenario;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;

/**
 * The scenario of issue 11 without SUMO (bench/vs-sumo.sh runs it beside SUMO): one 100 km single track, 400
 * ICE1 one every 30 s from 0 m/s, a calculation every second or event-driven ({@code way}), on moving block or
 * with a signal every 2 km.
 * One operation is the whole run from a fresh model (built outside the measurement) until the last train has
 * left; each iteration prints its train-steps (trains on the network summed over the calculations, as SUMO counts
 * vehicle updates), train-steps per second and bytes allocated per train-step. The baseline is one RK4 step.
 */
@State(Scope.Thread)
public class SumoScenarioBenchmark {

    private MotionEquation equation;
    private final MotionIntegrator rk4 = new RungeKutta4Integrator();
    private final double[] y = new double[MotionIntegrator.STATE_SIZE];

    /** A fresh model of the scenario for each iteration. */
    @State(Scope.Thread)
    public static class Model {

        /** 0 for moving block, else the distance between signals, m. */
        @Param({"0", "2000"})
        public double signalSpacingM;

        /**
         * {@code cyclic}: the paper's way (a calculation every second, RK4, every train supervised every second);
         * {@code event-driven}: planned in closed form, no calculation, supervised at events; {@code
         * event-driven-cyclic-supervision}: the same, every train supervised every second; {@code
         * event-driven-following}: event-driven, the followers planned against the motion of the train ahead over
         * 240 s ({@code TrainDynamics.setFollowingHorizon}).
         */
        @Param({"cyclic", "event-driven", "event-driven-cyclic-supervision", "event-driven-following"})
        public String way;

        SumoLineScenario.Run run;
        SumoLineScenario.Result result;
        private long startNanos;
        private long startBytes;

        /** Builds the model; the measurement starts after it. */
        @Setup(Level.Iteration)
        public void setUp() {
            run = way.equals("cyclic") ? SumoLineScenario.build(SumoLineScenario.TRAINS, signalSpacingM)
                    : SumoLineScenario.buildEventDriven(SumoLineScenario.TRAINS, signalSpacingM, null,
                            !way.equals("event-driven-cyclic-supervision"));
            if (way.equals("event-driven-following")) {
                run.followingHorizon(240.0);
            }
            startBytes = ScalingBenchmark.allocatedBytes();
            startNanos = System.nanoTime();
        }

        /** Prints the iteration's train-steps per second and bytes per train-step. */
        @TearDown(Level.Iteration)
        public void tearDown() {
            double ns = System.nanoTime() - startNanos;
            double bytes = ScalingBenchmark.allocatedBytes() - startBytes;
            long steps = result.trainSteps();
            System.out.printf(Locale.ROOT, "%n%s, %s: last exit %.3f s, %d train-steps, %.0f train-steps/s, %.1f bytes"
                            + " per train-step%n", signalSpacingM > 0 ? "signals every " + signalSpacingM + " m"
                            : "moving block", way, result.endS(), steps, steps / (ns * 1e-9), bytes / steps);
        }
    }

    /**
     * @param m a fresh model
     * @return the result of the whole run
     */
    @Benchmark
    @BenchmarkMode(Mode.SingleShotTime)
    @OutputTimeUnit(TimeUnit.MILLISECONDS)
    @Warmup(iterations = 1, batchSize = 1)
    @Measurement(iterations = 3, batchSize = 1)
    public SumoLineScenario.Result scenario(Model m) {
        m.result = m.run.run();
        return m.result;
    }

    /** Prepares the baseline's equation. */
    @Setup(Level.Trial)
    public void setUpBaseline() {
        equation = new MotionEquation(SumoLineScenario.ice1(), TrackResistance.LEVEL);
    }

    /** @return the state after one RK4 step of 1 s, the baseline */
    @Benchmark
    @BenchmarkMode(Mode.AverageTime)
    @OutputTimeUnit(TimeUnit.NANOSECONDS)
    public double[] baselineOneRk4Step() {
        y[0] = 1000.0;
        y[1] = 20.0;
        y[2] = 0.0;
        rk4.step(equation, DrivingMode.ACCELERATING, y, 1.0);
        return y;
    }
}
