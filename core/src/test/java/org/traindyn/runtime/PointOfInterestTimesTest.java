package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.TIME_ROUNDING_S;

import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

/** Points of interest are timed where the head (or the rear) passes them, in work bounded by what the route needs. */
class PointOfInterestTimesTest {

    private static final RunningTimeCalculator CALC = RunningTimeCalculator.withDefaults();

    /**
     * Asked for in review of the running-time calculation: the work must be bounded by what the route needs.
     * 100,000 points of interest (the most a route may have) on 100 km, half at the rear, with and without the
     * trajectory, each within 5 s.
     */
    @Test
    void aHundredThousandPointsOfInterestAreTimedInBoundedWork() {
        TrainCharacteristics train = TestTrains.osrdStandard();
        Route.Builder b = Route.builder("100k points").section(0, 50_000, Speed.ofKmh(160), 2)
                .section(50_000, 100_000, Speed.ofKmh(200), -2);
        for (int i = 0; i < 100_000; i++) {
            double x = i * 0.99;
            b.pointOfInterest("p" + i, x, i % 2 == 0 ? Route.Measure.FRONT : Route.Measure.REAR);
        }
        Route route = b.build();
        for (boolean keep : new boolean[] {true, false}) {
            long t0 = System.nanoTime();
            RunningTimeResult r = CALC.withTrajectory(keep).calculate(train, route);
            double s = (System.nanoTime() - t0) * 1e-9;
            assertEquals(100_001, r.points().size());
            assertTrue(s < 5.0, "took " + s + " s");
            if (keep) {
                assertInvariantsOnPoints(r);
                // Every point ends a step: the samples are the points plus what the run needs, not more.
                assertTrue(r.trajectory().size() < 100_000 + 2000, r.trajectory().size() + " samples");
            }
        }
    }

    private static void assertInvariantsOnPoints(RunningTimeResult r) {
        double previous = Double.NEGATIVE_INFINITY;
        for (TimedPoint p : r.points()) {
            assertTrue(p.timeS() >= previous, p.name() + " timed before the point before it");
            previous = p.timeS();
            assertTrue(Double.isFinite(p.speedMps()) && p.speedMps() >= 0.0, p.name());
        }
    }

    /**
     * Found in review of the running-time calculation (its build): a point of interest measured at the rear that the
     * rear never reaches (within the train's length of the end) cannot be timed, and is refused with a message.
     */
    @Test
    void aRearPointOfInterestBeyondWhereTheRearEverGetsIsRefusedWithAMessage() {
        TrainCharacteristics train = TestTrains.osrdStandard(); // 400 m
        Route route = Route.builder("rear point").section(0, 10_000, Speed.ofKmh(160), 0)
                .pointOfInterest("late", 9_700, Route.Measure.REAR).build();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> CALC.calculate(train, route));
        assertEquals("route 'rear point': point of interest 'late' at 9700.0 m is measured at the rear, which this"
                + " train (400.0 m long) never gets past: the run ends with its rear at 9600.000 m", e.getMessage());
        // At exactly end - length it is timed, at the arrival.
        Route edge = Route.builder("rear point").section(0, 10_000, Speed.ofKmh(160), 0)
                .pointOfInterest("last", 9_600, Route.Measure.REAR).build();
        RunningTimeResult r = CALC.calculate(train, edge);
        assertEquals(r.runningTimeS(), r.points().stream().filter(p -> p.name().equals("last")).findFirst()
                .orElseThrow(AssertionError::new).timeS(), TIME_ROUNDING_S);
    }
}
