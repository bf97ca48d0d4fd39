package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainBlock;
import org.traindyn.blocks.TrainDelay;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackRoute;
import org.traindyn.testing.RegressionSeeds;
import org.traindyn.testing.TestTrains;

/**
 * Seeded random single lines with passing loops, dead-end sidings, traffic both ways, trains moved by the dynamics
 * and at constant rates, routes given or found: never two trains on the same track at once and never a train beyond
 * its movement authority (checked after every event), every deadlock reported with a real cycle, every train leaves
 * when there is none, the same seed the same run. Two generators: the first (the suite's long-standing one: loops of
 * two tracks, routes given east by the first track and west by the second), and an extended one (up to four loops of
 * two or three tracks, given routes through any track in either direction, stops at the loops). {@code
 * -Dtraindyn.randomTraffic=N} runs N networks of each instead of 200, {@code -Dtraindyn.randomTrafficRules=NAME}
 * dispatches them by other rules (reservation-only: the interlocking alone).
 */
class RandomTrafficTest {

    /** How a run ended. */
    enum End { ALL_LEFT, DEADLOCK, STUCK }

    /** What one run came to. */
    static final class Outcome {
        final List<String> events = new ArrayList<>();
        Deadlock deadlock;
        int trains;
        int left;
        RailModel model;
        long checks;

        End end() {
            return deadlock != null ? End.DEADLOCK : left == trains ? End.ALL_LEFT : End.STUCK;
        }

        String fingerprint() {
            return String.join("\n", events) + (deadlock == null ? "" : "\n" + deadlock);
        }
    }

    /** A line W terminal — (single line — loop station)* — single line — E terminal, and its traffic. */
    static Outcome run(long seed) {
        return run(seed, false, DispatchingRules.firstComeFirstServed());
    }

    /**
     * @param seed the network's and the traffic's seed
     * @param extended the extended generator
     * @param rules the dispatching rules
     * @return what happened
     */
    static Outcome run(long seed, boolean extended, DispatchingRules rules) {
        return run(seed, extended, rules, false);
    }

    /**
     * @param seed the network's and the traffic's seed
     * @param extended the extended generator
     * @param rules the dispatching rules
     * @param atEvents true to supervise the trains at events ({@link RailModel#superviseAtEvents()})
     * @return what happened
     */
    static Outcome run(long seed, boolean extended, DispatchingRules rules, boolean atEvents) {
        return run(seed, extended, rules, atEvents, false);
    }

    /**
     * @param seed the network's and the traffic's seed
     * @param extended the extended generator
     * @param rules the dispatching rules
     * @param atEvents true to supervise the trains at events ({@link RailModel#superviseAtEvents()})
     * @param closedForm true to plan the dynamics' trains in closed form ({@link TrainDynamics#setClosedForm})
     * @return what happened
     */
    static Outcome run(long seed, boolean extended, DispatchingRules rules, boolean atEvents, boolean closedForm) {
        Random r = new Random(seed);
        Simulation sim = new Simulation(seed);
        if (closedForm) {
            sim.runAsCurrent(() -> TrainDynamics.getInstance().setClosedForm(true));
        }
        RailwayNetwork net = new RailwayNetwork();
        boolean signalled = r.nextInt(8) != 0;
        Direction east = Direction.FORWARD;
        Direction west = Direction.BACKWARD;
        double x = 0;
        RailwayTrack westIn = net.addTrack("W in", ShapePolyLine.of(x, 0, x + 600, 0));
        RailwayTrack westOut = net.addTrack("W out", ShapePolyLine.of(x, -20, x + 600, 0));
        x += 600;
        int stations = extended ? r.nextInt(5) : r.nextInt(3);
        double loopMin = Double.POSITIVE_INFINITY;
        // Each station's tracks, in the order west to east drawn; the first is its main track.
        List<List<RailwayTrack>> loops = new ArrayList<>();
        List<RailwayTrack> lines = new ArrayList<>();
        RailwayTrack line = net.addTrack("line 0", ShapePolyLine.of(x, 0, x += 1000 + 5000 * r.nextDouble(), 0));
        lines.add(line);
        net.addTurnout("W throat", line.start(), westIn.end(), westOut.end());
        if (signalled) {
            net.addSignal("W exit", westIn, westIn.length() - 5, east);
            net.addSignal("line 0 W", line, 5, west);
        }
        for (int k = 0; k < stations; k++) {
            double loop = 500 + 700 * r.nextDouble();
            loopMin = Math.min(loopMin, loop);
            int tracks = extended && r.nextInt(3) == 0 ? 3 : 2;
            List<RailwayTrack> station = new ArrayList<>();
            station.add(net.addTrack("S" + k + " a", ShapePolyLine.of(x, 0, x + loop, 0)));
            station.add(net.addTrack("S" + k + " b", ShapePolyLine.of(x, 0, x + 50, 25, x + loop - 50, 25, x + loop, 0)));
            if (tracks == 3) {
                station.add(net.addTrack("S" + k + " c", ShapePolyLine.of(x, 0, x + 60, -25, x + loop - 60, -25,
                        x + loop, 0)));
            }
            List<org.traindyn.network.TrackEndpoint> westEnds = new ArrayList<>();
            List<org.traindyn.network.TrackEndpoint> eastEnds = new ArrayList<>();
            for (RailwayTrack t : station) {
                westEnds.add(t.start());
                eastEnds.add(t.end());
            }
            if (r.nextBoolean()) {
                RailwayTrack siding = net.addTrack("S" + k + " siding", ShapePolyLine.of(x, 0, x + 40, -30 - 20 * tracks,
                        x + 300, -30 - 20 * tracks));
                westEnds.add(siding.start());
            }
            net.addTurnout("S" + k + " W", line.end(), westEnds.toArray(new org.traindyn.network.TrackEndpoint[0]));
            x += loop;
            RailwayTrack next = net.addTrack("line " + (k + 1), ShapePolyLine.of(x, 0, x += 1000 + 5000 * r.nextDouble(), 0));
            net.addTurnout("S" + k + " E", next.start(), eastEnds.toArray(new org.traindyn.network.TrackEndpoint[0]));
            if (signalled) {
                net.addSignal("line " + k + " E", line, line.length() - 5, east);
                for (RailwayTrack t : station) {
                    String id = t.id().substring(t.id().length() - 1);
                    net.addSignal("S" + k + id + " E", t, t.length() - 5, east);
                    net.addSignal("S" + k + id + " W", t, 5, west);
                }
                net.addSignal("line " + (k + 1) + " W", next, 5, west);
            }
            loops.add(station);
            lines.add(next);
            line = next;
        }
        RailwayTrack eastOut = net.addTrack("E out", ShapePolyLine.of(x, 0, x + 600, 0));
        RailwayTrack eastIn = net.addTrack("E in", ShapePolyLine.of(x, 0, x + 600, -20));
        net.addTurnout("E throat", line.end(), eastOut.start(), eastIn.start());
        if (signalled) {
            net.addSignal("line E", line, line.length() - 5, east);
            net.addSignal("E exit", eastIn, 5, west);
        }
        RailModel model = RailModel.create(sim, net);
        model.dispatcher().setRules(rules);
        if (atEvents) {
            model.superviseAtEvents();
        }
        Outcome out = new Outcome();
        out.model = model;
        model.onDeadlock(d -> {
            if (out.deadlock == null) {
                out.deadlock = d;
                checkCycle(model, d);
            }
            sim.stop();
        });
        TrainDispose<Train> dispose = new TrainDispose<Train>(model, "out").onEnter(t -> {
            if (t instanceof DynTrain) {
                TrainDynamics.getInstance().removeTrain((DynTrain) t);
            }
            out.left++;
            out.events.add(String.format(Locale.ROOT, "%s left at %.6f", t.getName(), sim.time()));
        });
        double maxLength = Math.min(420.0, loopMin - 20.0);
        for (Direction dir : new Direction[] {east, west}) {
            int n = 1 + r.nextInt(extended ? 4 : 3);
            for (int i = 0; i < n; i++) {
                String name = (dir == east ? "E" : "W") + i;
                boolean dynamic = r.nextBoolean() && maxLength >= 400.0;
                boolean force = r.nextBoolean();
                double length = 100 + (maxLength - 100) * r.nextDouble();
                double a = 0.2 + 0.8 * r.nextDouble();
                double d = 0.3 + 0.7 * r.nextDouble();
                double cruise = 15 + 30 * r.nextDouble();
                double at = 1800 * r.nextDouble();
                boolean given = r.nextInt(3) != 0;
                // The extended generator: given routes by any track of each loop, and a stop at one of the loops.
                int[] through = new int[stations];
                for (int k = 0; k < stations; k++) {
                    through[k] = extended ? r.nextInt(loops.get(k).size()) : dir == east ? 0 : 1;
                }
                int stopAt = extended && stations > 0 && r.nextInt(3) == 0 ? r.nextInt(stations) : -1;
                double dwell = extended ? 30 + 90 * r.nextDouble() : 0.0;
                List<RailwayTrack> route = new ArrayList<>();
                if (dir == east) {
                    route.add(westIn);
                    for (int k = 0; k < stations; k++) {
                        route.add(lines.get(k));
                        route.add(loops.get(k).get(through[k]));
                    }
                    route.add(lines.get(stations));
                    route.add(eastOut);
                } else {
                    route.add(eastIn);
                    for (int k = stations; k > 0; k--) {
                        route.add(lines.get(k));
                        route.add(loops.get(k - 1).get(through[k - 1]));
                    }
                    route.add(lines.get(0));
                    route.add(westOut);
                }
                TrainSource<Train> source = new TrainSource<Train>(model, "src " + name, () -> {
                    if (dynamic) {
                        return new DynTrain(model, name, force ? TestTrains.osrdStandardForceBraking()
                                : TestTrains.osrdStandard());
                    }
                    Train t = new Train(model, name, length);
                    t.setAccelerationMps2(a);
                    t.setDecelerationMps2(d);
                    t.setCruiseSpeedMps(cruise);
                    return t;
                }).entry(dir == east ? westIn : eastIn, dir == east ? 500 : 100, dir).arrivalTimes(at)
                        .onExit(t -> {
                            if (t instanceof DynTrain) {
                                TrainDynamics.getInstance().addTrain((DynTrain) t);
                            }
                        });
                TrainBlock<Train> last = source;
                if (stopAt >= 0) {
                    RailwayTrack stop = loops.get(stopAt).get(through[stopAt]);
                    int upTo = route.indexOf(stop);
                    TrainMoveTo<Train> toStop = new TrainMoveTo<Train>(model, "to stop " + name);
                    // The stop 10 m before the loop's far end, before its exit signal.
                    double stopOffset = dir == east ? stop.length() - 10 : 10;
                    if (given) {
                        toStop.route(route.subList(0, upTo + 1)).target(stop, stopOffset);
                    } else {
                        toStop.target(stop, stopOffset);
                    }
                    List<RailwayTrack> onward = route.subList(upTo, route.size());
                    // Dispatching is told where the train goes on after its stop (as a timetable would).
                    toStop.onEnter(t -> model.dispatcher().setOnwardRoute(t, net.route(onward)));
                    last = last.connect(toStop).connect(new TrainDelay<Train>(model, "dwell " + name, dwell));
                    route = onward;
                }
                TrainMoveTo<Train> move = new TrainMoveTo<Train>(model, "to " + name).finish(TrainMoveTo.Finish.DO_NOT_STOP);
                if (given) {
                    move.route(route);
                } else {
                    move.target(route.get(route.size() - 1));
                }
                last.connect(move).connect(dispose);
                out.trains++;
            }
        }
        sim.scheduleCyclic(0.0, 1.0, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        double end = 8 * 3600;
        try {
            // Event by event: after each, no two trains on the same stretch of track, none beyond its authority.
            while (out.deadlock == null && out.left < out.trains) {
                double t = sim.nextEventTime();
                if (!(t <= end)) {
                    break;
                }
                sim.runUntil(t);
                checkSafety(model, seed);
                out.checks++;
            }
        } catch (CollisionException e) {
            fail("seed " + seed + ": " + e.getMessage());
        }
        return out;
    }

    /** No two trains cover the same stretch of a track, and none has its head beyond its movement authority. */
    private static void checkSafety(RailModel model, long seed) {
        List<Train> trains = model.trains();
        Map<RailwayTrack, List<double[]>> covered = new IdentityHashMap<>();
        Map<RailwayTrack, List<Train>> by = new IdentityHashMap<>();
        for (Train t : trains) {
            TrackRoute r = t.getRoute();
            double head = t.getRouteDistance();
            if (head > t.getAuthorityDistanceM() + 1e-6) {
                fail(String.format(Locale.ROOT, "seed %d at %.6f s: %s has its head at %.6f m, beyond its authority"
                        + " %.6f m", seed, model.time(), t, head, t.getAuthorityDistanceM()));
            }
            double rear = Math.max(0.0, head - t.getLengthM());
            for (int i = r.legIndexAt(rear); i <= r.legIndexAt(head); i++) {
                TrackRoute.Leg leg = r.leg(i);
                double a = Math.max(rear, leg.startM());
                double b = Math.min(head, leg.endM());
                if (b - a <= 0.0) {
                    continue;
                }
                double lo = Math.min(leg.offsetAt(a), leg.offsetAt(b));
                double hi = Math.max(leg.offsetAt(a), leg.offsetAt(b));
                List<double[]> on = covered.computeIfAbsent(leg.track(), k -> new ArrayList<>());
                List<Train> who = by.computeIfAbsent(leg.track(), k -> new ArrayList<>());
                for (int k = 0; k < on.size(); k++) {
                    if (who.get(k) != t && Math.min(hi, on.get(k)[1]) - Math.max(lo, on.get(k)[0]) > 1e-6) {
                        fail(String.format(Locale.ROOT, "seed %d at %.6f s: %s and %s both on %s (%.3f-%.3f and"
                                + " %.3f-%.3f m)", seed, model.time(), t, who.get(k), leg.track(), lo, hi,
                                on.get(k)[0], on.get(k)[1]));
                    }
                }
                on.add(new double[] {lo, hi});
                who.add(t);
            }
        }
    }

    /** Where each train on the network stands and what it waits for. */
    static String describe(RailModel model) {
        List<String> out = new ArrayList<>();
        for (Train t : model.trains()) {
            out.add(String.format(Locale.ROOT, "%s at %s %.1f m, %.2f m/s, waiting %s for %s", t, t.getTrack().id(),
                    t.getOffset(), t.getSpeed(), t.isWaitingForRoute(), model.interlocking().refusalOf(t)));
        }
        return String.join("; ", out);
    }

    /** Every train of a reported cycle stands, waits, and is blocked by the next one. */
    private static void checkCycle(RailModel model, Deadlock d) {
        List<DispatchedTrain> c = d.trains();
        assertTrue(c.size() >= 2, "a cycle of two or more: " + d);
        for (int i = 0; i < c.size(); i++) {
            DispatchedTrain t = c.get(i);
            assertEquals(0.0, t.getSpeedMps(), "stands: " + t + " in " + d);
            assertTrue(t.isWaitingForRoute(), "waits: " + t + " in " + d);
            Set<DispatchedTrain> blockers = Collections.newSetFromMap(new IdentityHashMap<>());
            model.interlocking().blockersOf(t, blockers);
            assertTrue(blockers.contains(c.get((i + 1) % c.size())), t + " waits for the next of " + d);
        }
    }

    /** This suite's name in the seeds file of the kept regression cases. */
    static final String SUITE = "dispatch.RandomTrafficTest";

    /**
     * Runs a kept regression case of this suite ({@link RegressionSeeds}) twice under each of the rules, first come
     * first served and the interlocking's reservation alone: every train leaves unless a deadlock (a checked cycle)
     * is reported, nothing overlaps, and both runs are the same. A case whose "found" begins with "extended" is a
     * seed of the extended generator.
     *
     * @param kept the case, whose suite must be this one
     */
    static void assertKept(RegressionSeeds.Seed kept) {
        assertEquals(SUITE, kept.suite, kept.toString());
        boolean extended = kept.found.startsWith("extended");
        for (DispatchingRules rules : new DispatchingRules[] {DispatchingRules.firstComeFirstServed(),
            DispatchingRules.reservationOnly()}) {
            Outcome o = run(kept.seed, extended, rules);
            if (o.deadlock == null) {
                assertEquals(o.trains, o.left, kept + " (" + rules.name() + ")");
            }
            assertEquals(o.fingerprint(), run(kept.seed, extended, rules).fingerprint(),
                    kept + " (" + rules.name() + ") runs the same twice");
        }
    }

    /**
     * Extended seed 2515 (found by the 10,000-network run): eastbound E0, its route given through S0 a and S1 a,
     * westbound W1 finding its own. W1 was given S1 a, the track E0 must take, though S1 b was free, and the two
     * stood head to head between S0 a and S1 a: a reported deadlock. A train choosing a place's track now leaves the
     * one a train coming the other way must take, where another will do.
     */
    @Test
    void aTrainChoosingATrackLeavesTheOneATrainComingTheOtherWayMustTake() {
        Outcome o = run(2515, true, DispatchingRules.firstComeFirstServed());
        assertNull(o.deadlock, String.valueOf(o.deadlock));
        assertEquals(o.trains, o.left);
    }

    /**
     * Extended seed 4627: E0 stood behind E1 at S0 a and had locked the line to S1 a, its stop, where there was room
     * for one of them only; E1, ahead, was then refused that line for want of room behind E0, and E0 waited for E1:
     * a reported deadlock. A train no longer locks a line ahead of a train standing in front of it that has not got
     * the line itself.
     */
    @Test
    void aTrainLocksNoLineAheadOfTheTrainInFrontOfItThatHasNotGotIt() {
        Outcome o = run(4627, true, DispatchingRules.firstComeFirstServed());
        assertNull(o.deadlock, String.valueOf(o.deadlock));
        assertEquals(o.trains, o.left);
    }

    /**
     * Extended seed 157, supervised at events (found by the 10,000-network run at events): westbound W0 was refused
     * line 0, kept for E1, which came first; E1 was refused it too, for W0 held its way on beyond: a reported
     * deadlock at 1,939.5 s. The line is no longer kept for a train that is itself waiting for the one asking.
     */
    @Test
    void aLineIsNotKeptForATrainThatWaitsForTheTrainAskingForIt() {
        Outcome o = run(157, true, DispatchingRules.firstComeFirstServed(), true);
        assertNull(o.deadlock, String.valueOf(o.deadlock));
        assertEquals(o.trains, o.left);
    }

    @Test
    void randomTrafficNeverOverlapsReportsEveryDeadlockAndLetsEveryOtherTrainLeave() {
        int runs = Integer.getInteger("traindyn.randomTraffic", 200);
        DispatchingRules rules = DispatchingRules.named(System.getProperty("traindyn.randomTrafficRules",
                "first-come-first-served"));
        for (boolean extended : new boolean[] {false, true}) {
            Map<End, Integer> ends = new TreeMap<>();
            int trains = 0;
            long checks = 0;
            List<String> stuck = new ArrayList<>();
            for (long seed = 1; seed <= runs; seed++) {
                Outcome o = run(seed, extended, rules);
                trains += o.trains;
                checks += o.checks;
                ends.merge(o.end(), 1, Integer::sum);
                if (o.end() == End.STUCK && stuck.size() < 5) {
                    stuck.add("seed " + seed + ": on the network " + describe(o.model));
                }
                if (seed % 10 == 1) {
                    assertEquals(o.fingerprint(), run(seed, extended, rules).fingerprint(),
                            "seed " + seed + " runs the same twice");
                }
            }
            System.out.printf(Locale.ROOT, "random traffic%s (%s): %d networks, %d trains; every train left in %d,"
                            + " deadlock reported (each a checked cycle) in %d, trains left standing unreported in %d;"
                            + " no overlap and no train beyond its authority at %d events%n",
                    extended ? ", extended generator" : "", rules.name(), runs, trains,
                    ends.getOrDefault(End.ALL_LEFT, 0), ends.getOrDefault(End.DEADLOCK, 0),
                    ends.getOrDefault(End.STUCK, 0), checks);
            assertTrue(stuck.isEmpty(), "every wait that cannot end is reported: " + stuck);
            if (rules.dispatches() && !extended) {
                assertEquals(0, ends.getOrDefault(End.DEADLOCK, 0), "the first generator's lines run free");
            }
            assertTrue(ends.getOrDefault(End.ALL_LEFT, 0) > runs / 2, "most runs end with every train gone");
        }
    }
}
