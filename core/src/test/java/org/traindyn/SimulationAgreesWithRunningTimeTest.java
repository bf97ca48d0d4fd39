package org.traindyn;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.traindyn.blocks.TrainDelay;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TunnelType;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.TimedPoint;
import org.traindyn.runtime.Trajectory;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

/**
 * A DynTrain in a simulation runs as the running-time calculation says, because both drive with
 * the same driver: on a line with climbs and falls, curves of both Röckl branches, a tunnel, five
 * speed limits and two stops, under both braking models and both mass models, for calculation
 * periods of 0.1 to 5 s. And its brakes never give more than its braking model allows.
 */
class SimulationAgreesWithRunningTimeTest {

    /** The line: track id, length (m), gradient (‰), curve radius (m, 0 straight), tunnel, limit (km/h). */
    private static final Object[][] LINE = {
        {"entry", 1000.0, 0.0, 0, TunnelType.NONE, 100.0},
        {"climb", 1500.0, 6.0, 0, TunnelType.NONE, 120.0},
        {"wide curve", 800.0, 0.0, 600, TunnelType.NONE, 100.0},
        {"tunnel", 1200.0, -4.0, 0, TunnelType.SINGLE_TRACK, 120.0},
        {"tight curve", 700.0, 2.0, 250, TunnelType.NONE, 60.0},
        {"fall", 2500.0, -8.0, 0, TunnelType.NONE, 140.0},
        {"station", 1500.0, 3.0, 0, TunnelType.DOUBLE_TRACK, 80.0},
        {"last", 2500.0, 0.0, 0, TunnelType.NONE, 120.0},
    };
    /** The train's head starts here on the entry track, its 400 m behind it. */
    private static final double START_OFFSET_M = 500.0;
    /** The first stop: on "fall", this far from its start; dwell. */
    private static final double STOP_OFFSET_M = 1800.0;
    private static final double DWELL_S = 30.0;

    private static final List<String> SUMMARY = new ArrayList<>();

    static Stream<Arguments> cases() {
        Stream.Builder<Arguments> b = Stream.builder();
        for (boolean force : new boolean[] {false, true}) {
            for (MassModel m : MassModel.values()) {
                for (double period : new double[] {0.1, 1.0, 2.0, 5.0}) {
                    b.add(Arguments.of(force, m, period));
                }
            }
        }
        return b.build();
    }

    private static TrainCharacteristics train(boolean forceBraking) {
        return forceBraking ? TestTrains.osrdStandardForceBraking() : TestTrains.osrdStandard();
    }

    /** One recorded instruction to the host: from (t, s, v) at acceleration a until the speed vEnd, then hold. */
    private static final class Instruction {
        final double t;
        final double s;
        final double v;
        final double a;
        final double vEnd;

        Instruction(double t, double s, double v, double a, double vEnd) {
            this.t = t;
            this.s = s;
            this.v = v;
            this.a = a;
            this.vEnd = vEnd;
        }
    }

    /** A DynTrain that records every instruction the dynamics gives it. */
    private static final class RecordedTrain extends DynTrain {
        final List<Instruction> log = new ArrayList<>();

        RecordedTrain(RailModel model, TrainCharacteristics tc) {
            super(model, "recorded", tc);
        }

        @Override
        public void driveMps(double a, double v) {
            if (isOnNetwork()) {
                log.add(new Instruction(getModel().time(), getRouteDistance(), getSpeed(), a, v));
            }
            super.driveMps(a, v);
        }
    }

    /**
     * The line of {@link #LINE} in a simulation: its tracks, the train from a source to the stop, a dwell and on to the
     * end, handed to the dynamics as it enters, and the line's gradients, curves, tunnels and limits registered.
     */
    private static void buildLine(Simulation sim, TrainCharacteristics tc, MassModel massModel,
                                  List<RailwayTrack> tracks, RecordedTrain[] made, double[] arrivals) {
        RailwayNetwork net = new RailwayNetwork();
        double x = 0.0;
        for (Object[] row : LINE) {
            double len = (Double) row[1];
            RailwayTrack t = net.addTrack((String) row[0], ShapePolyLine.of(x, 0, x + len, 0));
            if (!tracks.isEmpty()) {
                net.addSwitch("s" + tracks.size(), tracks.get(tracks.size() - 1).end(), t.start());
            }
            tracks.add(t);
            x += len;
        }
        RailModel model = RailModel.create(sim, net);
        TrainSource<RecordedTrain> source = new TrainSource<>(model, "source", () -> {
            made[0] = new RecordedTrain(model, tc);
            return made[0];
        }).entry(tracks.get(0), START_OFFSET_M, Direction.FORWARD).arrivalTimes(0.0)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t));
        source.connect(new TrainMoveTo<RecordedTrain>(model, "to the stop").target(tracks.get(5), STOP_OFFSET_M)
                        .onArrival(t -> arrivals[0] = sim.time()))
                .connect(new TrainDelay<RecordedTrain>(model, "dwell", DWELL_S))
                .connect(new TrainMoveTo<RecordedTrain>(model, "to the end").target(tracks.get(tracks.size() - 1))
                        .onArrival(t -> arrivals[1] = sim.time()))
                .connect(new TrainDispose<RecordedTrain>(model, "exit")
                        .onEnter(t -> TrainDynamics.getInstance().removeTrain(t)));
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.setMassModel(massModel);
            for (int i = 0; i < LINE.length; i++) {
                ShapePolyLine shape = tracks.get(i).shape();
                double gradient = (Double) LINE[i][2];
                int radius = (Integer) LINE[i][3];
                TunnelType tunnel = (TunnelType) LINE[i][4];
                if (gradient != 0.0) {
                    td.addGradient(shape, gradient);
                }
                if (radius != 0) {
                    td.addArc(shape, radius);
                }
                if (tunnel != TunnelType.NONE) {
                    td.addTunnel(shape, tunnel == TunnelType.SINGLE_TRACK);
                }
                td.addSpeedLimit(shape, (Double) LINE[i][5]);
            }
        });
    }

    @ParameterizedTest(name = "force braking {0}, {1}, period {2} s")
    @MethodSource("cases")
    void aDynTrainRunsAsTheCalculationSaysAndNeverBrakesHarderThanItsBrakes(boolean forceBraking, MassModel massModel,
            double periodS) {
        TrainCharacteristics tc = train(forceBraking);
        Simulation sim = new Simulation(1);
        List<RailwayTrack> tracks = new ArrayList<>();
        RecordedTrain[] made = new RecordedTrain[1];
        double[] arrivals = {Double.NaN, Double.NaN};
        buildLine(sim, tc, massModel, tracks, made, arrivals);
        sim.scheduleCyclic(0.0, periodS, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        sim.runUntil(2000.0);

        // The same line for the running-time calculation, in the route distances of the train's
        // first route (its head starts at START_OFFSET_M on the entry track, at route distance 500).
        Route route = route(tracks);
        RunningTimeResult calc = RunningTimeCalculator.withDefaults().withMassModel(massModel).calculate(tc, route);
        TimedPoint stop = calc.points().stream().filter(p -> p.name().equals("stop")).findFirst().orElseThrow();
        double stopError = arrivals[0] - stop.timeS();
        double endError = arrivals[1] - calc.runningTimeS();
        // Issue 9 asked for 1 ms; the runs agree to 6 µs (table printed below; the 0.1 s periods, where the
        // simulation's clock sums ten thousand periods and more): the tolerance is close to that.
        assertEquals(stop.timeS(), arrivals[0], 2e-5, "arrival at the stop");
        assertEquals(calc.runningTimeS(), arrivals[1], 2e-5, "arrival at the end");

        // Speed over distance, against a fine calculation (0.05 s steps), at every instruction.
        RunningTimeResult fine = RunningTimeCalculator.withDefaults().withMassModel(massModel).withStepS(0.05)
                .calculate(tc, route);
        MotionEquation brakes = new MotionEquation(tc, route.trackProfile().resistance(massModel, tc.lengthM()));
        double worstSpeed = 0.0;
        double worstBrake = Double.NEGATIVE_INFINITY;
        List<Instruction> log = made[0].log;
        double stopAt = stop.positionM();
        double offset = 0.0;
        double lastS = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < log.size(); i++) {
            Instruction in = log.get(i);
            // The second move's route starts under the tail again: put it back into the first's distances.
            if (in.s < lastS - 1.0) {
                offset = lastS - in.s;
            }
            double s = in.s + offset;
            lastS = in.s;
            // Within a millimetre of the stop the calculation's samples arrive, stand and leave at
            // one position, so speed over distance says nothing there (the arrivals are checked above).
            if (Math.abs(s - stopAt) > 1e-3) {
                worstSpeed = Math.max(worstSpeed, Math.abs(in.v - speedAt(fine.trajectory(), s)));
            }
            if (in.a < 0.0) {
                // The brakes at the sample, where the host is given the piece (a piece of full braking, handed
                // over as its mean deceleration, asks less than that: the brakes give less as the speed falls).
                double allowed = -brakes.acceleration(DrivingMode.BRAKING, s, in.v);
                worstBrake = Math.max(worstBrake, -in.a - allowed);
                // Issue 9: at most what the brakes give, to 1e-9 m/s². The last piece to a stop brakes at the
                // least the brakes give over it (BrakingCurve.Numeric's landing), full braking elsewhere.
                assertTrue(-in.a <= allowed + 1e-9, String.format(Locale.ROOT,
                        "at %.3f s, %.3f m, %.6f m/s: deceleration %.12f m/s2 where the brakes give %.12f",
                        in.t, s, in.v, -in.a, allowed));
            }
        }
        // 3e-6 m/s at worst now (0.1 s periods); 5 mm/s was the tolerance before the one planner.
        assertTrue(worstSpeed < 1e-5, "speed differs from the calculation by " + worstSpeed + " m/s");
        SUMMARY.add(String.format(Locale.ROOT, "| %-5s | %-17s | %4.1f | %+.6f | %+.6f | %.6f | %+.3e |",
                forceBraking ? "force" : "decel", massModel, periodS, stopError, endError, worstSpeed, worstBrake));
    }

    /**
     * Planned in closed form and without the cyclic calculation, a DynTrain runs the running-time calculation's own
     * chains of closed-form parts (full power through the effort table's corners and the changes of gradient, curve
     * and tunnel, braking to the limits and the stop): it arrives at the stop and at the end when the calculation in
     * closed form says, and needs a plan only where a chain ends. Point mass (the strip has no closed form while a
     * change of gradient lies under the train), both kinds of braking. Measured: braking at a deceleration, the stop
     * to the bit and the end 2e-12 s off, 18 plans (22, 3e-10 s off, when the host was given one law a plan);
     * braking by a force 7e-8 and 4e-7 s off.
     */
    @ParameterizedTest(name = "force braking {0}")
    @org.junit.jupiter.params.provider.ValueSource(booleans = {false, true})
    void inClosedFormWithoutTheCyclicCalculationADynTrainArrivesWhenTheClosedFormSays(boolean forceBraking) {
        TrainCharacteristics tc = train(forceBraking);
        Simulation sim = new Simulation(1);
        List<RailwayTrack> tracks = new ArrayList<>();
        RecordedTrain[] made = new RecordedTrain[1];
        double[] arrivals = {Double.NaN, Double.NaN};
        buildLine(sim, tc, MassModel.POINT_MASS, tracks, made, arrivals);
        sim.runAsCurrent(() -> TrainDynamics.getInstance().setClosedForm(true));
        sim.runUntil(2000.0);
        long plans = sim.callAsCurrent(() -> TrainDynamics.getInstance().plans());
        RunningTimeResult calc = RunningTimeCalculator.withDefaults().calculate(tc, route(tracks));
        TimedPoint stop = calc.points().stream().filter(p -> p.name().equals("stop")).findFirst().orElseThrow();
        System.out.printf(Locale.ROOT, "closed form, no cyclic calculation, %s braking: stop %+.3e s, end %+.3e s"
                + " from the calculation, %d plans%n", forceBraking ? "force" : "decel", arrivals[0] - stop.timeS(),
                arrivals[1] - calc.runningTimeS(), plans);
        // Close to what each achieves: braking at a deceleration 2e-12 s, braking by a force 4e-7 s.
        double tolerance = forceBraking ? 1e-6 : 1e-9;
        assertEquals(stop.timeS(), arrivals[0], tolerance, "arrival at the stop");
        assertEquals(calc.runningTimeS(), arrivals[1], tolerance, "arrival at the end");
        assertTrue(plans <= 20, plans + " plans");
    }

    @AfterAll
    static void printSummary() {
        System.out.println("DynTrain in the simulation against RunningTimeCalculator (s; m/s; m/s2)");
        System.out.println("| brakes | mass model | period | stop arrival diff | end arrival diff | max speed diff"
                + " | max (deceleration - brakes) |");
        System.out.println("|---|---|---|---|---|---|---|");
        SUMMARY.forEach(System.out::println);
    }

    /** The speed of a finely sampled run at a position: E = v²/2 is nearly linear in position between samples. */
    private static double speedAt(Trajectory tr, double s) {
        int lo = 0;
        int hi = tr.size() - 1;
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (tr.positionM(mid) <= s) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        double s0 = tr.positionM(lo);
        double s1 = tr.positionM(hi);
        double e0 = 0.5 * tr.speedMps(lo) * tr.speedMps(lo);
        double e1 = 0.5 * tr.speedMps(hi) * tr.speedMps(hi);
        double u = s1 > s0 ? (s - s0) / (s1 - s0) : 0.0;
        return Math.sqrt(Math.max(0.0, 2.0 * (e0 + u * (e1 - e0))));
    }

    /**
     * The README's claim: with a braking force the stop time no longer depends on the step, since the
     * halt is put exactly at the stop by the last piece, not where a step ends: 327.71543 s
     * at steps from 4 s to 0.02 s, within 0.5 us of one another.
     */
    @org.junit.jupiter.api.Test
    void theStopTimeWithABrakingForceDoesNotDependOnTheStep() {
        TrainCharacteristics tc = train(true);
        Route route = route(List.of());
        double[] steps = {4.0, 2.0, 1.0, 0.5, 0.1, 0.02};
        double[] times = new double[steps.length];
        for (int k = 0; k < steps.length; k++) {
            RunningTimeResult r = RunningTimeCalculator.withDefaults().withStepS(steps[k]).calculate(tc, route);
            times[k] = r.points().stream().filter(p -> p.name().equals("stop")).findFirst().orElseThrow().timeS();
        }
        System.out.printf(Locale.ROOT, "stop time, braking force, steps %s s: %s s%n", java.util.Arrays.toString(steps),
                java.util.Arrays.toString(times));
        for (int k = 0; k < steps.length; k++) {
            assertEquals(times[steps.length - 1], times[k], 1e-6, "stop time at a step of " + steps[k] + " s");
        }
    }

    private static Route route(List<RailwayTrack> tracks) {
        Route.Builder b = Route.builder("agreement line");
        double start = 0.0;
        for (int i = 0; i < LINE.length; i++) {
            double len = (Double) LINE[i][1];
            double from = i == 0 ? START_OFFSET_M : start;
            b.section(Route.Section.of(from, start + len, Speed.ofKmh((Double) LINE[i][5]), (Double) LINE[i][2],
                    (Integer) LINE[i][3], (TunnelType) LINE[i][4]));
            start += len;
        }
        double stopAt = 0.0;
        for (int i = 0; i < 5; i++) {
            stopAt += (Double) LINE[i][1];
        }
        b.stop("stop", stopAt + STOP_OFFSET_M, DWELL_S);
        return b.build();
    }
}
