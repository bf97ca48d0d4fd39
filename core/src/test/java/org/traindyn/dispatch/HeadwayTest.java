package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.Trajectory;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

/**
 * The shortest headway at which a follower runs unhindered behind an identical leader, measured in
 * the simulation (bisection on the departure gap), against the blocking-time headway worked out
 * from the leader's running-time calculation: with fixed block sections and with moving block.
 */
class HeadwayTest {

    private static final double LINE_M = 20_000.0;
    private static final double LENGTH_M = 400.0;
    private static final double LIMIT_KMH = 160.0;
    /** OSRD's standard train brakes at a constant 0.5 m/s², which is also what moving block assumes. */
    private static final double BRAKING_MPS2 = 0.5;
    /** The period of the calculations, s. */
    private static final double PERIOD_S = 1.0;
    /**
     * How far ahead of its braking point a follower planned without a known period begins to brake, s (the driver's
     * own lead, DrivingTolerances.MOVING_LEAD_S).
     */
    private static final double EVENT_DRIVEN_LEAD_S = 0.5;

    /** Runs a leader departing at 0 s and a follower at gapS; returns {leader's, follower's} running time. */
    private static double[] run(double gapS, boolean signals) {
        return run(gapS, signals, false, null);
    }

    /**
     * As {@link #run(double, boolean)}; event-driven: planned in closed form without the cyclic calculation, each
     * train planned again at the end of each piece and when its authority grows, the followers by the release rule
     * of the margin given (null: none).
     */
    private static double[] run(double gapS, boolean signals, boolean eventDriven, Speed releaseMargin) {
        return run(gapS, signals, eventDriven, releaseMargin, Double.NaN);
    }

    /** As {@link #run(double, boolean, boolean, Speed)}, the followers planned against the motion ahead (NaN: not). */
    private static double[] run(double gapS, boolean signals, boolean eventDriven, Speed releaseMargin,
                                double followingHorizonS) {
        Simulation sim = new Simulation(1);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, LINE_M, 0), Speed.ofKmh(LIMIT_KMH));
        if (signals) {
            for (double x = 2000; x < LINE_M; x += 2000) {
                net.addSignal("S" + (int) x, line, x, Direction.FORWARD);
            }
        }
        RailModel model = RailModel.create(sim, net);
        if (eventDriven) {
            sim.runAsCurrent(() -> {
                TrainDynamics.getInstance().setClosedForm(true);
                TrainDynamics.getInstance().setFollowerReleaseMargin(releaseMargin);
                TrainDynamics.getInstance().setFollowingHorizon(followingHorizonS);
            });
        }
        List<double[]> times = new ArrayList<>();
        TrainSource<DynTrain> source = new TrainSource<>(model, "source",
                () -> new DynTrain(model, "t" + times.size(), TestTrains.osrdStandard()))
                .entry(line, LENGTH_M, Direction.FORWARD).arrivalTimes(0.0, gapS)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t));
        double[] entered = new double[2];
        int[] n = {0};
        source.connect(new TrainMoveTo<DynTrain>(model, "run").target(line).finish(TrainMoveTo.Finish.DO_NOT_STOP)
                        .onEnter(t -> entered[n[0]++] = sim.time()))
                .connect(new TrainDispose<DynTrain>(model, "end").onEnter(t -> {
                    TrainDynamics.getInstance().removeTrain(t);
                    times.add(new double[] {sim.time()});
                }));
        if (!eventDriven) {
            sim.scheduleCyclic(0.0, PERIOD_S, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        }
        sim.runUntil(3600.0);
        assertEquals(2, times.size(), "both trains ran through");
        return new double[] {times.get(0)[0] - 0.0, times.get(1)[0] - gapS};
    }

    /** The smallest departure gap, s, at which the follower's running time is the leader's (to 1 ms). */
    private static double measuredMinimumHeadway(boolean signals) {
        return measuredMinimumHeadway(signals, false, null);
    }

    /** As {@link #measuredMinimumHeadway(boolean)}, run as {@link #run(double, boolean, boolean, Speed)} runs. */
    private static double measuredMinimumHeadway(boolean signals, boolean eventDriven, Speed releaseMargin) {
        return measuredMinimumHeadway(signals, eventDriven, releaseMargin, Double.NaN);
    }

    /** As {@link #measuredMinimumHeadway(boolean, boolean, Speed)}, the followers planned against the motion ahead. */
    private static double measuredMinimumHeadway(boolean signals, boolean eventDriven, Speed releaseMargin,
                                                 double followingHorizonS) {
        double lo = 10.0;
        double hi = 600.0;
        while (hi - lo > 0.01) {
            double mid = 0.5 * (lo + hi);
            double[] r = run(mid, signals, eventDriven, releaseMargin, followingHorizonS);
            if (r[1] - r[0] > 1e-3) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return hi;
    }

    /**
     * The leader's run from rest at 400 m, finely sampled: calculated 5 km beyond the line's end,
     * so that up to the end it runs through at speed as in the simulation (the calculation ends at rest).
     */
    private static Trajectory leader() {
        Route route = Route.builder("line").section(LENGTH_M, LINE_M + 5000, Speed.ofKmh(LIMIT_KMH), 0.0).build();
        RunningTimeResult r = RunningTimeCalculator.withDefaults().withStepS(0.05).calculate(TestTrains.osrdStandard(),
                route);
        return r.trajectory();
    }

    /** The time the leader's head reaches a position (linear between fine samples; the run ends at rest). */
    private static double timeAt(Trajectory tr, double x) {
        for (int i = 1; i < tr.size(); i++) {
            if (tr.positionM(i) >= x) {
                double s0 = tr.positionM(i - 1);
                double s1 = tr.positionM(i);
                // Within a sample the speed is nearly constant: interpolate in position.
                return tr.timeS(i - 1) + (tr.timeS(i) - tr.timeS(i - 1)) * (x - s0) / Math.max(1e-12, s1 - s0);
            }
        }
        return tr.timeS(tr.size() - 1);
    }

    private static double speedAt(Trajectory tr, double x) {
        for (int i = 1; i < tr.size(); i++) {
            if (tr.positionM(i) >= x) {
                double u = (x - tr.positionM(i - 1)) / Math.max(1e-12, tr.positionM(i) - tr.positionM(i - 1));
                double e0 = tr.speedMps(i - 1) * tr.speedMps(i - 1);
                double e1 = tr.speedMps(i) * tr.speedMps(i);
                return Math.sqrt(e0 + u * (e1 - e0));
            }
        }
        return 0.0;
    }

    /**
     * Blocking-time headway of fixed blocks: block k (signal x_k to x_{k+1}) is needed from the
     * moment the follower would have to begin braking for x_k (where its speed meets the braking
     * curve to a stand at x_k; at rest at the start for the first block) and released when the
     * leader's rear passes x_{k+1} (the last block when the leader leaves at the end). The
     * headway is the largest difference over the blocks.
     */
    private static double analyticFixedBlock(Trajectory tr) {
        double end = LINE_M;
        List<Double> signals = new ArrayList<>();
        for (double x = 2000; x < LINE_M; x += 2000) {
            signals.add(x);
        }
        double worst = timeAt(tr, signals.get(0) + LENGTH_M); // the first block, from rest at 400 m
        for (int k = 0; k < signals.size(); k++) {
            double xk = signals.get(k);
            double release = k + 1 < signals.size() ? timeAt(tr, signals.get(k + 1) + LENGTH_M) : timeAt(tr, end);
            // The braking point for x_k: the first place where v² ≥ 2·b·(x_k − s).
            double p = LENGTH_M;
            for (double s = LENGTH_M; s < xk; s += 0.01) {
                double v = speedAt(tr, s);
                if (v * v >= 2.0 * BRAKING_MPS2 * (xk - s)) {
                    p = s;
                    break;
                }
            }
            worst = Math.max(worst, release - timeAt(tr, p));
        }
        return worst;
    }

    /**
     * Moving block: the follower at x with speed v needs the leader's rear beyond x + margin +
     * v²/(2·b) (it plans to stand behind where the leader's rear is now), and, planned once a period (1 s)
     * against the rear as it is then, beyond the run to the next calculation at that speed as well:
     * H ≥ t(x + L + m + v·T + v²/2b) − t(x), until the leader has left at the end.
     */
    private static double analyticMovingBlock(Trajectory tr) {
        return analyticMovingBlock(tr, PERIOD_S);
    }

    /** As {@link #analyticMovingBlock(Trajectory)}, with a lead of {@code leadS} in place of the period's run. */
    private static double analyticMovingBlock(Trajectory tr, double leadS) {
        double worst = 0.0;
        double leaves = timeAt(tr, LINE_M);
        for (double x = LENGTH_M; x < LINE_M; x += 1.0) {
            double v = speedAt(tr, x);
            double need = x + LENGTH_M + RailModel.DEFAULT_SAFETY_MARGIN_M + v * leadS
                    + v * v / (2.0 * BRAKING_MPS2);
            double release = need >= LINE_M ? leaves : timeAt(tr, need);
            worst = Math.max(worst, release - timeAt(tr, x));
        }
        return worst;
    }

    @Test
    void theMinimumHeadwayIsTheBlockingTimeHeadwayWithFixedBlocksAndWithMovingBlock() {
        Trajectory tr = leader();
        double fixedAnalytic = analyticFixedBlock(tr);
        double fixedMeasured = measuredMinimumHeadway(true);
        double movingAnalytic = analyticMovingBlock(tr);
        double movingMeasured = measuredMinimumHeadway(false);
        System.out.printf(Locale.ROOT, "minimum headway, fixed block (2 km): simulation %.2f s, blocking time %.2f s;"
                + " moving block: simulation %.2f s, blocking time %.2f s%n", fixedMeasured, fixedAnalytic,
                movingMeasured, movingAnalytic);
        // Issue 10 asks for 1 %.
        assertEquals(fixedAnalytic, fixedMeasured, 0.01 * fixedAnalytic, "fixed block");
        assertEquals(movingAnalytic, movingMeasured, 0.01 * movingAnalytic, "moving block");
    }

    /**
     * Moving block without the cyclic calculation (closed form, each train planned at the end of each piece and when
     * its authority grows), with and without the followers' release rule. Without it a follower behind the moving
     * rear is planned a period at a time at the supervision's looks, keeping its run to the next look clear of the
     * braking point, as the cyclic way does: the blocking time with a period's run (54.56 s; measured 54.99 s, the
     * cyclic way's 54.99 s). With the rule it runs whole pieces, planned against the rear as it is at each look and
     * kept clear of the braking point by the driver's own lead of half a second: the blocking time with that lead in
     * place of the period's run (54.06 s). At the minimum headway the rule's follower never brakes.
     */
    @Test
    void theMovingBlockHeadwayEventDrivenIsTheBlockingTimeHeadwayWithAndWithoutTheFollowersReleaseRule() {
        Trajectory tr = leader();
        double analytic = analyticMovingBlock(tr, EVENT_DRIVEN_LEAD_S);
        double without = measuredMinimumHeadway(false, true, null);
        double with = measuredMinimumHeadway(false, true, Speed.ofKmh(5));
        System.out.printf(Locale.ROOT, "minimum headway, moving block, event-driven: simulation %.2f s, with the"
                + " release rule (5 km/h) %.2f s; blocking time %.2f s (%.2f s with a period's run of 1 s)%n",
                without, with, analytic, analyticMovingBlock(tr));
        double perPeriod = analyticMovingBlock(tr);
        assertEquals(perPeriod, without, 0.01 * perPeriod, "event-driven");
        assertEquals(analytic, with, 0.01 * analytic, "event-driven, with the release rule");
    }

    /**
     * Moving block event-driven, the follower planned against the motion of the train ahead over 240 s: it is kept
     * within braking distance of where the leader's rear will be, not where it was at a look, so the blocking time
     * counts no run ahead at all (53.56 s; 54.06 s with the driver's lead of half a second, 54.56 s with a period's
     * run). At the minimum headway the follower never brakes.
     */
    @Test
    void theMovingBlockHeadwayFollowingTheMotionAheadIsTheBlockingTimeHeadwayWithoutALead() {
        Trajectory tr = leader();
        double analytic = analyticMovingBlock(tr, 0.0);
        double measured = measuredMinimumHeadway(false, true, null, 240.0);
        System.out.printf(Locale.ROOT, "minimum headway, moving block, event-driven, following the motion ahead:"
                + " simulation %.2f s, blocking time %.2f s (%.2f s with a lead of %.1f s)%n", measured, analytic,
                analyticMovingBlock(tr, EVENT_DRIVEN_LEAD_S), EVENT_DRIVEN_LEAD_S);
        // To the search's resolution (0.01 s).
        assertEquals(analytic, measured, 0.02, "following the motion ahead");
    }
}
