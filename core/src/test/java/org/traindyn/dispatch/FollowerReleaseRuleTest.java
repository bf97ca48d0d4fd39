package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.testing.TestTrains;
import org.traindyn.units.Speed;

/**
 * The followers' release rule on moving block ({@link TrainDynamics#setFollowerReleaseMargin}), planned in closed form
 * without the cyclic calculation: OSRD's standard train (450 kN falling to 180 kN at 300 km/h, braking at 0.5 m/s²)
 * from rest at 400 m on a 30 km line without a limit, so that the leader accelerates nearly all the way, and
 * followers 20 s apart, each hindered by the one ahead.
 */
class FollowerReleaseRuleTest {

    private static final double LINE_M = 30_000.0;
    private static final double ENTRY_HEAD_M = 400.0;
    private static final double GAP_S = 20.0;

    /** What one run gave. */
    private static final class Outcome {
        long plans;
        double[] exitsS;
        long events;
        /** The largest excess of a head over its authority and over the rear ahead less the margin, m. */
        double worstBeyondAuthorityM = Double.NEGATIVE_INFINITY;
        double worstBeyondRearAheadM = Double.NEGATIVE_INFINITY;
    }

    /**
     * Runs {@code trains} trains 20 s apart, event by event; after each event every head is checked against its
     * authority and against the rear of the train ahead (less the safety margin).
     *
     * @param releaseMargin the rule's margin, null without the rule
     * @param setThenClear true to set a margin of 5 km/h first and then the one given (the setting's way back)
     */
    private static Outcome run(int trains, Speed releaseMargin, boolean setThenClear) {
        Simulation sim = new Simulation(1);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, LINE_M, 0));
        RailModel model = RailModel.create(sim, net);
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.setClosedForm(true);
            if (setThenClear) {
                td.setFollowerReleaseMargin(Speed.ofKmh(5));
            }
            if (releaseMargin != null || setThenClear) {
                td.setFollowerReleaseMargin(releaseMargin);
            }
        });
        Outcome out = new Outcome();
        out.exitsS = new double[trains];
        int[] made = {0};
        TrainSource<DynTrain> source = new TrainSource<>(model, "source",
                () -> new DynTrain(model, "t" + made[0]++, TestTrains.osrdStandard()))
                .entry(line, ENTRY_HEAD_M, Direction.FORWARD).interarrival(GAP_S).maxArrivals(trains)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t));
        int[] left = {0};
        source.connect(new TrainMoveTo<DynTrain>(model, "run").target(line).finish(TrainMoveTo.Finish.DO_NOT_STOP))
                .connect(new TrainDispose<DynTrain>(model, "end").onEnter(t -> {
                    TrainDynamics.getInstance().removeTrain(t);
                    out.exitsS[Integer.parseInt(t.getName().substring(1))] = sim.time();
                    left[0]++;
                }));
        while (left[0] < trains) {
            double t = sim.nextEventTime();
            if (!(t <= 7200.0)) {
                fail("not all trains left: " + left[0] + " of " + trains);
            }
            sim.runUntil(t);
            check(model, out);
            out.events++;
        }
        out.plans = sim.attachment(TrainDynamics.class, TrainDynamics::new).plans();
        return out;
    }

    private static void check(RailModel model, Outcome out) {
        List<Train> on = model.trains();
        for (Train t : on) {
            double head = t.getRouteDistance();
            out.worstBeyondAuthorityM = Math.max(out.worstBeyondAuthorityM, head - t.getAuthorityDistanceM());
            for (Train ahead : on) {
                double aheadHead = ahead.getRouteDistance();
                if (ahead != t && aheadHead > head) {
                    double rear = aheadHead - ahead.getLengthM();
                    out.worstBeyondRearAheadM = Math.max(out.worstBeyondRearAheadM,
                            head - (rear - RailModel.DEFAULT_SAFETY_MARGIN_M));
                }
            }
        }
    }

    /**
     * Behind a leader that accelerates from rest nearly to 300 km/h, a follower 20 s behind brakes, is released,
     * brakes again. Without the rule it is planned a period at a time at each look at its authority (1 s), as the
     * cyclic way plans it: 440 plans. With a margin of 5 km/h it runs whole pieces and keeps braking until its
     * braking curve permits 5 km/h more than its speed: 297 plans, the follower out 0.35 s later (the leader alone:
     * 5 plans). At every event of both runs no head is beyond its authority nor within the safety margin of the rear
     * ahead.
     */
    @Test
    void aFollowerBehindAnAcceleratingLeaderIsPlannedFarLessOftenAndNeverBeyondItsAuthority() {
        long leaderAlone = run(1, null, false).plans;
        Outcome without = run(2, null, false);
        Outcome with = run(2, Speed.ofKmh(5), false);
        long followerWithout = without.plans - leaderAlone;
        long followerWith = with.plans - leaderAlone;
        System.out.printf(Locale.ROOT, "follower behind an accelerating leader: %d plans without the release rule,"
                        + " %d with a margin of 5 km/h; out at %.3f s and %.3f s; head at most %.3f m and %.3f m"
                        + " short of its authority%n", followerWithout, followerWith, without.exitsS[1],
                with.exitsS[1], -without.worstBeyondAuthorityM, -with.worstBeyondAuthorityM);
        assertEquals(without.exitsS[0], with.exitsS[0], "the leader runs alone either way");
        assertTrue(followerWith <= 300 && followerWith < 0.7 * followerWithout,
                followerWith + " plans with the rule, " + followerWithout + " without");
        assertTrue(with.exitsS[1] >= without.exitsS[1] && with.exitsS[1] < without.exitsS[1] + 1.5,
                "the follower is out a little later: " + with.exitsS[1] + " s against " + without.exitsS[1] + " s");
        for (Outcome o : new Outcome[] {without, with}) {
            assertTrue(o.worstBeyondAuthorityM <= 1e-6, "a head beyond its authority by " + o.worstBeyondAuthorityM
                    + " m");
            assertTrue(o.worstBeyondRearAheadM <= 1e-6, "a head within the margin of the rear ahead by "
                    + o.worstBeyondRearAheadM + " m");
        }
    }

    /**
     * Five trains, each behind an accelerating one, with margins of 0 (the same run as without the rule: a follower
     * braking below its braking curve is released at once), 2 and 10 km/h: every head stays within its authority.
     */
    @Test
    void fiveFollowersWithTheRuleStayWithinTheirAuthorities() {
        for (Speed margin : new Speed[] {Speed.ZERO, Speed.ofKmh(2), Speed.ofKmh(10)}) {
            Outcome o = run(5, margin, false);
            assertTrue(o.worstBeyondAuthorityM <= 1e-6, margin + ": a head beyond its authority by "
                    + o.worstBeyondAuthorityM + " m");
            assertTrue(o.worstBeyondRearAheadM <= 1e-6, margin + ": a head within the margin of the rear ahead by "
                    + o.worstBeyondRearAheadM + " m");
            for (int i = 1; i < o.exitsS.length; i++) {
                assertTrue(o.exitsS[i] > o.exitsS[i - 1] + GAP_S, margin + ": train " + i + " out after the one"
                        + " before");
            }
        }
    }

    /**
     * Off (the default, or set and then turned off again), the run is the rule-free one, to the bit: five trains'
     * exits and the plans as recorded without the rule. (Recorded again when the host was given whole chains of
     * closed-form pieces: the leader's exit moved by one ulp, the followers', which the period's looks at their
     * authority decide, by 9 to 281 ms; the plans 3,548 → 3,513. And again when a follower behind the moving rear
     * came to be planned a period at a time, as the cyclic way plans it: the followers 0.5 to 2.7 s later, the plans
     * 3,513 → 1,975.)
     */
    @Test
    void withoutTheRuleTheRunIsTheRuleFreeOneToTheBit() {
        double[] before = {479.2104930197287, 559.425039924093, 635.6722519223989, 708.4389918157341,
            778.3178536171531};
        for (boolean setThenClear : new boolean[] {false, true}) {
            Outcome o = run(5, null, setThenClear);
            for (int i = 0; i < before.length; i++) {
                assertEquals(Double.doubleToLongBits(before[i]), Double.doubleToLongBits(o.exitsS[i]),
                        "train " + i + ": " + o.exitsS[i] + " s against " + before[i] + " s");
            }
            assertEquals(1975, o.plans, "plans");
        }
    }

    /** The setting: off (null) by default, a speed when on, off again with null. */
    @Test
    void theMarginIsASpeedAndOffIsNull() {
        Simulation sim = new Simulation(1);
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            assertNull(td.getFollowerReleaseMargin());
            td.setFollowerReleaseMargin(Speed.ofKmh(7.2));
            assertEquals(2.0, td.getFollowerReleaseMargin().toMps(), 1e-12);
            td.setFollowerReleaseMargin(null);
            assertNull(td.getFollowerReleaseMargin());
        });
    }
}
