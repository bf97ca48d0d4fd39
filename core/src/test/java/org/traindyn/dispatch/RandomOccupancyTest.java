package org.traindyn.dispatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackEndpoint;
import org.traindyn.network.TrackRoute;
import org.traindyn.testing.StandInTrain;

/**
 * Random chains of tracks (each drawn one way or the other) with random occupants: freeDistanceAhead
 * and collisions() must agree with a brute force that works in chain coordinates (metres along the
 * whole chain) and knows nothing of tracks and pieces.
 */
class RandomOccupancyTest {

    /** A chain: track i spans chain coordinates [at[i], at[i+1]]. */
    private static final class Chain {
        final RailwayNetwork network = new RailwayNetwork();
        final List<RailwayTrack> tracks = new ArrayList<>();
        final List<Boolean> flipped = new ArrayList<>();
        final double[] at;

        Chain(Random rnd, int n) {
            at = new double[n + 1];
            for (int i = 0; i < n; i++) {
                at[i + 1] = at[i] + 20 + rnd.nextDouble() * 480;
                boolean flip = rnd.nextBoolean();
                double mid = (at[i] + at[i + 1]) / 2;
                ShapePolyLine shape = ShapePolyLine.of(at[i], 0, mid, 0, at[i + 1], 0);
                tracks.add(network.addTrack("T" + i, flip ? shape.reversed() : shape));
                flipped.add(flip);
            }
            for (int i = 0; i + 1 < n; i++) {
                TrackEndpoint east = flipped.get(i) ? tracks.get(i).start() : tracks.get(i).end();
                TrackEndpoint west = flipped.get(i + 1) ? tracks.get(i + 1).end() : tracks.get(i + 1).start();
                network.addSwitch(new RailwaySwitch("S" + i, rnd.nextBoolean() ? List.of(east, west) : List.of(west, east)));
            }
        }

        /** A route over tracks from..to (inclusive, either order: to < from runs westward). */
        TrackRoute route(Random rnd, int from, int to) {
            List<RailwayTrack> list = new ArrayList<>();
            int step = to >= from ? 1 : -1;
            for (int i = from; i != to + step; i += step) {
                list.add(tracks.get(i));
            }
            if (list.size() == 1 || rnd.nextBoolean()) {
                boolean east = step > 0 && (list.size() > 1 || rnd.nextBoolean());
                Direction onFirst = east != flipped.get(from) ? Direction.FORWARD : Direction.BACKWARD;
                return network.route(onFirst, list);
            }
            return network.route(list);
        }

        /** Chain coordinate of a route distance: routes run along the chain one way or the other. */
        double chainAt(TrackRoute r, double d) {
            int first = tracks.indexOf(r.firstLeg().track());
            boolean east = (r.firstLeg().direction() == Direction.FORWARD) != flipped.get(first);
            return east ? at[first] + d : at[first + 1] - d;
        }
    }

    private static final class Occ extends StandInTrain {
        final int id;
        TrackRoute route;
        double head;
        double length;

        Occ(int id) {
            super("occupant " + id);
            this.id = id;
        }

        double lo(Chain c) {
            return Math.min(c.chainAt(route, head - length), c.chainAt(route, head));
        }

        double hi(Chain c) {
            return Math.max(c.chainAt(route, head - length), c.chainAt(route, head));
        }

        @Override
        public String toString() {
            return "occupant " + id;
        }
    }

    private static double bruteFreeDistance(Chain c, List<Occ> all, TrackRoute route, double head, double lookahead,
            Occ ignored) {
        double limit = Math.min(route.length(), head + lookahead);
        double h = c.chainAt(route, head);
        double sign = c.chainAt(route, 1.0) - c.chainAt(route, 0.0); // +1 eastward, −1 westward
        double best = Double.POSITIVE_INFINITY;
        for (Occ o : all) {
            if (o == ignored) {
                continue;
            }
            // the occupant in route distances of the probe
            double x = head + sign * (o.lo(c) - h);
            double y = head + sign * (o.hi(c) - h);
            double lo = Math.min(x, y);
            double hi = Math.max(x, y);
            if (hi > head && lo <= limit) {
                best = Math.min(best, Math.max(lo, head) - head);
            }
        }
        return best;
    }

    @Test
    void freeDistanceAheadAndCollisionsMatchABruteForce() {
        Random rnd = new Random(20261214L);
        int checked = 0;
        int finite = 0;
        int withCollisions = 0;
        for (int trial = 0; trial < 200; trial++) {
            Chain chain = new Chain(rnd, 1 + rnd.nextInt(12));
            NetworkOccupancy occupancy = new NetworkOccupancy(chain.network);
            occupancy.onCollision(col -> { }); // overlaps are allowed here; collisions() is checked below
            int n = chain.tracks.size();
            List<Occ> all = new ArrayList<>();
            int count = 1 + rnd.nextInt(8);
            for (int k = 0; k < count; k++) {
                Occ o = new Occ(k);
                all.add(o);
                for (int move = 0; move < 3; move++) { // moving an occupant must leave no stale pieces
                    o.route = chain.route(rnd, rnd.nextInt(n), rnd.nextInt(n));
                    // strictly shorter than the route: equal ends of two occupants are a tie no brute force can settle
                    o.length = Math.min(o.route.length() * (0.05 + 0.9 * rnd.nextDouble()), 1 + rnd.nextDouble() * 250);
                    o.head = o.length + rnd.nextDouble() * (o.route.length() - o.length);
                    occupancy.occupy(o, o.route, o.head, o.length);
                }
            }
            for (Occ o : all) {
                double look = rnd.nextDouble() * 3000;
                double expected = bruteFreeDistance(chain, all, o.route, o.head, look, o);
                assertEquals(expected, occupancy.freeDistanceAhead(o, look), 1e-6, "trial " + trial + ", " + o);
                finite += expected > 0 && expected < Double.POSITIVE_INFINITY ? 1 : 0;
                checked++;
            }
            for (int probe = 0; probe < 10; probe++) {
                TrackRoute r = chain.route(rnd, rnd.nextInt(n), rnd.nextInt(n));
                double head = rnd.nextDouble() * r.length();
                double look = rnd.nextDouble() * 3000;
                assertEquals(bruteFreeDistance(chain, all, r, head, look, null),
                        occupancy.freeDistanceAhead(r, head, look, null), 1e-6,
                        "trial " + trial + ", probe on " + r + " at " + head);
                checked++;
            }
            Set<String> expected = new HashSet<>();
            for (int i = 0; i < all.size(); i++) {
                for (int j = i + 1; j < all.size(); j++) {
                    Occ p = all.get(i);
                    Occ q = all.get(j);
                    if (Math.min(p.hi(chain), q.hi(chain)) - Math.max(p.lo(chain), q.lo(chain))
                            > NetworkOccupancy.OVERLAP_TOLERANCE_M) {
                        expected.add(p.id + "-" + q.id);
                    }
                }
            }
            Set<String> found = new HashSet<>();
            for (Collision col : occupancy.collisions()) {
                int x = ((Occ) col.first()).id;
                int y = ((Occ) col.second()).id;
                found.add(Math.min(x, y) + "-" + Math.max(x, y));
            }
            assertEquals(expected, found, "trial " + trial);
            withCollisions += expected.isEmpty() ? 0 : 1;
            for (Occ o : all) {
                occupancy.release(o);
            }
            assertEquals(0, occupancy.size());
            for (RailwayTrack t : chain.tracks) {
                assertEquals(List.of(), occupancy.occupantsOn(t));
            }
        }
        // the data must exercise the interesting cases, not only empty look-aheads
        assertTrue(checked > 2000 && finite > 150 && withCollisions > 20,
                checked + " probes, " + finite + " finite gaps, " + withCollisions + " trials with collisions");
    }
}
