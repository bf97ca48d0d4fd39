package org.traindyn.network;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * The route's lookups that keep something at hand (the leg found last, the legs on each track) answer as a plain
 * search of the legs does, in any order of questions, on short routes (scanned) and long ones (by identity).
 */
class TrackRouteLookupTest {

    /** A line of tracks of random lengths joined by switches, and the route along it. */
    private static TrackRoute line(Random r, int tracks) {
        RailwayNetwork net = new RailwayNetwork();
        List<RailwayTrack> list = new ArrayList<>();
        double x = 0;
        for (int i = 0; i < tracks; i++) {
            double len = 1 + 500 * r.nextDouble();
            RailwayTrack t = net.addTrack("t" + i, ShapePolyLine.of(x, 0, x += len, 0));
            if (i > 0) {
                net.addSwitch("s" + i, list.get(i - 1).end(), t.start());
            }
            list.add(t);
        }
        return net.route(list);
    }

    /** The last leg that starts at or before a distance, by looking at every leg. */
    private static int plainLegIndexAt(TrackRoute route, double d) {
        int found = 0;
        for (int i = 0; i < route.legCount(); i++) {
            if (route.leg(i).startM() <= d) {
                found = i;
            }
        }
        return found;
    }

    @Test
    void theLegAtADistanceIsThatOfAPlainSearchWhateverWasAskedBefore() {
        Random r = new Random(11);
        for (int trial = 0; trial < 200; trial++) {
            TrackRoute route = line(r, 1 + r.nextInt(40));
            for (int q = 0; q < 200; q++) {
                // Now near the last answer, now anywhere, now exactly at a leg's start or the route's end.
                double d;
                int pick = r.nextInt(3);
                if (pick == 0) {
                    d = route.length() * r.nextDouble();
                } else if (pick == 1) {
                    d = route.leg(r.nextInt(route.legCount())).startM();
                } else {
                    d = route.length();
                }
                assertEquals(plainLegIndexAt(route, d), route.legIndexAt(d), "at " + d + " m of " + route.length());
            }
        }
    }

    @Test
    void theLegsOnATrackAreTheRoutesOwnOnShortAndLongRoutes() {
        Random r = new Random(12);
        // 300: more legs than the shared arrays of one leg alone (256); a long route's map by track is made only when
        // a track is looked for far from the leg given, here by the first look far away.
        for (int tracks : new int[] {1, 3, 8, 9, 40, 300}) {
            TrackRoute route = line(r, tracks);
            for (int i = 0; i < route.legCount(); i++) {
                // Looked for near any leg, far from it or beyond the route's ends: the same answer.
                for (int near = -3; near < route.legCount() + 3; near++) {
                    assertArrayEquals(new int[] {i}, route.legsOn(route.leg(i).track(), near),
                            tracks + " tracks, leg " + i + " looked for near leg " + near);
                }
                assertArrayEquals(new int[] {i}, route.legsOn(route.leg(i).track()), tracks + " tracks, leg " + i);
            }
            RailwayTrack elsewhere = new RailwayNetwork().addTrack("elsewhere", ShapePolyLine.of(0, 0, 10, 0));
            assertEquals(0, route.legsOn(elsewhere).length, "a track off the route");
            assertEquals(0, route.legsOn(elsewhere, route.legCount() / 2).length, "a track off the route, near a leg");
        }
    }
}
