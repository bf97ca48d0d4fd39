package org.traindyn.blocks;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;
import org.traindyn.TrainDynamics;

/** Randomized properties with fixed seeds: random trains on random chain/station networks. */
class StationPropertiesTest {

    private static StationModel run(long seed) {
        StationModel m = new StationModel(seed, 6, 1.0);
        m.sim.runUntil(6 * 3600);
        return m;
    }

    @ParameterizedTest
    @ValueSource(longs = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12})
    void everyTrainStaysWithinItsLimitsNeverOverlapsAndLeaves(long seed) {
        StationModel m = run(seed);
        assertEquals(6, m.source.arrivals());
        assertEquals(m.source.arrivals(), m.dispose.disposed() + m.model.trains().size() + m.source.waiting(),
                "every train is accounted for");
        assertEquals(6, m.dispose.disposed(), "every train left within the run");
        assertEquals(0, m.model.occupancy().size());
        assertEquals(0, m.sim.callAsCurrent(TrainDynamics::getInstance).trains().size());
        assertTrue(m.trajectory.size() > 100);
    }

    @ParameterizedTest
    @ValueSource(longs = {101, 102, 103, 104, 105, 106, 107, 108})
    void plainTrainsAtConstantRatesKeepTheSameInvariants(long seed) {
        StationModel m = new StationModel(seed, 6, 1.0, false);
        m.sim.runUntil(6 * 3600);
        assertEquals(6, m.dispose.disposed(), "every train left within the run");
        assertEquals(0, m.model.occupancy().size());
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.1, 2.0, 5.0})
    void otherCalculationPeriodsKeepTheInvariants(double period) {
        StationModel m = new StationModel(77, 5, period);
        m.sim.runUntil(6 * 3600);
        assertEquals(5, m.dispose.disposed(), "every train left within the run");
    }

    @Test
    void twoSimulationsInParallelThreadsGiveTheResultsOfRunningThemOneAfterTheOther() throws Exception {
        double[] a = run(21).flatTrajectory();
        double[] b = run(22).flatTrajectory();
        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            Future<double[]> pa = pool.submit(() -> run(21).flatTrajectory());
            Future<double[]> pb = pool.submit(() -> run(22).flatTrajectory());
            assertArrayEquals(a, pa.get(), "seed 21 in parallel");
            assertArrayEquals(b, pb.get(), "seed 22 in parallel");
        } finally {
            pool.shutdown();
        }
    }

    @Test
    void theSameSeedGivesTheSameRunAndAnotherSeedAnotherRun() {
        double[] first = run(33).flatTrajectory();
        assertArrayEquals(first, run(33).flatTrajectory());
        assertFalse(Arrays.equals(first, run(34).flatTrajectory()));
    }
}
