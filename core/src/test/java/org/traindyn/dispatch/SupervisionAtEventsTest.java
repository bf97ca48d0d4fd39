package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.Arrays;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.io.TrainCatalogue;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;

/**
 * The supervision at events ({@link RailModel#superviseAtEvents()}) against the cyclic one: the same trains on the
 * same line, planned event-driven in closed form (no cyclic calculation), the rail model supervising every train every
 * second or only at its events.
 */
class SupervisionAtEventsTest {

    /** What a run of the line gave. */
    static final class Line {
        final double[] exitsS;
        long looks;
        long trainSteps;
        long plans;

        Line(int trains) {
            exitsS = new double[trains];
            Arrays.fill(exitsS, Double.NaN);
        }
    }

    /**
     * A 20 km line, an RB425 every 60 s from rest at 200 m, each to the line's end at speed; a signal every 2 km or
     * none (moving block).
     */
    static Line run(int trains, boolean signals, boolean atEvents) {
        return run(trains, signals, atEvents, TrainCatalogue.find("RB425").orElseThrow());
    }

    /** As {@link #run(int, boolean, boolean)}, with trains of the given characteristics. */
    static Line run(int trains, boolean signals, boolean atEvents, TrainCharacteristics emu) {
        return run(trains, signals, atEvents, emu, false);
    }

    /**
     * As {@link #run(int, boolean, boolean, TrainCharacteristics)}; {@code calculated} true for the paper's way: the
     * cyclic {@code calculateSpeeds} every second (supervised every second unless {@code atEvents}).
     */
    static Line run(int trains, boolean signals, boolean atEvents, TrainCharacteristics emu, boolean calculated) {
        Line out = new Line(trains);
        Simulation sim = new Simulation(3);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, 20_000, 0));
        for (int k = 1; signals && k < 10; k++) {
            net.addSignal("S" + k, line, 2_000.0 * k, Direction.FORWARD);
        }
        RailModel model = RailModel.create(sim, net);
        if (atEvents) {
            model.superviseAtEvents();
        }
        model.occupancy().onCollision(c -> fail("collision at " + sim.time() + " s: " + c));
        sim.runAsCurrent(() -> TrainDynamics.getInstance().setClosedForm(true));
        int[] made = {0};
        int[] left = {0};
        new TrainSource<DynTrain>(model, "west", () -> new DynTrain(model, String.valueOf(made[0]++), emu))
                .entry(line, 200, Direction.FORWARD).interarrival(60).maxArrivals(trains)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t))
                .connect(new TrainMoveTo<DynTrain>(model, "to the end").target(line)
                        .finish(TrainMoveTo.Finish.DO_NOT_STOP))
                .connect(new TrainDispose<DynTrain>(model, "east").onEnter(t -> {
                    TrainDynamics.getInstance().removeTrain(t);
                    out.exitsS[Integer.parseInt(t.getName())] = sim.time();
                    if (++left[0] == trains) {
                        sim.stop();
                    }
                }));
        sim.scheduleCyclic(0.0, 1.0, () -> {
            out.trainSteps += model.trains().size();
            if (calculated) {
                TrainDynamics.getInstance().calculateSpeeds(sim.time());
            }
        });
        sim.runUntil(6 * 3600);
        out.looks = model.dispatcher().authorityLooks();
        out.plans = sim.attachment(TrainDynamics.class, TrainDynamics::new).plans();
        return out;
    }

    private static double largestDifference(double[] a, double[] b) {
        double d = 0.0;
        for (int i = 0; i < a.length; i++) {
            assertTrue(Double.isFinite(a[i]) && Double.isFinite(b[i]), "train " + i + " left: " + a[i] + ", " + b[i]);
            d = Math.max(d, Math.abs(a[i] - b[i]));
        }
        return d;
    }

    /**
     * With a signal every 2 km each train asks for its next block when its approach distance reaches the end of its
     * authority, rather than at every second: the trains leave when they leave supervised every second to a few
     * milliseconds (the block is granted before any train would brake for it, or at the release that frees it in both;
     * what remains is the re-plans at other instants: RB425's tractive effort has no closed form, so its traction is
     * stepped by RK4 from wherever a re-plan falls: the leader 3.6 ms, the others 0.7 ms), and their authorities are
     * looked at a thirtieth of the times (142 of 4,317: a train waiting for a block is asked again when the rear ahead
     * passes a signal, not whenever the train ahead asks for more; that was 226).
     */
    @Test
    void onASignalledLineTheTrainsLeaveAsSupervisedEverySecondAfterAFractionOfTheLooks() {
        Line cyclic = run(8, true, false);
        Line events = run(8, true, true);
        double d = largestDifference(cyclic.exitsS, events.exitsS);
        System.out.printf(Locale.ROOT, "signals every 2 km, 8 trains: exits at events within %.1e s of every second's"
                        + " supervision; authority looked at %d times (%d every second, %d train-steps)%n", d,
                events.looks, cyclic.looks, cyclic.trainSteps);
        assertTrue(d <= 0.004, "exits within " + d + " s");
        assertTrue(cyclic.looks >= cyclic.trainSteps, cyclic.looks + " looks every second");
        assertTrue(events.looks < 0.04 * cyclic.looks, events.looks + " looks at events, " + cyclic.looks + " cyclic");
    }

    /** A 400 t unit of 250 kN falling to 80 kN at 160 km/h, whose motion has closed forms. */
    private static TrainCharacteristics closedFormUnit() {
        return org.traindyn.TrainCharacteristics.builder("closed-form unit")
                .vehicle(org.traindyn.Vehicle.tractionUnit("unit").massTonnes(400).rotatingMassFactor(1.06).lengthM(200)
                        .maxSpeed(org.traindyn.units.Speed.ofKmh(160)).build())
                .tractiveEffort(org.traindyn.physics.TabulatedTractiveEffort.ofKmhKilonewtons(
                        new double[] {0, 60, 120, 160}, new double[] {250, 230, 130, 80}))
                .resistance(new org.traindyn.physics.DavisResistance(6_000.0, 120.0, 6.0))
                .brakingDecelerationMps2(0.6)
                .build();
    }

    /**
     * A train whose motion has closed forms (a tractive-effort table, a quadratic resistance, constant braking: a
     * 400 t unit of 250 kN falling to 80 kN at 160 km/h): re-planned at other instants it runs the same motion, and with
     * a signal every 2 km the exits at events are those supervised every second (to 1e-9 s; they are equal here), and
     * each train enters when it does supervised every second (the source brings the records on its entry up to now).
     */
    @Test
    void aTrainInClosedFormLeavesWhenItDoesSupervisedEverySecond() {
        TrainCharacteristics unit = closedFormUnit();
        Line cyclic = run(8, true, false, unit);
        Line events = run(8, true, true, unit);
        double d = largestDifference(cyclic.exitsS, events.exitsS);
        System.out.printf(Locale.ROOT, "signals every 2 km, 8 trains in closed form: exits at events within %.1e s of"
                + " every second's supervision%n", d);
        assertTrue(d <= 1e-9, "exits within " + d + " s");
        assertEquals(cyclic.trainSteps, events.trainSteps, "train-steps: each train enters at the same second");
    }

    /**
     * On moving block, trains with closed forms run event-driven (no calculation, supervised at events) as the paper's
     * way runs them (calculated and supervised every second, in closed form): every exit the same to 1e-9 s (here
     * 6e-14 s; 1.7e-4 s before, and 3.2 s down SUMO's queue of 400). Three things had made them differ: a follower
     * re-planned
     * between two looks at its authority kept a whole period's run clear of its braking point instead of the run to
     * the next look; a follower holding on the curve of its lead held on after the train ahead had left; and the
     * source saw its entry as the train ahead had left it at its last event.
     */
    @Test
    void onMovingBlockTrainsInClosedFormRunEventDrivenAsCalculatedEverySecond() {
        TrainCharacteristics unit = closedFormUnit();
        Line paper = run(8, false, false, unit, true);
        Line events = run(8, false, true, unit);
        double d = largestDifference(paper.exitsS, events.exitsS);
        System.out.printf(Locale.ROOT, "moving block, 8 trains in closed form: exits event-driven at events within"
                + " %.1e s of the cyclic calculation's; %d plans (%d calculated every second)%n", d, events.plans,
                paper.plans);
        assertTrue(d <= 1e-9, "exits within " + d + " s");
        assertEquals(paper.trainSteps, events.trainSteps, "train-steps: each train enters at the same second");
    }

    /**
     * Runs a leader cruising at 30 m/s with its head at 6 km and a follower at 10 m/s with its head at 3.5 km (the
     * closed-form unit, 200 m), the follower told at 2.5 s to reach 30 m/s, for 300 s on moving block, and gives the
     * follower's head at the end, m, and the plans made.
     */
    private static double[] followerWellBehind(boolean eventDriven) {
        Simulation sim = new Simulation(5);
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack line = net.addTrack("line", ShapePolyLine.of(0, 0, 40_000, 0));
        RailModel model = RailModel.create(sim, net);
        if (eventDriven) {
            model.superviseAtEvents();
        }
        model.occupancy().onCollision(c -> fail("collision at " + sim.time() + " s: " + c));
        TrainCharacteristics unit = closedFormUnit();
        DynTrain[] trains = new DynTrain[2];
        sim.runAsCurrent(() -> {
            TrainDynamics td = TrainDynamics.getInstance();
            td.setClosedForm(true);
            double[] heads = {6_000.0, 3_500.0};
            double[] speeds = {30.0, 10.0};
            for (int k = 0; k < 2; k++) {
                DynTrain t = new DynTrain(model, "T" + k, unit);
                t.enter(org.traindyn.network.TrackPosition.of(line, heads[k], Direction.FORWARD), speeds[k]);
                td.addTrain(t);
                t.startMove(t.routeTo(line, Double.NaN), unit.maxSpeedMps(), false, () -> { });
                td.accelerate(t, speeds[k]);
                trains[k] = t;
            }
        });
        if (!eventDriven) {
            sim.scheduleCyclic(0.0, 1.0, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        }
        // Told once the calculation's period is known (two calculations made), as a timetable's command comes.
        sim.schedule(2.5, () -> TrainDynamics.getInstance().accelerate(trains[1], 30.0));
        sim.runUntil(300.0);
        return new double[] {trains[1].getRouteDistance(),
            sim.attachment(TrainDynamics.class, TrainDynamics::new).plans(), model.dispatcher().authorityLooks()};
    }

    /**
     * A follower well behind the rear ahead (its authority ends at the reservation of the train ahead, its braking
     * curve far short of it) accelerates as it would alone: event-driven it runs its whole piece to its speed, planned
     * once, then cruises in pieces that end where it would come near the curve of its lead (65 s each here), and is
     * looked at once in each, where the paper's way plans it every second while it accelerates and looks at its
     * authority every second. Its head after 300 s is the same to a micrometre (closed form either way; they agree
     * to the printed micrometre), for a fifth of the plans (10 against 53; 53 event-driven too when each period was
     * planned) and a quarter of the looks (235 against 907, the leader's included; 811 when the follower was looked
     * at every second).
     */
    @Test
    void aFollowerWellBehindTheRearAheadRunsItsWholePieceEventDriven() {
        double[] paper = followerWellBehind(false);
        double[] events = followerWellBehind(true);
        System.out.printf(Locale.ROOT, "follower well behind the rear ahead: head after 300 s %.6f m event-driven,"
                + " %.6f m calculated every second; %.0f plans against %.0f, %.0f looks at authority against %.0f%n",
                events[0], paper[0], events[1], paper[1], events[2], paper[2]);
        assertEquals(paper[0], events[0], 1e-6, "the follower's head after 300 s, m");
        assertTrue(events[1] < 0.25 * paper[1], events[1] + " plans event-driven, " + paper[1] + " every second");
        assertTrue(events[2] < 0.3 * paper[2], events[2] + " looks at authority event-driven, " + paper[2]
                + " every second");
    }

    /**
     * On moving block a follower whose authority ends at the reservation of the train ahead is looked at every second
     * as before; the leader asking at its approach point (a second's run further) instead of every second, and the
     * re-plans at other instants that follow, move the exits by a tenth of a second (the leader 0.115 s earlier, the
     * others 0.033 s), and no two trains ever meet.
     */
    @Test
    void onMovingBlockTheTrainsLeaveWithinASecondOfTheCyclicSupervisionAndNeverMeet() {
        Line cyclic = run(8, false, false);
        Line events = run(8, false, true);
        double d = largestDifference(cyclic.exitsS, events.exitsS);
        System.out.printf(Locale.ROOT, "moving block, 8 trains: exits at events within %.3f s of every second's"
                + " supervision%n", d);
        assertTrue(d < 0.12, "exits within " + d + " s");
    }

    /**
     * The single line at events: dispatched, all six trains leave as supervised every second (to the tenth of
     * a second printed there); reservation alone, the deadlock is reported with the same two trains as soon as the
     * second of them stands refused, not at the next whole second.
     */
    @Test
    void onTheSingleLineDispatchingKeepsTrafficMovingAndTheDeadlockIsReportedAtOnce() {
        SingleLineCrossingTest.Run cyclic = SingleLineCrossingTest.run(DispatchingRules.firstComeFirstServed(), false);
        SingleLineCrossingTest.Run events = SingleLineCrossingTest.run(DispatchingRules.firstComeFirstServed(), true);
        assertNull(events.deadlock);
        assertEquals(cyclic.left, events.left);
        assertEquals(cyclic.loopTrack, events.loopTrack);
        SingleLineCrossingTest.Run stuck = SingleLineCrossingTest.run(DispatchingRules.reservationOnly(), true);
        System.out.println("single line, reservation only, at events: " + stuck.deadlock);
        assertTrue(stuck.deadlock != null && stuck.deadlock.contains("train 'eb0'")
                && stuck.deadlock.contains("train 'wb0'"), String.valueOf(stuck.deadlock));
    }

    /**
     * The random single lines of {@link RandomTrafficTest} (plain trains and the dynamics' trains, calculated every
     * second) supervised at events: safety checked after every event, every run ends with every train gone or in a
     * reported deadlock whose trains stand in a cycle, none stuck unreported.
     */
    @Test
    void randomSingleLinesSupervisedAtEventsEndAllGoneOrInAReportedDeadlock() {
        int allLeft = 0;
        int deadlocks = 0;
        for (long seed = 1; seed <= 150; seed++) {
            RandomTrafficTest.Outcome o = RandomTrafficTest.run(seed, true, DispatchingRules.firstComeFirstServed(),
                    true);
            if (o.end() == RandomTrafficTest.End.STUCK) {
                fail("seed " + seed + " stuck: " + RandomTrafficTest.describe(o.model));
            }
            if (o.end() == RandomTrafficTest.End.ALL_LEFT) {
                allLeft++;
            } else {
                deadlocks++;
            }
        }
        System.out.printf(Locale.ROOT, "random single lines (extended) at events: %d of 150 all left, %d deadlocks"
                + " reported%n", allLeft, deadlocks);
        assertTrue(allLeft >= 149, allLeft + " of 150 all left");
    }

    /**
     * The random single lines of {@link RandomTrafficTest} (extended generator, 150 seeds), the dynamics' trains planned
     * in closed form, calculated every second and supervised at events: the calculations leave a train alone while
     * its piece runs on, without asking where it must stop, and after every event still no two trains cover the same
     * track and none has its head beyond its authority; each run ends with every train gone or in a reported deadlock.
     */
    @Test
    void randomSingleLinesInClosedFormCalculatedEverySecondAndSupervisedAtEventsNeverOverlap() {
        int allLeft = 0;
        for (long seed = 1; seed <= 150; seed++) {
            RandomTrafficTest.Outcome o = RandomTrafficTest.run(seed, true, DispatchingRules.firstComeFirstServed(),
                    true, true);
            if (o.end() == RandomTrafficTest.End.STUCK) {
                fail("seed " + seed + " stuck: " + RandomTrafficTest.describe(o.model));
            }
            if (o.end() == RandomTrafficTest.End.ALL_LEFT) {
                allLeft++;
            }
        }
        System.out.printf(Locale.ROOT, "random single lines (extended) in closed form, calculated every second and"
                + " supervised at events: %d of 150 all left%n", allLeft);
        assertTrue(allLeft >= 149, allLeft + " of 150 all left");
    }
}
