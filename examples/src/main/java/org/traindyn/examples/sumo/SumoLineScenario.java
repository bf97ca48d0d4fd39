package org.traindyn.examples.sumo;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.Vehicle;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.units.Speed;

/**
 * SUMO's rail scenario of issue 11 written with the public API, as a user would: one 100 km single track
 * without signals (moving block) or with a signal every 2 km (fixed block), a {@link TrainSource} of
 * {@link DynTrain}s (head at 360 m, one every 30 s from 0 m/s), a {@link TrainMoveTo} to the end of the line at
 * speed (SUMO's vehicles leave the end of their route at speed too), a {@link TrainDispose}, and
 * {@code calculateSpeeds} in a cyclic event of 1 s. The train is SUMO's ICE1 (its built-in tables, 1.15).
 *
 * <p>Work is counted as SUMO counts its vehicle updates: a train-step is one train on the network at one
 * calculation, so train-steps = the sum over calculations of the trains on the network.
 */
public final class SumoLineScenario {

    /** Length of the line, m. */
    public static final double LINE_M = 100_000.0;
    /** Where the head of a new train stands, m from the line's start (SUMO's departPos). */
    public static final double ENTRY_HEAD_M = 360.0;
    /** Trains in the scenario. */
    public static final int TRAINS = 400;
    /** Time between two new trains, s. */
    public static final double INTERARRIVAL_S = 30.0;
    /** Period of the calculation event (SUMO's step length), s. */
    public static final double PERIOD_S = 1.0;
    /** Distance between signals in the fixed-block variant, m. */
    public static final double SIGNAL_SPACING_M = 2_000.0;

    /** SUMO's ICE1 traction table: kN at 0, 10, … 250 km/h (MSCFModel_Rail, SUMO 1.15). */
    private static final double[] TRACTION_KN = {400, 394, 388, 382, 377, 372, 369, 366, 363, 361, 349, 317, 290,
        268, 249, 232, 217, 205, 193, 183, 174, 165, 158, 151, 145, 139};

    private SumoLineScenario() {
    }

    /**
     * SUMO's ICE1: 876 t, ρ 1.1, 358 m, 250 km/h, 0.5 m/s² service braking, SUMO's traction table, and
     * SUMO's resistance table fitted at 0, 100 and 250 km/h: 10.7 kN + 0.1536 kN/(km/h)·v + 0.001184 kN/(km/h)²·v².
     *
     * @return the train's characteristics
     */
    public static TrainCharacteristics ice1() {
        double[] kmh = new double[TRACTION_KN.length];
        for (int i = 0; i < kmh.length; i++) {
            kmh[i] = 10.0 * i;
        }
        // The fit in km/h as Davis coefficients in m/s: B·3.6, C·3.6².
        DavisResistance resistance = new DavisResistance(10_700.0, 153.6 * 3.6, 1.184 * 3.6 * 3.6);
        return TrainCharacteristics.builder("ICE1")
                .vehicle(Vehicle.tractionUnit("ICE1").massTonnes(876).rotatingMassFactor(1.1).lengthM(358)
                        .maxSpeed(Speed.ofKmh(250)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofKmhKilonewtons(kmh, TRACTION_KN))
                .resistance(resistance)
                .brakingDecelerationMps2(0.5)
                .build();
    }

    /** What one run gave. */
    public static final class Result {
        private final double[] exitTimesS;
        private final long trainSteps;
        private final long calculations;
        private final double endS;
        private final long plans;

        Result(double[] exitTimesS, long trainSteps, long calculations, double endS, long plans) {
            this.exitTimesS = exitTimesS;
            this.trainSteps = trainSteps;
            this.calculations = calculations;
            this.endS = endS;
            this.plans = plans;
        }

        /** @return when each train (in the order made) left the line at its end, s; NaN if it never did */
        public double[] exitTimesS() {
            return exitTimesS.clone();
        }

        /** @return trains on the network summed over the calculations (SUMO's vehicle updates) */
        public long trainSteps() {
            return trainSteps;
        }

        /** @return calls of calculateSpeeds */
        public long calculations() {
            return calculations;
        }

        /** @return the model time when the last train left, s */
        public double endS() {
            return endS;
        }

        /** @return how many times the dynamics planned a train ({@link TrainDynamics#plans()}) */
        public long plans() {
            return plans;
        }
    }

    /**
     * Builds the scenario in a new simulation, ready to run; {@link Run#run()} runs it to the end.
     *
     * @param trains how many trains the source makes
     * @param signalSpacingM 0 for moving block, else the distance between signals, m
     * @return the model, not yet run
     */
    public static Run build(int trains, double signalSpacingM) {
        return new Run(trains, signalSpacingM, false, false, null, false);
    }

    /**
     * As {@link #build(int, double)}, with the dynamics planning in closed form or not
     * ({@link TrainDynamics#setClosedForm}).
     *
     * @param trains how many trains the source makes
     * @param signalSpacingM 0 for moving block, else the distance between signals, m
     * @param closedForm true to plan in closed form
     * @return the model, not yet run
     */
    public static Run build(int trains, double signalSpacingM, boolean closedForm) {
        return new Run(trains, signalSpacingM, closedForm, false, null, false);
    }

    /**
     * The scenario without the cyclic calculation: the dynamics plans in closed form, each DynTrain re-planned at the
     * end of each piece and when its movement authority grows (the kernel's trains need no calculation period), and
     * the rail model supervises the trains at events ({@link RailModel#superviseAtEvents()}). The cyclic event of 1 s
     * then only counts the trains on the network, as SUMO counts its updates.
     *
     * @param trains how many trains the source makes
     * @param signalSpacingM 0 for moving block, else the distance between signals, m
     * @return the model, not yet run
     */
    public static Run buildEventDriven(int trains, double signalSpacingM) {
        return new Run(trains, signalSpacingM, true, true, null, true);
    }

    /**
     * As {@link #buildEventDriven(int, double)}, the followers on moving block driving by an ATO's rule
     * ({@link TrainDynamics#setFollowerReleaseMargin}): a braking follower keeps braking as its authority grows until
     * the speed its braking curve permits exceeds its own by the margin.
     *
     * @param trains how many trains the source makes
     * @param signalSpacingM 0 for moving block, else the distance between signals, m
     * @param releaseMargin the margin, or null for none (as {@link #buildEventDriven(int, double)})
     * @return the model, not yet run
     */
    public static Run buildEventDriven(int trains, double signalSpacingM, Speed releaseMargin) {
        return new Run(trains, signalSpacingM, true, true, releaseMargin, true);
    }

    /**
     * As {@link #buildEventDriven(int, double, Speed)}, the supervision at events or cyclic (every train every second,
     * as the paper's way).
     *
     * @param trains how many trains the source makes
     * @param signalSpacingM 0 for moving block, else the distance between signals, m
     * @param releaseMargin the followers' release margin, or null for none
     * @param supervisionAtEvents true to supervise at events, false for the cyclic supervision
     * @return the model, not yet run
     */
    public static Run buildEventDriven(int trains, double signalSpacingM, Speed releaseMargin,
                                       boolean supervisionAtEvents) {
        return new Run(trains, signalSpacingM, true, true, releaseMargin, supervisionAtEvents);
    }

    /** One model of the scenario in its own simulation. */
    public static final class Run {
        /**
         * Plans the followers on moving block against the motion of the train ahead
         * ({@link TrainDynamics#setFollowingHorizon}), for a model built event-driven.
         *
         * @param seconds the horizon, s
         * @return this run
         */
        public Run followingHorizon(double seconds) {
            sim.runAsCurrent(() -> TrainDynamics.getInstance().setFollowingHorizon(seconds));
            return this;
        }

        private final Simulation sim = new Simulation(11);
        private final int trains;
        private final double[] exits;
        private long trainSteps;
        private long calculations;
        private int disposed;

        Run(int trains, double signalSpacingM, boolean closedForm, boolean eventDriven, Speed releaseMargin,
            boolean atEvents) {
            if (trains < 1) {
                throw new IllegalArgumentException("at least one train, was " + trains);
            }
            this.trains = trains;
            this.exits = new double[trains];
            java.util.Arrays.fill(exits, Double.NaN);
            RailwayNetwork net = new RailwayNetwork();
            RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, LINE_M, 0));
            if (signalSpacingM > 0.0) {
                int k = 1;
                for (double x = signalSpacingM; x < LINE_M - 1e-6; x += signalSpacingM, k++) {
                    net.addSignal("S" + k, line, x, Direction.FORWARD);
                }
            }
            RailModel model = RailModel.create(sim, net);
            if (atEvents) {
                model.superviseAtEvents();
            }
            if (closedForm) {
                sim.runAsCurrent(() -> TrainDynamics.getInstance().setClosedForm(true));
            }
            if (releaseMargin != null) {
                sim.runAsCurrent(() -> TrainDynamics.getInstance().setFollowerReleaseMargin(releaseMargin));
            }
            TrainCharacteristics ice1 = ice1();
            int[] made = {0};
            TrainSource<DynTrain> source = new TrainSource<>(model, "west", () -> new DynTrain(model,
                    "ICE1 " + made[0]++, ice1))
                    .entry(line, ENTRY_HEAD_M, Direction.FORWARD).interarrival(INTERARRIVAL_S).maxArrivals(trains)
                    .onExit(t -> TrainDynamics.getInstance().addTrain(t));
            source.connect(new TrainMoveTo<DynTrain>(model, "to the east end").target(line)
                            .finish(TrainMoveTo.Finish.DO_NOT_STOP))
                    .connect(new TrainDispose<DynTrain>(model, "east").onEnter(t -> {
                        TrainDynamics.getInstance().removeTrain(t);
                        exits[Integer.parseInt(t.getName().substring(5))] = sim.time();
                        if (++disposed == this.trains) {
                            sim.stop();
                        }
                    }));
            sim.scheduleCyclic(0, PERIOD_S, () -> {
                TrainDynamics td = TrainDynamics.getInstance();
                trainSteps += td.trains().size();
                if (!eventDriven) {
                    calculations++;
                    td.calculateSpeeds(sim.time());
                }
            });
        }

        /**
         * Runs the scenario until the last train has left (at most a simulated day per 100 trains).
         *
         * @return the result
         */
        public Result run() {
            sim.runUntil(Math.max(86_400.0, 864.0 * trains));
            return new Result(exits.clone(), trainSteps, calculations, sim.time(),
                    sim.attachment(TrainDynamics.class, TrainDynamics::new).plans());
        }

        /**
         * Runs the model for a while, e.g. one benchmark operation.
         *
         * @param seconds how long, s of model time
         */
        public void advance(double seconds) {
            sim.runUntil(sim.time() + seconds);
        }

        /** @return trains on the network summed over the calculations so far */
        public long trainSteps() {
            return trainSteps;
        }

        /** @return true once every train has left */
        public boolean finished() {
            return disposed == trains;
        }
    }

    /**
     * Runs the scenario and prints train-steps, wall time and train-steps per second; with {@code --exits FILE}
     * writes every train's exit time to it, with {@code --check FILE} compares them with a file written so;
     * {@code --ato MARGIN_KMH} runs it event-driven with the followers' release rule of that margin
     * ({@code bench/sumo/exit-times-moving-block-ato.csv} is {@code --ato 5}'s); event-driven runs are supervised
     * at events unless {@code --cyclic-supervision}; {@code --follow-ahead HORIZON_S} plans the followers against the
     * motion of the train ahead over that horizon, event-driven, or calculated every second with
     * {@code --closed-form}.
     *
     * @param args {@code [--trains N] [--signals M] [--closed-form] [--event-driven] [--cyclic-supervision]
     *     [--ato MARGIN_KMH] [--follow-ahead HORIZON_S] [--repeat K] [--exits FILE] [--check FILE]}
     * @throws IOException if a file cannot be read or written
     */
    public static void main(String[] args) throws IOException {
        int trains = TRAINS;
        double signals = 0.0;
        boolean closedForm = false;
        boolean eventDriven = false;
        boolean cyclicSupervision = false;
        boolean atEvents = false;
        Speed ato = null;
        double followAhead = Double.NaN;
        int repeat = 1;
        Path exitsOut = null;
        Path check = null;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--trains": trains = Integer.parseInt(args[++i]); break;
                case "--signals": signals = Double.parseDouble(args[++i]); break;
                case "--closed-form": closedForm = true; break;
                case "--event-driven": eventDriven = true; break;
                case "--cyclic-supervision": cyclicSupervision = true; break;
                case "--at-events": atEvents = true; break;
                case "--ato": ato = Speed.ofKmh(Double.parseDouble(args[++i])); eventDriven = true; break;
                case "--follow-ahead": followAhead = Double.parseDouble(args[++i]); break;
                case "--repeat": repeat = Integer.parseInt(args[++i]); break;
                case "--exits": exitsOut = Paths.get(args[++i]); break;
                case "--check": check = Paths.get(args[++i]); break;
                default: throw new IllegalArgumentException("unknown option " + args[i]
                        + "; usage: [--trains N] [--signals M] [--closed-form] [--event-driven] [--cyclic-supervision]"
                        + " [--ato MARGIN_KMH] [--follow-ahead HORIZON_S] [--repeat K] [--exits FILE] [--check FILE]");
            }
        }
        // Followers planned against the motion ahead need closed form: event-driven unless calculated in closed form.
        eventDriven |= !Double.isNaN(followAhead) && !closedForm;
        PrintStream out = System.out;
        Result r = null;
        for (int k = 0; k < repeat; k++) {
            long t0 = System.nanoTime();
            long cpu0 = cpuNanos();
            r = eventDriven ? buildEventDriven(trains, signals, ato, !cyclicSupervision).followingHorizon(followAhead).run()
                    : new Run(trains, signals, closedForm, false, null, atEvents).followingHorizon(followAhead).run();
            double wall = (System.nanoTime() - t0) * 1e-9;
            double cpu = (cpuNanos() - cpu0) * 1e-9;
            out.printf(Locale.ROOT, "traindyn: %d trains, %s, last exit %.3f s, %d train-steps in %.3f s"
                            + " (%.3f s CPU): %.0f train-steps/s%n", trains,
                    (signals > 0 ? "signals every " + signals + " m" : "moving block")
                            + (ato != null ? ", release margin " + ato.toKmh() + " km/h" : "")
                            + (Double.isNaN(followAhead) ? "" : ", following the motion ahead for " + followAhead + " s")
                            + (eventDriven ? cyclicSupervision ? ", cyclic supervision" : ", supervised at events"
                                    : atEvents ? ", calculated every second, supervised at events" : ""),
                    r.endS(),
                    r.trainSteps(), wall,
                    cpu, r.trainSteps() / wall);
            out.printf(Locale.ROOT, "plans: %d, %.3f per train-step%n", r.plans(),
                    (double) r.plans() / Math.max(1, r.trainSteps()));
        }
        if (exitsOut != null) {
            Files.write(exitsOut, exitLines(r), StandardCharsets.UTF_8);
        }
        if (check != null) {
            List<String> expected = Files.readAllLines(check, StandardCharsets.UTF_8);
            List<String> actual = exitLines(r);
            int differ = 0;
            for (int i = 0; i < Math.max(expected.size(), actual.size()); i++) {
                String e = i < expected.size() ? expected.get(i) : "(none)";
                String a = i < actual.size() ? actual.get(i) : "(none)";
                if (!e.equals(a)) {
                    if (differ++ < 10) {
                        out.println("exit differs: expected " + e + ", got " + a);
                    }
                }
            }
            out.println(differ == 0 ? "exit times: all " + actual.size() + " lines as in " + check
                    : "exit times: " + differ + " lines differ from " + check);
        }
    }

    /**
     * Every train's exit time to the millisecond, one line each: {@code train,exit_s}.
     *
     * @param r a result
     * @return the lines, with a header
     */
    public static List<String> exitLines(Result r) {
        List<String> lines = new ArrayList<>();
        lines.add("train,exit_s");
        double[] e = r.exitTimesS();
        for (int i = 0; i < e.length; i++) {
            lines.add(String.format(Locale.ROOT, "%d,%.3f", i, e[i]));
        }
        return lines;
    }

    private static long cpuNanos() {
        java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
        return mx.isCurrentThreadCpuTimeSupported() ? mx.getCurrentThreadCpuTime() : 0L;
    }
}
