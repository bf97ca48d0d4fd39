package org.traindyn.bench;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.List;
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
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.examples.sumo.SumoLineScenario;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackPosition;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;

/**
 * The cost of one train-step of a whole simulation through the public API as the number of trains grows:
 * 10, 100, 1,000 and 10,000 {@link DynTrain}s (SUMO's ICE1) on moving block, with {@code calculateSpeeds} in a
 * cyclic event of 1 s (the paper's usage) and the rail model's supervision (cyclic, or at events: {@code
 * supervision=events}), or event-driven ({@code supervision=event-driven}: closed form, at events, no cyclic
 * calculation; then the cost per kernel event is the figure to read), either all on one line (one track,
 * 4 km apart) or on a network of ten lines (one more for every 1,000 trains beyond 10,000), each a chain of 50 km
 * tracks joined at joints (trains cross from
 * track to track: reservations of switches, releases behind the rear). Every train changes its required
 * speed once a minute (20 to 40 m/s in steps of 5, a sixtieth of the trains each second), so that at any
 * time some accelerate, some brake and most hold their speed.
 *
 * <p>One operation is {@value Model#SECONDS} s of model time from a fresh model (built outside the measurement,
 * trains already running): ns per train-step = the score in ms × 10⁶ / ({@value Model#SECONDS} × trains). Each
 * iteration also prints ns per train-step, train-steps per second and bytes allocated per train-step (thread
 * allocation counter), and the first the heap retained per train. The baseline is one RK4 step.
 */
@State(Scope.Thread)
public class ScalingBenchmark {

    private MotionEquation equation;
    private final MotionIntegrator rk4 = new RungeKutta4Integrator();
    private final double[] y = new double[MotionIntegrator.STATE_SIZE];

    /** A fresh model for each iteration, of the trains and layout given. */
    @State(Scope.Thread)
    public static class Model {

        /** Model time of one operation, s. */
        static final int SECONDS = 300;
        private static final double SPACING_M = 4_000.0;
        private static final double SEGMENT_M = 50_000.0;
        private static final int LINES = 10;
        /** Trains a line of the network holds at most: beyond 10,000 trains the network has more lines, not longer. */
        private static final int TRAINS_PER_LINE = 1_000;
        /**
         * Train-steps simulated before the first iteration, whatever the size: the JIT has then compiled the same
         * code for every size. A warm-up of whole iterations does not do that: with {@code -wi 1} a model of 10
         * trains ran 3,000 train-steps before it was measured, one of 10,000 three million, and the small models
         * were measured in the interpreter and at the first tiers (8–10 µs per train-step, 1 µs once warm).
         */
        static final long WARM_UP_TRAIN_STEPS = 3_000_000L;

        /** Trains on the network. */
        @Param({"10", "100", "1000", "10000"})
        public int trains;

        /** {@code line}: one track; {@code network}: ten lines of 50 km tracks (more beyond 10,000 trains). */
        @Param({"line", "network"})
        public String layout;

        /**
         * {@code cyclic}: every train supervised every second; {@code events}: {@link RailModel#superviseAtEvents()};
         * both with {@code calculateSpeeds} every second. {@code event-driven}: planned in closed form
         * ({@link TrainDynamics#setClosedForm}), supervised at events, no cyclic calculation (the README's
         * event-driven way): each train touched at its own events only.
         */
        @Param({"cyclic", "events", "event-driven"})
        public String supervision;

        private Simulation sim;
        private final List<DynTrain> all = new ArrayList<>();
        private long startNanos;
        private long startBytes;
        private long startCpuNanos;
        private long startEvents;
        private boolean memoryPrinted;

        /** Runs fresh models of this size until {@link #WARM_UP_TRAIN_STEPS} train-steps have been simulated. */
        @Setup(Level.Trial)
        public void warmUp() {
            for (long steps = 0; steps < WARM_UP_TRAIN_STEPS; steps += (long) trains * SECONDS) {
                build();
                sim.runUntil(1.0 + SECONDS);
            }
            sim = null;
            all.clear();
        }

        /** Builds a fresh model with every train running, then starts the counters. */
        @Setup(Level.Iteration)
        public void setUp() {
            long heapBefore = memoryPrinted ? 0 : usedHeap();
            build();
            sim.runUntil(1.0); // the first calculation and supervision: every train planned, every list made
            if (!memoryPrinted) {
                memoryPrinted = true;
                System.out.printf(Locale.ROOT, "%n%d trains (%s, %s): %.0f bytes of heap retained per train%n", trains,
                        layout, supervision, (usedHeap() - heapBefore) / (double) trains);
            }
            startBytes = allocatedBytes();
            startEvents = sim.firedEvents();
            startCpuNanos = cpuNanos();
            startNanos = System.nanoTime();
        }

        /** Prints this iteration's figures per train-step. */
        @TearDown(Level.Iteration)
        public void tearDown() {
            double ns = System.nanoTime() - startNanos;
            double cpu = cpuNanos() - startCpuNanos;
            double bytes = allocatedBytes() - startBytes;
            double events = sim.firedEvents() - startEvents;
            double steps = (double) trains * SECONDS;
            System.out.printf(Locale.ROOT, "%n%d trains (%s, %s): %.1f ns per train-step (%.1f ns of CPU), %.0f"
                    + " train-steps/s (%.0f per CPU second), %.1f bytes per train-step; %.3f events per train-step,"
                    + " %.1f ns of CPU per event%n", trains, layout, supervision,
                    ns / steps, cpu / steps,
                    steps / (ns * 1e-9), steps / (cpu * 1e-9), bytes / steps, events / steps, cpu / events);
            sim = null;
            all.clear();
        }

        private void build() {
            sim = new Simulation(7);
            RailwayNetwork net = new RailwayNetwork();
            TrainCharacteristics ice1 = SumoLineScenario.ice1();
            // More trains on the network make more lines, not longer ones, so that the routes keep their length.
            int lines = layout.equals("line") ? 1
                    : Math.max(Math.min(LINES, trains), (trains + TRAINS_PER_LINE - 1) / TRAINS_PER_LINE);
            int perLine = (trains + lines - 1) / lines;
            double lineM = perLine * SPACING_M + 40_000.0;
            List<List<RailwayTrack>> tracks = new ArrayList<>();
            for (int j = 0; j < lines; j++) {
                List<RailwayTrack> line = new ArrayList<>();
                double segment = layout.equals("line") ? lineM : SEGMENT_M;
                int n = (int) Math.ceil(lineM / segment);
                for (int k = 0; k < n; k++) {
                    line.add(net.addTrack("L" + j + "." + k, ShapePolyLine.of(k * segment, j * 1000.0,
                            (k + 1) * segment, j * 1000.0)));
                    if (k > 0) {
                        net.addJoint("J" + j + "." + k, line.get(k - 1).end(), line.get(k).start());
                    }
                }
                tracks.add(line);
            }
            RailModel model = RailModel.create(sim, net);
            boolean eventDriven = supervision.equals("event-driven");
            if (supervision.equals("events") || eventDriven) {
                model.superviseAtEvents();
            }
            sim.runAsCurrent(() -> {
                TrainDynamics td = TrainDynamics.getInstance();
                if (eventDriven) {
                    td.setClosedForm(true);
                }
                int made = 0;
                for (int j = 0; j < lines; j++) {
                    List<RailwayTrack> line = tracks.get(j);
                    RailwayTrack last = line.get(line.size() - 1);
                    // The front train first, so that each enters behind the one before on moving block.
                    for (int k = Math.min(perLine, trains - made) - 1; k >= 0; k--) {
                        double head = 1_000.0 + k * SPACING_M;
                        double segment = layout.equals("line") ? lineM : SEGMENT_M;
                        RailwayTrack on = line.get((int) (head / segment));
                        DynTrain t = new DynTrain(model, "T" + j + "." + k, ice1);
                        int i = all.size();
                        double v = speed(0, i);
                        t.enter(TrackPosition.of(on, head - (int) (head / segment) * segment, Direction.FORWARD), v);
                        td.addTrain(t);
                        t.startMove(t.routeTo(last, Double.NaN), ice1.maxSpeedMps(), false, () -> { });
                        td.accelerate(t, v);
                        all.add(t);
                    }
                    made += Math.min(perLine, trains - made);
                }
            });
            if (!eventDriven) {
                sim.scheduleCyclic(0, 1.0, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
            }
            sim.scheduleCyclic(0.5, 1.0, () -> {
                int second = (int) Math.floor(sim.time());
                TrainDynamics td = TrainDynamics.getInstance();
                for (int i = second % 60; i < all.size(); i += 60) {
                    if (td.contains(all.get(i))) {
                        td.accelerate(all.get(i), speed(second / 60 + 1, i));
                    }
                }
            });
        }

        /** The required speed of train i in minute m: 20 to 40 m/s, a step of 5 m/s a minute. */
        private static double speed(int minute, int i) {
            return 20.0 + 5.0 * ((minute + i) % 5);
        }

        }

    /**
     * @param m the model
     * @return the simulation after {@value Model#SECONDS} s more of model time
     */
    @Benchmark
    @BenchmarkMode(Mode.SingleShotTime)
    @OutputTimeUnit(TimeUnit.MILLISECONDS)
    @Warmup(iterations = 3, batchSize = 1)
    @Measurement(iterations = 5, batchSize = 1)
    public Simulation simulate(Model m) {
        m.sim.runUntil(m.sim.time() + Model.SECONDS);
        return m.sim;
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

    /** @return the heap in use after garbage collection, bytes */
    static long usedHeap() {
        for (int i = 0; i < 3; i++) {
            System.gc();
        }
        Runtime rt = Runtime.getRuntime();
        return rt.totalMemory() - rt.freeMemory();
    }

    /** @return the CPU time of the calling thread, ns (the machine is shared: wall time counts other work too) */
    static long cpuNanos() {
        java.lang.management.ThreadMXBean b = ManagementFactory.getThreadMXBean();
        return b.isCurrentThreadCpuTimeSupported() ? b.getCurrentThreadCpuTime() : 0L;
    }

    /** @return the bytes allocated by the calling thread so far */
    static long allocatedBytes() {
        java.lang.management.ThreadMXBean b = ManagementFactory.getThreadMXBean();
        return b instanceof com.sun.management.ThreadMXBean
                ? ((com.sun.management.ThreadMXBean) b).getThreadAllocatedBytes(Thread.currentThread().getId()) : 0L;
    }
}
