package org.traindyn.operations;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.io.NetworkJson;
import org.traindyn.io.OperationsOutput;
import org.traindyn.io.TimetableJson;

/**
 * Replications of the case study's perturbed day ({@code examples/data/case-study.*.json}): the same seeds give
 * byte-identical outputs, in parallel threads or one after the other; other seeds give other days; the
 * perturbations are drawn as the file says.
 */
class ReplicationsTest {

    static final Path DATA = Paths.get("examples/data");

    static Timetable caseStudy() {
        Infrastructure infra = NetworkJson.read(DATA.resolve("case-study.network.json"));
        return TimetableJson.read(DATA.resolve("case-study.timetable.json"), infra);
    }

    static String outputs(Timetable tt, List<Replication> runs) {
        Punctuality p = Punctuality.of(tt, runs);
        return OperationsOutput.eventsCsv(runs) + OperationsOutput.trajectoriesCsv(runs.get(0))
                + OperationsOutput.punctualityCsv(p.byStation(), "station") + OperationsOutput.punctualityCsv(p.byTrain(), "train")
                + OperationsOutput.propagationCsv(p) + OperationsOutput.replicationsCsv(runs)
                + OperationsOutput.timeDistanceSvg(tt, runs.get(0)) + OperationsOutput.delayDistributionSvg(p);
    }

    @Test
    void theSameSeedsGiveTheSameBytesInParallelOrNot() {
        // The early morning (the first 8 trains, 6:00 to about 8:15) keeps the test short.
        Timetable full = caseStudy();
        Timetable tt = full.withTrains(full.trains().subList(0, 8), true);
        TimetableSimulation sim = TimetableSimulation.of(tt);
        List<Replication> parallel = sim.replicate(7, 3, 2, true, n -> { });
        List<Replication> serial = sim.replicate(7, 3, 1, true, n -> { });
        String a = outputs(tt, parallel);
        assertEquals(a, outputs(tt, serial));
        assertEquals(a, outputs(tt, TimetableSimulation.of(tt).replicate(7, 3, 2, true, n -> { })), "a new simulation too");
        String seed7 = OperationsOutput.eventsCsv(parallel.subList(0, 1)).replaceAll("(?m)^1,7,", "");
        String seed8 = OperationsOutput.eventsCsv(parallel.subList(1, 2)).replaceAll("(?m)^1,8,", "");
        assertNotEquals(seed7, seed8, "seeds 7 and 8 are different days");
        assertEquals(List.of(7L, 8L, 9L), parallel.stream().map(Replication::seed)
                .collect(java.util.stream.Collectors.toList()));
    }

    @Test
    void thePerturbationsAreDrawnAsTheFileSays() {
        // case-study.timetable.json: a third of the entries (share 0.33) late by an exponential delay of mean 180 s.
        Timetable tt = caseStudy();
        int trains = tt.trains().size();
        int seeds = 300;
        int late = 0;
        double sum = 0.0;
        for (long seed = 1; seed <= seeds; seed++) {
            double[][] d = TimetableRun.draws(tt, seed, true);
            for (double[] t : d) {
                if (t[0] > 0.0) {
                    late++;
                    sum += t[0];
                }
            }
            assertEquals(java.util.Arrays.deepToString(d), java.util.Arrays.deepToString(TimetableRun.draws(tt, seed, true)));
        }
        double n = (double) trains * seeds;
        // Binomial: the count lies within 4 standard deviations of 0.33 n; the mean of the delays within 4 standard
        // errors (the standard deviation of an exponential is its mean) of 180 s.
        assertEquals(0.33 * n, late, 4 * Math.sqrt(n * 0.33 * 0.67), "late entries");
        assertEquals(180.0, sum / late, 4 * 180.0 / Math.sqrt(late), "mean entry delay");
        double[][] plain = TimetableRun.draws(tt, 1, false);
        for (double[] t : plain) {
            for (double x : t) {
                assertEquals(0.0, x, 0.0, "nothing drawn as planned");
            }
        }
        System.out.printf("entry delays over %d seeds: %d of %.0f entries late (%.3f), mean %.1f s%n", seeds, late, n,
                late / n, sum / late);
        assertTrue(late > 0);
    }
}
