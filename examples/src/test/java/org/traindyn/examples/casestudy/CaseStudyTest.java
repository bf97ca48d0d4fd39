package org.traindyn.examples.casestudy;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.STOP_M;
import static org.traindyn.testing.Tolerances.TIME_ROUNDING_S;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.traindyn.physics.DrivingMode;

/** A 40-minute run of the case study: stops, spacing, the flow of trains and reproducibility. */
class CaseStudyTest {

    static final double SHORT_S = 2400.0;
    private static CaseStudyResult dyn;

    /** The default scenario cut to 40 min, with a snapshot every 20 s. */
    static Scenario shortScenario() {
        Scenario d = Scenario.DEFAULTS.withDuration(SHORT_S);
        double[] snaps = new double[(int) (SHORT_S / 20.0)];
        for (int i = 0; i < snaps.length; i++) {
            snaps[i] = 20.0 * (i + 1);
        }
        return new Scenario(d.seed, d.durationS, d.arrivalsUntilS, d.interarrivalMinS, d.interarrivalMaxS, d.weights,
                d.entrySpeedKmh, d.lineSpeedKmh, d.dwellStationAS, d.dwellRegionalS, d.calculationPeriodS, snaps,
                d.constantAccelerationMps2, d.constantDecelerationMps2);
    }

    @BeforeAll
    static void run() {
        dyn = new CaseStudyModel(shortScenario(), TrainCatalog.load(), Kinematics.DYNAMICS).run(t -> { });
    }

    @Test
    void everyTrainStoppedAtAStandsWithinHalfAMetreOfItsStopPointAtExactlyZeroSpeed() {
        int stopped = 0;
        for (TrainRecord t : dyn.trains()) {
            if (Double.isFinite(t.arrivalS(0))) {
                stopped++;
                assertTrue(Math.abs(t.stopErrorAM()) <= STOP_M, t.name() + " stands " + t.stopErrorAM() + " m off");
                assertEquals(0.0, t.arrivalSpeedAMps(), t.name() + " arrived at A moving");
                assertTrue(t.platform().startsWith("A"), t.name() + " stopped on " + t.platform());
            }
        }
        assertTrue(stopped >= 4, "only " + stopped + " trains reached A in 40 min");
    }

    @Test
    void noTwoTrainsEverOverlap() {
        assertEquals(0, dyn.collisions(), "overlaps found after the calculations");
        assertEquals(SHORT_S / dyn.scenario().calculationPeriodS() + 1, dyn.calculations(), 0.0);
    }

    @Test
    void everyTrainMadeWasDisposedOrIsStillOnTheNetwork() {
        assertTrue(dyn.arrivals() > 0);
        assertEquals(dyn.arrivals(), dyn.entered(), "trains still waiting at the source");
        assertEquals(dyn.entered(), dyn.disposed() + dyn.onNetworkAtEnd());
        long finished = dyn.trains().stream().filter(t -> Double.isFinite(t.exitS())).count();
        assertEquals(dyn.disposed(), finished);
        assertTrue(dyn.disposed() >= 2 && dyn.onNetworkAtEnd() >= 1, "a short run ends with trains on the line");
    }

    /** Regression: a route that ran over A2 and back through the east switch into A1 made heads go backwards. */
    @Test
    void headsOnlyEverMoveForwardAlongTheLine() {
        for (TrainRecord t : dyn.trains()) {
            double[] s = t.positions();
            for (int i = 1; i < s.length; i++) {
                assertTrue(s[i] >= s[i - 1] - 1e-6, t.name() + " moved back from " + s[i - 1] + " to " + s[i] + " m");
            }
        }
    }

    @Test
    void throughTrainsPassBAndCAndRegionalTrainsStopThere() {
        for (TrainRecord t : dyn.trains()) {
            if (!Double.isFinite(t.exitS())) {
                continue;
            }
            for (int st = 1; st <= 2; st++) {
                double dwell = t.departureS(st) - t.arrivalS(st);
                assertEquals(t.type().stopsAtBAndC() ? dyn.scenario().dwellRegionalS : 0.0, dwell, TIME_ROUNDING_S,
                        t.name() + " at " + Topology.STATIONS.get(st));
            }
            assertTrue(t.tractionEnergyKWh() > 0.0);
        }
    }

    @Test
    void snapshotsShowTrainsBrakingAndAccelerating() {
        List<DrivingMode> modes = new ArrayList<>();
        for (Snapshot s : dyn.snapshots()) {
            s.bodies().forEach(b -> modes.add(b.mode()));
        }
        assertTrue(modes.contains(DrivingMode.BRAKING));
        assertTrue(modes.contains(DrivingMode.ACCELERATING));
    }

    /**
     * Regression: a DynTrain halting between two calculations once made Train's milestone event
     * reschedule itself 1e-9 s later until the next calculation (~10^8 events per halt).
     */
    @Test
    void haltsBetweenCalculationsCostAFewEventsNotMillions() {
        // Two cyclic events a second plus a few per train and move; the loop cost ~10^8 per halt.
        assertTrue(dyn.events() < 20 * SHORT_S, dyn.events() + " events in " + SHORT_S + " s");
    }

    @Test
    void theSameSeedGivesTheSameCsvByteForByte() {
        String again = TrajectoryCsv.of(new CaseStudyModel(shortScenario(), TrainCatalog.load(), Kinematics.DYNAMICS)
                .run(t -> { }));
        String first = TrajectoryCsv.of(dyn);
        assertTrue(first.startsWith(TrajectoryCsv.HEADER + "\n"));
        assertArrayEquals(first.getBytes(java.nio.charset.StandardCharsets.UTF_8),
                again.getBytes(java.nio.charset.StandardCharsets.UTF_8));
    }

    @Test
    void theConstantRateRunSeesTheSameTraffic() {
        CaseStudyResult c = new CaseStudyModel(shortScenario(), TrainCatalog.load(), Kinematics.CONSTANT_ACCELERATION)
                .run(t -> { });
        assertEquals(dyn.trains().size(), c.trains().size());
        for (int i = 0; i < c.trains().size(); i++) {
            assertEquals(dyn.trains().get(i).name(), c.trains().get(i).name());
            assertEquals(dyn.trains().get(i).entryS(), c.trains().get(i).entryS(), TIME_ROUNDING_S);
        }
        assertEquals(0, c.collisions());
    }
}
