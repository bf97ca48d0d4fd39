package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackRoute;
import org.traindyn.testing.StandInTrain;
import org.traindyn.testing.TestStation;

class NetworkOccupancyTest {

    private final TestStation st = new TestStation();
    private final NetworkOccupancy occ = new NetworkOccupancy(st.network);
    private final TrackRoute main = st.network.route(st.l1, st.p1, st.l2);

    private final StandInTrain a = new StandInTrain("A");
    private final StandInTrain b = new StandInTrain("B");

    @Test
    void aTrainCoversTheTracksFromHeadToTail() {
        occ.occupy(a, main, 1500, 300); // tail at P1 200 m, head at L2 100 m
        assertEquals(List.of(a), occ.occupantsOn(st.p1));
        assertEquals(List.of(a), occ.occupantsOn(st.l2));
        assertEquals(List.of(), occ.occupantsOn(st.l1));
        assertFalse(occ.isFree(st.p1, 250, 260, null));
        assertTrue(occ.isFree(st.p1, 0, 200, null), "touching the tail is free");
        assertTrue(occ.isFree(st.p1, 250, 260, a), "a train does not block itself");
        assertFalse(occ.isFree(st.l2, 0, 100, null));
        assertTrue(occ.isFree(st.l2, 100, 1000, null));
        assertTrue(occ.isOccupying(a));
        assertSame(main, occ.routeOf(a));
        assertEquals(1500.0, occ.headDistanceOf(a));
        assertEquals(1, occ.size());
    }

    @Test
    void freeDistanceAheadIsTheGapToTheNextTrain() {
        occ.occupy(a, main, 1500, 300);
        occ.occupy(b, main, 900, 200);
        assertEquals(300.0, occ.freeDistanceAhead(b, 10_000), POSITION_ROUNDING_M);
        assertEquals(300.0, occ.freeDistanceAhead(b, 300), POSITION_ROUNDING_M);
        assertEquals(Double.POSITIVE_INFINITY, occ.freeDistanceAhead(b, 299));
        assertEquals(Double.POSITIVE_INFINITY, occ.freeDistanceAhead(a, 10_000), "nobody ahead of A");
        // a train not on the network yet, entering at the start of L1, sees B's tail at 700 m
        assertEquals(700.0, occ.freeDistanceAhead(main, 0, 5000, null), POSITION_ROUNDING_M);
        // from inside B the gap is 0
        assertEquals(0.0, occ.freeDistanceAhead(main, 800, 5000, null), POSITION_ROUNDING_M);
    }

    @Test
    void freeDistanceFollowsTheRouteNotTheGeometry() {
        occ.occupy(a, main, 1500, 300); // on P1 and L2
        TrackRoute viaP2 = st.network.route(st.l1, st.p2, st.l2);
        // on P2 the next occupied point is A's part on L2, not A's part on the parallel P1
        double head = 1000 + 50;
        assertEquals(st.p2.length() - 50, occ.freeDistanceAhead(viaP2, head, 5000, null), POSITION_ROUNDING_M);
        // a train facing the other way on L2 sees A's head
        TrackRoute westward = st.network.route(st.l2, st.p3, st.l1);
        assertEquals(400.0, occ.freeDistanceAhead(westward, 500, 5000, null), POSITION_ROUNDING_M);
    }

    @Test
    void anOverlapIsACollisionNamingBothTrainsAndTheTrack() {
        occ.occupy(a, main, 1500, 300); // P1 200 … 400
        CollisionException e = assertThrows(CollisionException.class, () -> occ.occupy(b, main, 1250, 200));
        assertTrue(e.getMessage().contains("train B") && e.getMessage().contains("train A")
                && e.getMessage().contains("'P1'"), e.getMessage());
        Collision c = e.collision();
        assertSame(b, c.first());
        assertSame(a, c.second());
        assertEquals(200.0, c.fromOffsetM(), POSITION_ROUNDING_M);
        assertEquals(250.0, c.toOffsetM(), POSITION_ROUNDING_M);
        assertEquals(1, occ.collisions().size(), "the position is recorded, so the overlap stays visible");
    }

    @Test
    void buffersTouchingIsNotACollision() {
        occ.occupy(a, main, 1500, 300);
        occ.occupy(b, main, 1200, 200);
        assertEquals(0.0, occ.freeDistanceAhead(b, 100), EXACT);
        assertTrue(occ.collisions().isEmpty());
    }

    @Test
    void aCollisionHandlerCanRecordInsteadOfThrowing() {
        List<Collision> seen = new ArrayList<>();
        occ.onCollision(seen::add);
        occ.occupy(a, main, 1500, 300);
        occ.occupy(b, main, 1450, 100); // inside A, on P1 and L2
        assertEquals(2, seen.size());
        assertEquals(2, occ.collisions().size());
        occ.occupy(b, main, 900, 100); // moved away
        assertTrue(occ.collisions().isEmpty());
        // trains on parallel platforms do not collide
        occ.occupy(b, st.network.route(st.l1, st.p2), 1300, 100);
        assertTrue(occ.collisions().isEmpty());
        assertEquals(2, seen.size());
    }

    @Test
    void movingReusesTheRecordAndReleaseFreesTheTrack() {
        for (double head = 300; head <= 2400; head += 7.3) {
            occ.occupy(a, main, head, 250);
        }
        assertEquals(1, occ.size());
        assertEquals(List.of(a), occ.occupantsOn(st.l2));
        assertEquals(List.of(), occ.occupantsOn(st.p1));
        occ.release(a);
        assertFalse(occ.isOccupying(a));
        assertTrue(occ.isFree(st.l2, 0, 1000, null));
        assertEquals(Double.POSITIVE_INFINITY, occ.freeDistanceAhead(main, 0, 1e9, null));
    }

    @Test
    void badOccupancyIsRefusedNamingWhatIsWrong() {
        TrackRoute platform = st.network.route(st.p1);
        IllegalArgumentException tooLong = assertThrows(IllegalArgumentException.class,
                () -> occ.occupy(a, platform, 400, 450));
        assertTrue(tooLong.getMessage().contains("train A") && tooLong.getMessage().contains("450.0 m")
                && tooLong.getMessage().contains("does not fit") && tooLong.getMessage().contains("P1"),
                tooLong.getMessage());
        assertFalse(occ.isOccupying(a), "a refused occupy records nothing");
        assertThrows(IllegalArgumentException.class, () -> occ.occupy(a, platform, 401, 100));
        assertThrows(IllegalArgumentException.class, () -> occ.occupy(a, platform, 300, 0));
        assertThrows(IllegalArgumentException.class, () -> occ.occupy(a, platform, Double.NaN, 10));
        IllegalArgumentException unknown = assertThrows(IllegalArgumentException.class, () -> occ.release(b));
        assertTrue(unknown.getMessage().contains("train B") && unknown.getMessage().contains("release"),
                unknown.getMessage());
        assertThrows(IllegalArgumentException.class, () -> occ.freeDistanceAhead(b, 100));
        assertThrows(IllegalArgumentException.class, () -> occ.freeDistanceAhead(main, 100, -1, null));
        assertThrows(IllegalArgumentException.class, () -> occ.freeDistanceAhead(main, 3000, 1, null));

        RailwayNetwork other = new RailwayNetwork();
        other.addTrack(new RailwayTrack("Z", ShapePolyLine.of(0, 0, 100, 0)));
        TrackRoute foreign = other.route(other.track("Z"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> occ.occupy(a, foreign, 50, 10))
                .getMessage().contains("not in the network"));
    }
}
