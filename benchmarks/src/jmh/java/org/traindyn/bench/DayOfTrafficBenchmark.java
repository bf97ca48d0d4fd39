package org.traindyn.bench;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.traindyn.examples.casestudy.CaseStudyModel;
import org.traindyn.examples.casestudy.CaseStudyResult;
import org.traindyn.examples.casestudy.Kinematics;
import org.traindyn.examples.casestudy.Scenario;
import org.traindyn.examples.casestudy.ScenarioJson;
import org.traindyn.examples.casestudy.TrainCatalog;

/**
 * A whole network simulation of a day of traffic (DESIGN.md §9): the case study's three stations
 * with trains arriving every 5–11 minutes for 24 hours (176 trains with seed 7), moved by TrainDynamics
 * with a 1 s calculation event, no output files. Single-shot: one operation is the whole day.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2)
@Measurement(iterations = 5)
@Fork(1)
public class DayOfTrafficBenchmark {

    private Scenario day;
    private TrainCatalog catalog;

    /** A scenario of 24 h with arrivals until 23.5 h; snapshots are not written by the model run. */
    @Setup
    public void setUp() throws IOException {
        Path file = Files.createTempFile("day-of-traffic", ".json");
        Files.writeString(file, "{\"seed\": 7, \"durationS\": 86400, \"arrivalsUntilS\": 84600,"
                + " \"snapshotTimesS\": [3600]}");
        day = ScenarioJson.read(file);
        Files.delete(file);
        catalog = TrainCatalog.load();
    }

    /** @return the day's result with the dynamics */
    @Benchmark
    public CaseStudyResult dayWithDynamics() {
        return new CaseStudyModel(day, catalog, Kinematics.DYNAMICS).run(t -> { });
    }

    /** @return the same day with trains at constant rates, the AnyLogic way (baseline) */
    @Benchmark
    public CaseStudyResult dayAtConstantRates() {
        return new CaseStudyModel(day, catalog, Kinematics.CONSTANT_ACCELERATION).run(t -> { });
    }
}
