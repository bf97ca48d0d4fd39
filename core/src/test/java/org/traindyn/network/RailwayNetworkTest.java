package org.traindyn.network;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.testing.TestStation;

class RailwayNetworkTest {

    private final TestStation st = new TestStation();

    @Test
    void shortestRouteThroughTheStationTakesTheStraightPlatform() {
        TrackRoute r = st.network.findRoute(TrackPosition.of(st.l1, 100, Direction.FORWARD), st.l2);
        assertEquals(List.of(st.l1, st.p1, st.l2), r.tracks());
        assertEquals(2400.0, r.length(), POSITION_ROUNDING_M);
        assertEquals(100.0, r.startDistanceM(), POSITION_ROUNDING_M);
        assertEquals(2400.0, r.endDistanceM(), POSITION_ROUNDING_M, "without an offset the route ends at the far end");
        for (TrackRoute.Leg l : r.legs()) {
            assertEquals(Direction.FORWARD, l.direction());
        }
    }

    @Test
    void routeToAnOffsetOnAPlatformDrawnBackwards() {
        TrackRoute r = st.network.findRoute(TrackPosition.of(st.l1, 100, Direction.FORWARD), st.p3, 150);
        assertEquals(List.of(st.l1, st.p3), r.tracks());
        assertEquals(Direction.BACKWARD, r.leg(1).direction());
        double p3 = st.p3.length();
        assertEquals(1000 + (p3 - 150), r.endDistanceM(), POSITION_ROUNDING_M);
        TrackPosition end = r.positionAt(r.endDistanceM());
        assertSame(st.p3, end.track());
        assertEquals(150.0, end.offsetM(), POSITION_ROUNDING_M);
        assertEquals(Direction.BACKWARD, end.direction());
    }

    @Test
    void routeFromTheOtherSideRunsBackwards() {
        TrackRoute r = st.network.findRoute(TrackPosition.of(st.l2, 500, Direction.BACKWARD), st.l1, 200);
        assertEquals(List.of(st.l2, st.p1, st.l1), r.tracks());
        assertEquals(500.0, r.startDistanceM(), POSITION_ROUNDING_M);
        assertEquals(1000 + 400 + 800, r.endDistanceM(), POSITION_ROUNDING_M);
        assertEquals(Direction.BACKWARD, r.leg(2).direction());
    }

    /**
     * Trains of a line find the same legs again and again (10,000 trains on ten lines of 50 km tracks: the legs were
     * 2 kB of the 4.9 kB each train kept, ScalingBenchmark): routes over the same tracks in the same directions share
     * one copy of their legs, each with its own marks; a route over other tracks has its own.
     */
    @Test
    void routesOverTheSameTracksShareTheirLegsEachWithItsOwnMarks() {
        TrackRoute a = st.network.findRoute(TrackPosition.of(st.l1, 100, Direction.FORWARD), st.l2);
        TrackRoute b = st.network.findRoute(TrackPosition.of(st.l1, 300, Direction.FORWARD), st.l2);
        assertSame(a.legs(), b.legs());
        assertEquals(100.0, a.startDistanceM(), EXACT);
        assertEquals(300.0, b.startDistanceM(), EXACT);
        TrackRoute moved = b.withMarks(50.0, 2000.0);
        assertSame(b.legs(), moved.legs());
        assertEquals(50.0, moved.startDistanceM(), EXACT);
        assertEquals(2000.0, moved.endDistanceM(), EXACT);
        assertEquals(a.legIndexAt(1500.0), moved.legIndexAt(1500.0));
        TrackRoute joined = st.network.concat(a.subRoute(0, 1), st.network.findRoute(
                TrackPosition.of(st.l1, 900, Direction.FORWARD), st.l2));
        assertSame(a.legs(), joined.legs());
        TrackRoute other = st.network.findRoute(TrackPosition.of(st.l1, 100, Direction.FORWARD), st.p3, 150);
        assertFalse(other.legs() == a.legs());
        assertEquals(List.of(st.l1, st.p3), other.tracks());
    }

    @Test
    void onTheSameTrackAheadTheRouteIsOneLeg() {
        TrackRoute r = st.network.findRoute(TrackPosition.of(st.l1, 100, Direction.FORWARD), st.l1, 700);
        assertEquals(List.of(st.l1), r.tracks());
        assertEquals(100.0, r.startDistanceM(), POSITION_ROUNDING_M);
        assertEquals(700.0, r.endDistanceM(), POSITION_ROUNDING_M);
    }

    @Test
    void trainsDoNotReverseSoThereIsNoRouteBehind() {
        NoRouteException e = assertThrows(NoRouteException.class,
                () -> st.network.findRoute(TrackPosition.of(st.l2, 500, Direction.FORWARD), st.l1));
        assertTrue(e.getMessage().contains("'L2'") && e.getMessage().contains("'L1'"), e.getMessage());
    }

    @Test
    void noRouteTurnsBackThroughTwoPlatforms() {
        // With all-to-all switches L1 → P1 → P2 backward → L1 backward was a route; a turnout has no such leg.
        NoRouteException e = assertThrows(NoRouteException.class,
                () -> st.network.findRoute(TrackPosition.of(st.l1, 500, Direction.FORWARD), st.l1, 100));
        assertTrue(e.getMessage().contains("'L1'"), e.getMessage());
    }

    @Test
    void aLoopLetsATrainReachAPointBehindIt() {
        RailwayNetwork n = new RailwayNetwork();
        RailwayTrack a = n.addTrack("A", ShapePolyLine.of(0, 0, 100, 0));
        RailwayTrack b = n.addTrack("B", ShapePolyLine.of(100, 0, 100, 50, 0, 50, 0, 0));
        n.addSwitch("S1", a.end(), b.start());
        n.addSwitch("S2", b.end(), a.start());
        TrackRoute r = n.findRoute(TrackPosition.of(a, 80, Direction.FORWARD), a, 20);
        assertEquals(List.of(a, b, a), r.tracks());
        assertEquals(80.0, r.startDistanceM(), POSITION_ROUNDING_M);
        assertEquals(100 + 200 + 20, r.endDistanceM(), POSITION_ROUNDING_M);
        assertEquals(80.0, r.distanceOf(a, 80), POSITION_ROUNDING_M, "first occurrence");
    }

    @Test
    void routeDistanceAndTrackOffsetMapBothWays() {
        TrackRoute r = st.network.route(st.l1, st.p3, st.l2);
        assertEquals(List.of(Direction.FORWARD, Direction.BACKWARD, Direction.FORWARD),
                List.of(r.leg(0).direction(), r.leg(1).direction(), r.leg(2).direction()));
        double p3 = st.p3.length();
        assertEquals(1000 + p3 + 1000, r.length(), POSITION_ROUNDING_M);
        for (double d = 0; d <= r.length(); d += 37.5) {
            TrackPosition p = r.positionAt(d);
            assertEquals(d, r.distanceOf(p.track(), p.offsetM()), POSITION_ROUNDING_M, "at " + d);
            assertSame(p.track(), r.trackAt(d));
            assertEquals(p.offsetM(), r.offsetAt(d), EXACT);
        }
        assertSame(st.p3, r.trackAt(1000), "a boundary belongs to the later leg");
        assertEquals(p3, r.offsetAt(1000), POSITION_ROUNDING_M);
        assertSame(st.l2, r.trackAt(r.length()));
        assertThrows(IllegalArgumentException.class, () -> r.positionAt(-1));
        assertThrows(IllegalArgumentException.class, () -> r.positionAt(r.length() + 1));
        IllegalArgumentException notOn = assertThrows(IllegalArgumentException.class, () -> r.distanceOf(st.p1, 0));
        assertTrue(notOn.getMessage().contains("'P1'"), notOn.getMessage());
        // The legs on each track, which the release of reservations behind a train looks at.
        assertArrayEquals(new int[] {0}, r.legsOn(st.l1));
        assertArrayEquals(new int[] {1}, r.legsOn(st.p3));
        assertArrayEquals(new int[] {2}, r.legsOn(st.l2));
        assertArrayEquals(new int[0], r.legsOn(st.p1), "a track the route does not run on");
    }

    @Test
    void explicitRoutesAreValidated() {
        TrackRoute back = st.network.route(st.l2, st.p2, st.l1);
        assertEquals(Direction.BACKWARD, back.leg(0).direction());
        assertEquals(Direction.BACKWARD, back.leg(2).direction());

        NoRouteException notJoined = assertThrows(NoRouteException.class, () -> st.network.route(st.l1, st.l2));
        assertTrue(notJoined.getMessage().contains("'L1' and track 'L2' are not joined"), notJoined.getMessage());

        NoRouteException behind = assertThrows(NoRouteException.class,
                () -> st.network.route(Direction.FORWARD, List.of(st.p1, st.l1)));
        assertTrue(behind.getMessage().contains("behind the direction of travel"), behind.getMessage());

        NoRouteException later = assertThrows(NoRouteException.class,
                () -> st.network.route(st.l1, st.p1, st.l1));
        assertTrue(later.getMessage().contains("'P1' and track 'L1'"), later.getMessage());

        assertThrows(IllegalArgumentException.class, () -> st.network.route(List.of()));
        RailwayTrack stranger = new RailwayTrack("X", ShapePolyLine.of(0, 0, 1, 0));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> st.network.route(st.l1, stranger))
                .getMessage().contains("'X' is not in the network"));
        assertEquals(Direction.BACKWARD,
                st.network.route(Direction.BACKWARD, List.of(st.p1)).firstLeg().direction());
    }

    @Test
    void aTurnoutJoinsItsToeToEachBranchAndNeverTwoBranches() {
        // P1's END and P2's END are both branches of S2: no train runs P1 forward, then P2 backward.
        assertThrows(NoRouteException.class, () -> st.network.route(st.l1, st.p1, st.p2));
        assertTrue(st.s1.connects(st.l1.end(), st.p3.end()));
        assertTrue(st.s1.connects(st.p3.end(), st.l1.end()));
        assertFalse(st.s1.connects(st.p1.start(), st.p3.end()), "branch to branch");
        assertFalse(st.s1.connects(st.p1.start(), st.p1.start()));
        assertFalse(st.s1.connects(st.p1.start(), st.l2.start()));
        assertEquals(List.of(st.p1.start(), st.p2.start(), st.p3.end()), st.s1.connectedTo(st.l1.end()));
        assertEquals(List.of(st.l1.end()), st.s1.connectedTo(st.p2.start()));
        assertEquals(RailwaySwitch.Kind.TURNOUT, st.s1.kind());
        assertTrue(st.s2.joins(st.l2));
        assertSame(st.s1, st.network.switchAt(st.p3.end()).orElseThrow());
        assertTrue(st.network.switchAt(st.l1.start()).isEmpty());
        // From a platform the way on leads through the far turnout to L2, never into another platform.
        assertEquals(List.of(st.p1, st.l2), st.network.findRoute(TrackPosition.of(st.p1, 100, Direction.FORWARD),
                st.l2).tracks());
        assertThrows(NoRouteException.class, () -> st.network.findRoute(TrackPosition.of(st.p1, 100, Direction.FORWARD),
                st.p2));
        assertThrows(NoRouteException.class, () -> st.network.findRoute(TrackPosition.of(st.p1, 100, Direction.BACKWARD),
                st.p2));
    }

    @Test
    void crossingsAndSlipsHaveTheLegsOfTheirKind() {
        RailwayNetwork net = new RailwayNetwork();
        RailwayTrack a1 = net.addTrack("a1", ShapePolyLine.of(-100, 0, 0, 0));
        RailwayTrack b1 = net.addTrack("b1", ShapePolyLine.of(0, 0, 100, 0));
        RailwayTrack a2 = net.addTrack("a2", ShapePolyLine.of(-100, -10, 0, 0));
        RailwayTrack b2 = net.addTrack("b2", ShapePolyLine.of(0, 0, 100, 10));
        RailwaySwitch x = RailwaySwitch.crossing("x", a1.end(), b1.start(), a2.end(), b2.start());
        RailwaySwitch single = RailwaySwitch.singleSlip("s", a1.end(), b1.start(), a2.end(), b2.start());
        RailwaySwitch dbl = RailwaySwitch.doubleSlip("d", a1.end(), b1.start(), a2.end(), b2.start());
        for (RailwaySwitch sw : List.of(x, single, dbl)) {
            assertTrue(sw.connects(a1.end(), b1.start()), sw + ": a1-b1");
            assertTrue(sw.connects(a2.end(), b2.start()), sw + ": a2-b2");
            assertFalse(sw.connects(a1.end(), a2.end()), sw + ": never back to the same side");
            assertFalse(sw.connects(b1.start(), b2.start()), sw + ": never back to the same side");
        }
        assertFalse(x.connects(a1.end(), b2.start()));
        assertTrue(single.connects(a1.end(), b2.start()));
        assertFalse(single.connects(a2.end(), b1.start()));
        assertTrue(dbl.connects(a1.end(), b2.start()));
        assertTrue(dbl.connects(a2.end(), b1.start()));
        net.addSwitch(single);
        assertEquals(List.of(a1, b2), net.findRoute(TrackPosition.of(a1, 50, Direction.FORWARD), b2).tracks());
        assertThrows(NoRouteException.class, () -> net.findRoute(TrackPosition.of(a2, 50, Direction.FORWARD), b1));
        IllegalArgumentException many = assertThrows(IllegalArgumentException.class,
                () -> new RailwaySwitch("m", a1.start(), b1.end(), a2.start()));
        assertTrue(many.getMessage().contains("turnout"), many.getMessage());
    }

    @Test
    void concatJoinsRoutesSharingALegOrASwitch() {
        TrackRoute first = st.network.findRoute(TrackPosition.of(st.l1, 100, Direction.FORWARD), st.p2, 200);
        TrackRoute second = st.network.findRoute(first.positionAt(first.endDistanceM()), st.l2, 300);
        TrackRoute joined = st.network.concat(first, second);
        assertEquals(List.of(st.l1, st.p2, st.l2), joined.tracks());
        assertEquals(100.0, joined.startDistanceM(), POSITION_ROUNDING_M);
        assertEquals(1000 + st.p2.length() + 300, joined.endDistanceM(), POSITION_ROUNDING_M);

        TrackRoute tail = joined.subRoute(1, 3);
        assertEquals(List.of(st.p2, st.l2), tail.tracks());
        assertEquals(0.0, tail.startDistanceM(), POSITION_ROUNDING_M);
        assertEquals(st.p2.length() + 300, tail.endDistanceM(), POSITION_ROUNDING_M);
        TrackRoute marked = joined.withMarks(50, 60);
        assertEquals(50.0, marked.startDistanceM());
        assertEquals(60.0, marked.endDistanceM());
        assertThrows(IllegalArgumentException.class, () -> joined.withMarks(60, 50));
        assertThrows(IllegalArgumentException.class, () -> joined.withMarks(0, joined.length() + 1));
        TrackRoute viaSwitch = st.network.concat(st.network.route(st.l1), st.network.route(st.p1));
        assertEquals(List.of(st.l1, st.p1), viaSwitch.tracks());
        assertThrows(NoRouteException.class, () -> st.network.concat(st.network.route(st.l1), st.network.route(st.l2)));
    }

    @Test
    void badTracksAndSwitchesAreRefusedNamingWhatIsWrong() {
        IllegalArgumentException noGeometry = assertThrows(IllegalArgumentException.class,
                () -> new RailwayTrack("T9", null));
        assertTrue(noGeometry.getMessage().contains("'T9' has no geometry"), noGeometry.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new RailwayTrack(" ", ShapePolyLine.of(0, 0, 1, 0)));

        IllegalArgumentException lonely = assertThrows(IllegalArgumentException.class,
                () -> new RailwaySwitch("S9", st.l1.start()));
        assertTrue(lonely.getMessage().contains("'S9'") && lonely.getMessage().contains("at least two"),
                lonely.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new RailwaySwitch("S9"));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> new RailwaySwitch("S9", st.l1.start(), st.l1.start())).getMessage().contains("twice"));

        IllegalArgumentException taken = assertThrows(IllegalArgumentException.class,
                () -> st.network.addSwitch("S9", st.l1.end(), st.l2.end()));
        assertTrue(taken.getMessage().contains("L1 END") && taken.getMessage().contains("'S1'"), taken.getMessage());
        RailwayTrack stranger = new RailwayTrack("X", ShapePolyLine.of(0, 0, 1, 0));
        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> st.network.addSwitch("S9", st.l1.start(), stranger.start())).getMessage()
                .contains("'X', which is not in the network"));
        assertTrue(st.network.switchAt(st.l1.start()).isEmpty(), "a refused switch leaves nothing behind");

        assertTrue(assertThrows(IllegalArgumentException.class,
                () -> st.network.addTrack("L1", ShapePolyLine.of(0, 0, 1, 0))).getMessage().contains("'L1'"));
        assertThrows(IllegalArgumentException.class, () -> st.network.addTrack(st.p1));
        assertThrows(IllegalArgumentException.class, () -> st.network.addSwitch("S1", st.l1.start(), st.l2.end()));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> st.network.track("Q"))
                .getMessage().contains("'Q'"));
        assertSame(st.p2, st.network.track("P2"));
        assertSame(st.s2, st.network.railwaySwitch("S2"));
        assertThrows(IllegalArgumentException.class, () -> TrackPosition.of(st.p1, 401, Direction.FORWARD));
        assertThrows(IllegalArgumentException.class,
                () -> st.network.findRoute(TrackPosition.of(st.l1, 0, Direction.FORWARD), st.p1, 401));
    }

    /**
     * A search keeps its arrays for the next one (so that it costs what it explores, not the network's size): every
     * route found after many others on one network is the route a fresh network finds, and so is every route found
     * by four threads searching the same network at once.
     */
    @Test
    void aRouteSearchAfterOthersOrBesideOthersFindsWhatAFreshSearchFinds() throws Exception {
        List<String> fresh = new java.util.ArrayList<>();
        int cases = routeCases(new TestStation()).size();
        for (int i = 0; i < cases; i++) {
            fresh.add(routeCases(new TestStation()).get(i).get());
        }
        List<java.util.function.Supplier<String>> oneNetwork = routeCases(st);
        for (int round = 0; round < 3; round++) {
            for (int i = 0; i < cases; i++) {
                assertEquals(fresh.get(i), oneNetwork.get(i).get(), "case " + i + ", round " + round);
            }
        }
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(4);
        try {
            List<java.util.concurrent.Future<Integer>> done = new java.util.ArrayList<>();
            for (int thread = 0; thread < 4; thread++) {
                done.add(pool.submit(() -> {
                    for (int round = 0; round < 200; round++) {
                        for (int i = 0; i < cases; i++) {
                            assertEquals(fresh.get(i), oneNetwork.get(i).get(), "case " + i);
                        }
                    }
                    return 200 * cases;
                }));
            }
            for (java.util.concurrent.Future<Integer> f : done) {
                assertEquals(200 * cases, f.get());
            }
        } finally {
            pool.shutdownNow();
        }
    }

    /** Every way out of the station's tracks to every track, with and without an offset, described in words. */
    private static List<java.util.function.Supplier<String>> routeCases(TestStation s) {
        List<java.util.function.Supplier<String>> out = new java.util.ArrayList<>();
        List<RailwayTrack> all = List.of(s.l1, s.p1, s.p2, s.p3, s.l2);
        for (RailwayTrack from : all) {
            for (Direction dir : Direction.values()) {
                for (RailwayTrack to : all) {
                    for (double offset : new double[] {Double.NaN, 20.0}) {
                        out.add(() -> {
                            try {
                                TrackRoute r = s.network.findRoute(TrackPosition.of(from, 10.0, dir), to, offset);
                                StringBuilder b = new StringBuilder();
                                for (TrackRoute.Leg l : r.legs()) {
                                    b.append(l.track().id()).append(l.direction()).append(' ');
                                }
                                return b.append(r.startDistanceM()).append(' ').append(r.endDistanceM()).toString();
                            } catch (NoRouteException none) {
                                return "none";
                            }
                        });
                    }
                }
            }
        }
        return out;
    }
}
