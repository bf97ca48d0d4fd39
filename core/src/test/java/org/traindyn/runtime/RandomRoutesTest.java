package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.LIMIT_MPS;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.STOP_M;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.driving.SpeedLimitProfile;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.TunnelType;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

/** Seeded random routes: whatever the line, the run is physical and meets every constraint. */
class RandomRoutesTest {

    private static Route randomRoute(Random rnd, int n) {
        Route.Builder b = Route.builder("random " + n);
        double x = 0.0;
        int sections = 3 + rnd.nextInt(25);
        for (int i = 0; i < sections; i++) {
            double len = 50 + rnd.nextDouble() * 2500;
            double limit = 30 + rnd.nextInt(18) * 10;
            double gradient = Math.round((rnd.nextDouble() * 20 - 10) * 10) / 10.0;
            double radius = rnd.nextInt(4) == 0 ? 250 + rnd.nextInt(20) * 100 : 0;
            TunnelType tunnel = rnd.nextInt(6) == 0 ? TunnelType.SINGLE_TRACK : TunnelType.NONE;
            b.section(Route.Section.of(x, x + len, Speed.ofKmh(limit), gradient, radius, tunnel));
            x += len;
        }
        int stops = rnd.nextInt(3);
        for (int i = 0; i < stops; i++) {
            b.stop("S" + i, 500 + rnd.nextDouble() * (x - 1000), rnd.nextInt(60));
        }
        return b.build();
    }

    @Test
    void everyRandomRunIsPhysicalAndMeetsItsConstraints() {
        TrainCharacteristics[] trains = {TestTrains.osrdStandard(), TestTrains.osrdStandardForceBraking()};
        Random rnd = new Random(20261214L);
        int runs = 0;
        for (int n = 0; n < 60; n++) {
            Route route = randomRoute(rnd, n);
            for (TrainCharacteristics train : trains) {
                for (MassModel model : MassModel.values()) {
                    RunningTimeResult r = RunningTimeCalculator.withDefaults().withMassModel(model).calculate(train, route);
                    check(route, train, r, "route " + n + " " + train.name() + " " + model);
                    runs++;
                }
            }
        }
        assertEquals(240, runs);
    }

    private static void check(Route route, TrainCharacteristics train, RunningTimeResult r, String what) {
        org.traindyn.driving.SpeedLimitProfile limits = route.speedLimitProfile(train.maxSpeedMps(), train.lengthM());
        Trajectory tr = r.trajectory();
        int k = 0;
        for (int i = 0; i < tr.size(); i++) {
            double s = tr.positionM(i);
            double v = tr.speedMps(i);
            assertTrue(Double.isFinite(s) && Double.isFinite(v), what + ": NaN at sample " + i);
            assertTrue(v >= 0.0, what + ": negative speed at " + s);
            k = limits.indexAt(s, k);
            double limit = limits.limitMps(k);
            // At a limit's start the sample may still carry the speed allowed just before it.
            double allowed = k > 0 && s == limits.startM(k) ? Math.max(limit, limits.limitMps(k - 1)) : limit;
            assertTrue(v <= allowed + LIMIT_MPS, what + ": " + v + " m/s above " + allowed + " at " + s);
            if (i > 0) {
                assertTrue(tr.timeS(i) >= tr.timeS(i - 1), what + ": time went back at " + s);
                assertTrue(s >= tr.positionM(i - 1) - POSITION_ROUNDING_M, what + ": position went back at " + s);
            }
        }
        assertEquals(route.endM(), tr.positionM(tr.size() - 1), STOP_M, what);
        assertEquals(0.0, tr.speedMps(tr.size() - 1), what);
        for (TimedPoint p : r.points()) {
            if (p.kind() == TimedPoint.Kind.STOP) {
                assertEquals(0.0, p.speedMps(), what + ": stop " + p.name());
            }
        }
        assertEquals(route.stops().size() + 1, r.points().stream().filter(p -> p.kind() == TimedPoint.Kind.STOP).count(),
                what + ": every stop and the end are reached");
    }
}
