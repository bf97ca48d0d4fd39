package org.traindyn.bench;

import java.nio.file.Paths;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.traindyn.io.DataFiles;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Replication;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableSimulation;

/**
 * One perturbed replication of a timetable of {@code examples/data} ({@code traindyn simulate}'s work for one seed,
 * no output files): the trains' motion integrated with RK4 every calculation period or planned in closed form
 * ({@code motion}), supervised every period or at events ({@code supervision}). The runs alone are made in the setup.
 * Seeds go round ten, so that an iteration's replications are of different days.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class TimetableReplicationBenchmark {

    /** The network and timetable files' common name in examples/data. */
    @Param({"case-study", "passing-loop"})
    public String timetable;

    /** {@code rk4} or {@code closed-form}. */
    @Param({"rk4", "closed-form"})
    public String motion;

    /** {@code every-period} or {@code at-events}. */
    @Param({"every-period", "at-events"})
    public String supervision;

    private TimetableSimulation simulation;
    private long seed;

    /** Reads the files and makes the runs alone. */
    @Setup
    public void setUp() {
        Infrastructure infra = DataFiles.readInfrastructure(Paths.get("examples/data", timetable + ".network.json"));
        Timetable tt = DataFiles.readTimetable(Paths.get("examples/data", timetable + ".timetable.json"), infra, null);
        simulation = TimetableSimulation.of(tt).withSupervisionAtEvents(supervision.equals("at-events"))
                .withClosedForm(motion.equals("closed-form"));
    }

    /** @return one perturbed replication, its trajectories not kept */
    @Benchmark
    public Replication replication() {
        seed = seed % 10 + 1;
        return simulation.run(seed, true, false);
    }
}
