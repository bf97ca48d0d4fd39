package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.LIMIT_MPS;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.REFERENCE_TIME_SHARE;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;
import static org.traindyn.testing.Tolerances.TIME_ROUNDING_S;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.driving.SpeedLimitProfile;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TunnelType;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

class RunningTimeCalculatorTest {

    private static final RunningTimeCalculator CALC = RunningTimeCalculator.withDefaults();
    private final TrainCharacteristics train = TestTrains.osrdStandard();

    private static Route flat(double lengthM, double limitKmh) {
        return Route.builder("flat").section(0, lengthM, Speed.ofKmh(limitKmh), 0).build();
    }

    @Test
    void osrdStandardTrainWithTwoStopsMatchesOsrd() {
        // DESIGN.md §8: OSRD gives 416.7 s for 10 km flat at 44.4 m/s with stops at 6000 m and 10000 m.
        Route r = Route.builder("osrd").section(0, 10_000, Speed.ofMps(44.4), 0).stop("A", 6000, 0).build();
        RunningTimeResult res = CALC.calculate(train, r);
        assertEquals(416.7, res.runningTimeS(), 416.7 * REFERENCE_TIME_SHARE);
        assertEquals(2, res.points().size());
        assertEquals(6000.0, res.points().get(0).positionM());
    }

    @Test
    void runningTimeFallsAsTheLimitRises() {
        double previous = Double.POSITIVE_INFINITY;
        for (int kmh = 40; kmh <= 320; kmh += 20) {
            double t = CALC.calculate(train, flat(20_000, kmh)).runningTimeS();
            // Above the train's own 300 km/h, or a speed it cannot reach on 20 km, the time stays put.
            if (kmh <= 200) {
                assertTrue(t < previous, kmh + " km/h: " + t + " s is not below " + previous + " s");
            } else {
                assertTrue(t <= previous + TIME_ROUNDING_S, kmh + " km/h: " + t + " s is above " + previous + " s");
            }
            previous = t;
        }
    }

    @Test
    void runningTimeRisesAsTheClimbSteepens() {
        double previous = 0.0;
        for (int permille = -4; permille <= 8; permille += 2) {
            Route r = Route.builder("climb").section(0, 2000, Speed.ofKmh(160), 0)
                    .section(2000, 12_000, Speed.ofKmh(160), permille).build();
            double t = CALC.calculate(train, r).runningTimeS();
            assertTrue(t > previous, permille + " permille: " + t + " s is not above " + previous + " s");
            previous = t;
        }
    }

    @Test
    void reversedFlatRouteWithMirroredStopTakesTheSameTime() {
        Route r = Route.builder("flat with a stop").section(0, 3000, Speed.ofKmh(160), 0)
                .section(3000, 12_000, Speed.ofKmh(160), 0).stop("A", 4000, 30).build();
        double forward = CALC.calculate(train, r).runningTimeS();
        double backward = CALC.calculate(train, r.reversed()).runningTimeS();
        assertEquals(forward, backward, 1e-6);
    }

    @Test
    void cuttingASectionInTwoChangesTheTimeByLessThanAMillisecond() {
        Route whole = Route.builder("whole").section(0, 10_000, Speed.ofKmh(140), 3).build();
        Route cut = Route.builder("cut").section(0, 3333.3, Speed.ofKmh(140), 3)
                .section(3333.3, 10_000, Speed.ofKmh(140), 3).build();
        double a = CALC.calculate(train, whole).runningTimeS();
        double b = CALC.calculate(train, cut).runningTimeS();
        assertEquals(a, b, 1e-3);
    }

    @Test
    void energyEqualsTheIntegralOfTractionForceOverDistance() {
        Route r = Route.builder("hilly").section(0, 4000, Speed.ofKmh(160), 0)
                .section(4000, 8000, Speed.ofKmh(100), 6).section(8000, 15_000, Speed.ofKmh(160), -3).build();
        RunningTimeResult res = CALC.withStepS(0.2).calculate(train, r);
        Trajectory tr = res.trajectory();
        MotionEquation eq = new MotionEquation(train, r.trackProfile().resistance(MassModel.POINT_MASS, train.lengthM()));
        double work = 0.0;
        for (int i = 1; i < tr.size(); i++) {
            // A sample's mode holds until the next sample, and a sample at a change of gradient ends
            // the interval before it: evaluate both ends inside the interval.
            DrivingMode m = tr.mode(i - 1);
            double f0 = eq.tractionN(m, tr.positionM(i - 1), tr.speedMps(i - 1));
            double f1 = eq.tractionN(m, tr.positionM(i) - 1e-6, tr.speedMps(i));
            work += 0.5 * (f0 + f1) * (tr.positionM(i) - tr.positionM(i - 1));
        }
        // The trapezoid rule over 0.2 s samples against the integrated work dW/dt = F·v.
        assertEquals(res.tractionEnergyJ(), work, 1e-5 * res.tractionEnergyJ());
    }

    @Test
    void speedNeverExceedsTheLimitAndNeverGoesNegative() {
        Route r = Route.builder("limits").section(0, 3000, Speed.ofKmh(160), 0)
                .section(3000, 3500, Speed.ofKmh(60), 0).section(3500, 8000, Speed.ofKmh(120), -8)
                .section(8000, 9000, Speed.ofKmh(80), 10).section(9000, 12_000, Speed.ofKmh(160), 0).build();
        org.traindyn.driving.SpeedLimitProfile limits = r.speedLimitProfile(train.maxSpeedMps(), train.lengthM());
        Trajectory tr = CALC.calculate(train, r).trajectory();
        int k = 0;
        for (int i = 0; i < tr.size(); i++) {
            double s = tr.positionM(i);
            k = limits.indexAt(s, k);
            double lim = Math.min(limits.limitMps(k), k > 0 && s == limits.startM(k) ? limits.limitMps(k - 1) : 1e9);
            assertTrue(tr.speedMps(i) >= 0.0, "negative speed at " + s);
            assertTrue(tr.speedMps(i) <= lim + LIMIT_MPS, "speed " + tr.speedMps(i) + " above " + lim + " at " + s);
        }
    }

    @Test
    void afterARestrictionTheTrainHoldsTheLowerSpeedUntilItsRearHasCleared() {
        Route r = Route.builder("restriction").section(0, 4000, Speed.ofKmh(160), 0)
                .section(4000, 4500, Speed.ofKmh(60), 0).section(4500, 10_000, Speed.ofKmh(160), 0).build();
        Trajectory tr = CALC.calculate(train, r).trajectory();
        double end = 4500 + train.lengthM();
        for (int i = 0; i < tr.size(); i++) {
            if (tr.positionM(i) >= 4000 && tr.positionM(i) <= end) {
                assertTrue(tr.speedMps(i) <= 60 / 3.6 + SPEED_ROUNDING_MPS, "too fast at " + tr.positionM(i));
            }
        }
    }

    @Test
    void onAClimbTooSteepToHoldTheLimitTheTrainSlowsAtFullPower() {
        Route r = Route.builder("steep").section(0, 8000, Speed.ofKmh(160), 0)
                .section(8000, 14_000, Speed.ofKmh(160), 40).section(14_000, 16_000, Speed.ofKmh(160), 0).build();
        Trajectory tr = CALC.calculate(train, r).trajectory();
        boolean slowedAtFullPower = false;
        for (int i = 0; i < tr.size(); i++) {
            if (tr.positionM(i) > 9000 && tr.positionM(i) < 13_000) {
                assertEquals(DrivingMode.ACCELERATING, tr.mode(i), "at " + tr.positionM(i));
                slowedAtFullPower |= tr.accelerationMps2(i) < 0.0;
            }
        }
        assertTrue(slowedAtFullPower);
    }

    @Test
    void downhillTheTrainBrakesToHoldTheLimit() {
        Route r = Route.builder("downhill").section(0, 2000, Speed.ofKmh(100), 0)
                .section(2000, 10_000, Speed.ofKmh(100), -15).section(10_000, 11_000, Speed.ofKmh(100), 0).build();
        Trajectory tr = CALC.calculate(train, r).trajectory();
        boolean held = false;
        for (int i = 0; i < tr.size(); i++) {
            double s = tr.positionM(i);
            if (s >= 2000 && s < 9000) {
                // Samples are sparse here: holding a speed on constant gradient is one exact step.
                assertEquals(100 / 3.6, tr.speedMps(i), SPEED_ROUNDING_MPS, "at " + s);
                held |= tr.brakingN(i) > 0.0 && tr.mode(i) == DrivingMode.CRUISING;
            }
        }
        assertTrue(held, "no cruising sample with braking force on the fall");
    }

    @Test
    void noOscillationBetweenTractionAndBraking() {
        Route r = Route.builder("many limits").section(0, 2000, Speed.ofKmh(160), 0)
                .section(2000, 2600, Speed.ofKmh(100), 2).section(2600, 5000, Speed.ofKmh(140), -2)
                .section(5000, 5200, Speed.ofKmh(80), 0).section(5200, 9000, Speed.ofKmh(160), 1).build();
        Trajectory tr = CALC.calculate(train, r).trajectory();
        int brakingPhases = 0;
        for (int i = 1; i < tr.size(); i++) {
            if (tr.mode(i) == DrivingMode.BRAKING && tr.mode(i - 1) != DrivingMode.BRAKING) {
                brakingPhases++;
            }
        }
        // One braking phase for each lower limit (2000 m, 5000 m) and one for the final stop.
        assertEquals(3, brakingPhases);
    }

    @Test
    void theTrainStopsExactlyAtEveryStop() {
        Route r = Route.builder("stops").section(0, 15_000, Speed.ofKmh(160), 0)
                .stop("A", 3000, 20).stop("B", 7777.7, 45).build();
        RunningTimeResult res = CALC.calculate(train, r);
        Trajectory tr = res.trajectory();
        for (TimedPoint p : res.points()) {
            boolean found = false;
            for (int i = 0; i < tr.size(); i++) {
                if (tr.timeS(i) == p.timeS()) {
                    assertEquals(p.positionM(), tr.positionM(i), POSITION_ROUNDING_M);
                    assertEquals(0.0, tr.speedMps(i));
                    found = true;
                }
            }
            assertTrue(found, p.name());
        }
        assertEquals(res.points().get(0).timeS() + 20, res.points().get(0).departureS());
    }

    @Test
    void forceBrakingOnAFallingGradientStillStopsAtTheStop() {
        TrainCharacteristics t = TestTrains.osrdStandardForceBraking();
        Route r = Route.builder("falling").section(0, 5000, Speed.ofKmh(160), 0)
                .section(5000, 10_000, Speed.ofKmh(160), -6).build();
        RunningTimeResult res = CALC.calculate(t, r);
        Trajectory tr = res.trajectory();
        assertEquals(10_000, tr.positionM(tr.size() - 1), POSITION_ROUNDING_M);
        assertEquals(0.0, tr.speedMps(tr.size() - 1));
        // Braking on a fall is weaker than on the level, so the run takes longer than the constant-deceleration one.
        assertTrue(res.runningTimeS() > CALC.calculate(train, r).runningTimeS());
    }

    @Test
    void homogeneousStripAveragesAGradientChangeAndEqualsPointMassOnTheLevel() {
        Route level = flat(10_000, 160);
        double pm = CALC.calculate(train, level).runningTimeS();
        double strip = CALC.withMassModel(MassModel.HOMOGENEOUS_STRIP).calculate(train, level).runningTimeS();
        assertEquals(pm, strip, TIME_ROUNDING_S);
        Route hump = Route.builder("hump").section(0, 3000, Speed.ofKmh(160), 0)
                .section(3000, 3300, Speed.ofKmh(160), 50).section(3300, 10_000, Speed.ofKmh(160), 0).build();
        double pmHump = CALC.calculate(train, hump).runningTimeS();
        double stripHump = CALC.withMassModel(MassModel.HOMOGENEOUS_STRIP).calculate(train, hump).runningTimeS();
        assertTrue(pmHump > pm && stripHump > pm, pm + " " + pmHump + " " + stripHump);
        assertTrue(Math.abs(pmHump - stripHump) > 1e-3, "strip and point mass should differ on a short hump");
    }

    @Test
    void curvesAndTunnelsSlowTheTrain() {
        Route plain = flat(10_000, 200);
        Route bendy = Route.builder("bendy")
                .section(Route.Section.of(0, 3000, Speed.ofKmh(200), 0, 0, TunnelType.NONE))
                .section(Route.Section.of(3000, 7000, Speed.ofKmh(200), 0, 600, TunnelType.SINGLE_TRACK))
                .section(Route.Section.of(7000, 10_000, Speed.ofKmh(200), 0, 0, TunnelType.NONE)).build();
        assertTrue(CALC.calculate(train, bendy).runningTimeS() > CALC.calculate(train, plain).runningTimeS());
    }

    @Test
    void aRouteShorterThanTheTrainIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> CALC.calculate(train, flat(300, 100)));
        assertTrue(e.getMessage().contains("shorter than the train"), e.getMessage());
    }

    @Test
    void aClimbTheTrainCannotStartOnIsReported() {
        Route wall = Route.builder("wall").section(0, 5000, Speed.ofKmh(100), 60).build();
        RunningTimeException e = assertThrows(RunningTimeException.class, () -> CALC.calculate(train, wall));
        assertTrue(e.getMessage().contains("stalls"), e.getMessage());
    }

    /**
     * Found in review of the running-time calculation (fixed in 2c95dfe): examples/data/train.json with
     * "brakingForceN": 1000 on 0-5000 m, 100 km/h, −40 ‰ gave maxSpeed 51.41 m/s against 27.78 and exit 0. 1000 N is
     * out of range for that train (0.0039 m/s², the command-line test); 0.02 m/s², in range, is refused: braking
     * fully at rest the train gains 0.37 m/s². Brakes that can hold the fall (0.5 m/s² against 0.37) hold the limit
     * all the way.
     */
    @Test
    void brakesTooWeakForTheFallAreRefusedBeforeTheRun() {
        TrainCharacteristics probe = TestTrains.osrdStandard();
        TrainCharacteristics weak = probe.withBraking(BrakingModel.constantForce(0.02 * probe.equivalentMassKg()));
        Route route = Route.builder("fall").section(0, 5000, Speed.ofKmh(100), -40).build();
        for (MassModel model : MassModel.values()) {
            RunningTimeCalculator calc = CALC.withMassModel(model);
            RunningTimeException e = assertThrows(RunningTimeException.class, () -> calc.calculate(weak, route));
            assertEquals(RunningTimeException.Reason.BRAKES_TOO_WEAK, e.reason());
            assertTrue(e.getMessage().contains("brakes are too weak"), e.getMessage());
            RunInvariants inv = new RunInvariants(weak, route, model, "rk4", calc.stepS());
            inv.checkRefusal(e);
            assertTrue(inv.violations().isEmpty(), String.join("\n", inv.violations()));
        }
        TrainCharacteristics strong = probe.withBraking(BrakingModel.constantForce(0.5 * probe.equivalentMassKg()));
        RunningTimeResult r = CALC.calculate(strong, route);
        assertTrue(r.maxSpeedMps() <= 100 / 3.6 + LIMIT_MPS, r.maxSpeedMps() + " m/s");
        RunInvariants.assertHolds(strong, route, CALC, "rk4", r);
    }

    /**
     * Found in review of the running-time calculation (a test since 6b38c11): with Dormand-Prince a train that cannot
     * start on a climb took 21-47 s (or never ended) to be reported; with RK4 1.7 s. The OSRD standard train (450 kN,
     * 850 t: 54 ‰ at rest) on 60 ‰, reported within 2 s by every integrator.
     */
    @Test
    void aTrainThatCannotStartOnAClimbIsReportedAtOnceWithEveryIntegrator() {
        Route route = Route.builder("climb").section(0, 1000, Speed.ofKmh(100), 0)
                .section(1000, 5000, Speed.ofKmh(100), 60).build();
        for (String name : new String[] {"rk4", "euler", "dp"}) {
            RunningTimeCalculator calc = CALC.withIntegrator(RandomScenario.integratorFactory(name));
            long t0 = System.nanoTime();
            RunningTimeException e = assertThrows(RunningTimeException.class, () -> calc.calculate(train, route));
            double s = (System.nanoTime() - t0) * 1e-9;
            assertEquals(RunningTimeException.Reason.STALL, e.reason(), name);
            assertTrue(s < 2.0, name + " took " + s + " s");
            RunInvariants inv = new RunInvariants(train, route, MassModel.POINT_MASS, name, calc.stepS());
            inv.checkRefusal(e);
            assertTrue(inv.violations().isEmpty(), name + ": " + String.join("\n", inv.violations()));
        }
    }

    /**
     * Found in review of the running-time calculation (a test since 6b38c11): two stops at 6000 m (dwell 10 and
     * 20 s): the train left the first, ran to 6010.7 m and was STOPPED at 6000.0 m 9.7 s later. Stops at exactly one
     * position are refused by Route; stops a rounding apart are two dwells one after the other, the train at rest at
     * 6000 m throughout.
     */
    @Test
    void stopsAFractionOfANanometreApartAreTwoDwellsWithoutMovingInBetween() {
        Route route = Route.builder("two stops at 6000 m").section(0, 10_000, Speed.ofKmh(120), 0)
                .stop("A", 6000, 10).stop("B", Math.nextUp(6000.0), 20).build();
        RunningTimeResult r = CALC.calculate(train, route);
        RunInvariants.assertHolds(train, route, CALC, "rk4", r);
        List<TimedPoint> stops = r.points();
        TimedPoint a = stops.get(0);
        TimedPoint b = stops.get(1);
        assertEquals("A", a.name());
        assertEquals("B", b.name());
        assertEquals(a.departureS(), b.timeS(), "B is reached when A is left");
        assertEquals(a.timeS() + 30.0, b.departureS(), TIME_ROUNDING_S);
        Trajectory tr = r.trajectory();
        for (int i = 0; i < tr.size(); i++) {
            if (tr.timeS(i) >= a.timeS() && tr.timeS(i) <= b.departureS()) {
                assertEquals(6000.0, tr.positionM(i), POSITION_ROUNDING_M,
                        "moved while dwelling, at " + tr.timeS(i) + " s");
                assertEquals(0.0, tr.speedMps(i));
            }
        }
        assertThrows(IllegalArgumentException.class, () -> Route.builder("same").section(0, 10_000, Speed.ofKmh(120), 0)
                .stop("A", 6000, 10).stop("B", 6000, 20).build());
    }
}
