package org.traindyn.network;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.StringJoiner;

/**
 * An immutable way through the network: whole tracks in order, each with its direction of travel.
 * Route distance 0 m is the entry end of the first track; each track adds its length. The route
 * also marks where the journey starts and ends ({@link #startDistanceM()}, {@link #endDistanceM()}),
 * e.g. a train's head position and its target offset. Obtain routes from {@link RailwayNetwork}.
 */
public final class TrackRoute {

    private final List<Leg> legs;
    private final double[] legStartM;
    private final double lengthM;
    private final double startDistanceM;
    private final double endDistanceM;
    /** Found by the network's route finding (not given as a list of tracks): dispatching may choose it anew. */
    private final boolean found;
    /**
     * The legs on each track, built when first asked for (the route itself never changes); volatile, so that a
     * route shared by simulations on several threads only ever shows a whole map.
     */
    private volatile LegsByTrack legsByTrack;
    /** The leg {@link #legIndexAt} found last: a hint, checked before use. */
    private int legHint;
    /**
     * The route whose legs this one shares (the same tracks in the same directions, another start or end mark), or
     * null if the legs are its own: the legs by track are made once, on that route.
     */
    private final TrackRoute shape;
    private static final int[] NO_LEGS = new int[0];

    TrackRoute(List<RailwayTrack> tracks, List<Direction> directions, double startDistanceM, double endDistanceM) {
        this(tracks, directions, startDistanceM, endDistanceM, false);
    }

    TrackRoute(List<RailwayTrack> tracks, List<Direction> directions, double startDistanceM, double endDistanceM,
               boolean found) {
        this.shape = null;
        this.found = found;
        int n = tracks.size();
        List<Leg> list = new ArrayList<>(n);
        legStartM = new double[n];
        double s = 0.0;
        for (int i = 0; i < n; i++) {
            legStartM[i] = s;
            list.add(new Leg(i, tracks.get(i), directions.get(i), s));
            s += tracks.get(i).length();
        }
        this.legs = Collections.unmodifiableList(list);
        this.lengthM = s;
        checkMarks(startDistanceM, endDistanceM);
        this.startDistanceM = startDistanceM;
        this.endDistanceM = endDistanceM;
    }

    /**
     * A route over the same legs as another (the same tracks in the same directions), with its own start and end
     * marks: the legs are shared, not copied (a train's route over a long line is kilobytes of legs).
     */
    TrackRoute(TrackRoute sameLegs, double startDistanceM, double endDistanceM, boolean found) {
        TrackRoute base = sameLegs.shape != null ? sameLegs.shape : sameLegs;
        this.shape = base;
        this.found = found;
        this.legs = base.legs;
        this.legStartM = base.legStartM;
        this.lengthM = base.lengthM;
        checkMarks(startDistanceM, endDistanceM);
        this.startDistanceM = startDistanceM;
        this.endDistanceM = endDistanceM;
    }

    private void checkMarks(double startDistanceM, double endDistanceM) {
        if (!(startDistanceM >= 0.0 && startDistanceM <= endDistanceM && endDistanceM <= lengthM)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "route %s: start %s m and end %s m must satisfy 0 <= start <= end <= %s m",
                    trackNames(), startDistanceM, endDistanceM, lengthM));
        }
    }

    /** One track of a route with its direction of travel and where it lies on the route. */
    public static final class Leg {

        private final int index;
        private final RailwayTrack track;
        private final Direction direction;
        private final double startM;

        private Leg(int index, RailwayTrack track, Direction direction, double startM) {
            this.index = index;
            this.track = track;
            this.direction = direction;
            this.startM = startM;
        }

        /** @return the position of this leg in the route, from 0 */
        public int index() {
            return index;
        }

        /** @return the track */
        public RailwayTrack track() {
            return track;
        }

        /** @return the direction of travel on it */
        public Direction direction() {
            return direction;
        }

        /** @return the route distance of its entry end, metres */
        public double startM() {
            return startM;
        }

        /** @return the length of the leg's track, metres */
        public double length() {
            return track.length();
        }

        /** @return the route distance of its exit end, metres */
        public double endM() {
            return startM + track.length();
        }

        /**
         * The track offset at a route distance on this leg.
         *
         * @param routeDistanceM metres along the route, within this leg
         * @return metres from the track's START
         */
        public double offsetAt(double routeDistanceM) {
            double along = routeDistanceM - startM;
            return direction == Direction.FORWARD ? along : track.length() - along;
        }

        /**
         * The route distance of a track offset on this leg.
         *
         * @param offsetM metres from the track's START
         * @return metres along the route
         */
        public double distanceAt(double offsetM) {
            return startM + (direction == Direction.FORWARD ? offsetM : track.length() - offsetM);
        }

        @Override
        public String toString() {
            return track.id() + " " + direction;
        }
    }

    /** @return the legs, first to last */
    public List<Leg> legs() {
        return legs;
    }

    /** @return the number of legs, at least 1 */
    public int legCount() {
        return legs.size();
    }

    /**
     * One leg.
     *
     * @param i its index
     * @return the leg
     */
    public Leg leg(int i) {
        return legs.get(i);
    }

    /**
     * The legs that run on a track, in route order (one, or more on a route that comes back to it).
     *
     * @param track a track
     * @return their indices, ascending; empty if the route does not run on it (the route's own array: read only)
     */
    public int[] legsOn(RailwayTrack track) {
        return legsByTrack().on(track);
    }

    /**
     * As {@link #legsOn(RailwayTrack)}, looked for first among the legs near one: a train asks about the tracks
     * under and just ahead of it, and on a long route of tracks it runs on once each the scan of a few legs
     * there finds the answer without a lookup by identity.
     *
     * @param track a track
     * @param nearLeg a leg index where the track is likely to be
     * @return its legs, as {@link #legsOn(RailwayTrack)} gives them
     */
    public int[] legsOn(RailwayTrack track, int nearLeg) {
        return legsByTrack().near(track, nearLeg);
    }

    /** The legs by track, made when first asked for (each of several threads may make it; each sees a whole one). */
    private LegsByTrack legsByTrack() {
        if (shape != null) {
            return shape.legsByTrack();
        }
        LegsByTrack index = legsByTrack;
        if (index == null) {
            index = new LegsByTrack(legs);
            legsByTrack = index;
        }
        return index;
    }

    /** Which legs run on each track: by a scan of the few tracks of a short route, by identity on a long one. */
    private static final class LegsByTrack {
        private static final int SCANNED = 8;
        /** Leg i alone, as a route that runs on each of its tracks once gives it (shared by such routes: read only). */
        private static final int[][] ALONE = new int[256][];

        static {
            for (int i = 0; i < ALONE.length; i++) {
                ALONE[i] = new int[] {i};
            }
        }

        private final List<Leg> legs;
        /** A short route's tracks and the legs on each; null on a long route. */
        private final RailwayTrack[] tracks;
        private final int[][] legsOf;
        /**
         * A long route's legs by track; null on a short route. A long route that runs on each of its tracks once
         * makes it only when it is asked for a track far from the leg it is told of: a map is kilobytes a route,
         * and there is a route a train.
         */
        private volatile Map<RailwayTrack, int[]> map;
        /** A long route that runs on each of its tracks once: the track of each leg; else null. */
        private final RailwayTrack[] trackOfLeg;
        /** Such a route's legs alone, where it has more than {@link #ALONE} holds; else null. */
        private final int[][] legAlone;

        LegsByTrack(List<Leg> legs) {
            this.legs = legs;
            Map<RailwayTrack, int[]> byTrack = byTrack(legs);
            if (byTrack.size() > SCANNED) {
                tracks = null;
                legsOf = null;
                boolean once = byTrack.size() == legs.size();
                map = once ? null : byTrack;
                trackOfLeg = once ? new RailwayTrack[legs.size()] : null;
                legAlone = once && legs.size() > ALONE.length ? new int[legs.size()][] : null;
                for (int i = 0; once && i < legs.size(); i++) {
                    trackOfLeg[i] = legs.get(i).track;
                    if (legAlone != null) {
                        legAlone[i] = byTrack.get(legs.get(i).track);
                    }
                }
                return;
            }
            trackOfLeg = null;
            legAlone = null;
            tracks = byTrack.keySet().toArray(new RailwayTrack[0]);
            legsOf = new int[tracks.length][];
            for (int i = 0; i < tracks.length; i++) {
                legsOf[i] = byTrack.get(tracks[i]);
            }
            map = null;
        }

        private static Map<RailwayTrack, int[]> byTrack(List<Leg> legs) {
            Map<RailwayTrack, int[]> byTrack = new IdentityHashMap<>();
            for (Leg l : legs) {
                int[] before = byTrack.get(l.track);
                int[] now = before == null ? new int[1] : Arrays.copyOf(before, before.length + 1);
                now[now.length - 1] = l.index;
                byTrack.put(l.track, now);
            }
            return byTrack;
        }

        int[] on(RailwayTrack track) {
            if (tracks != null) {
                for (int i = 0; i < tracks.length; i++) {
                    if (tracks[i] == track) {
                        return legsOf[i];
                    }
                }
                return NO_LEGS;
            }
            Map<RailwayTrack, int[]> m = map;
            if (m == null) {
                // Routes are shared by simulations on several threads: each may make the map, each sees a whole one.
                m = byTrack(legs);
                map = m;
            }
            int[] found = m.get(track);
            return found == null ? NO_LEGS : found;
        }

        int[] near(RailwayTrack track, int nearLeg) {
            if (trackOfLeg != null) {
                int from = Math.max(0, nearLeg - SCANNED);
                int to = Math.min(trackOfLeg.length, nearLeg + SCANNED + 1);
                for (int i = from; i < to; i++) {
                    if (trackOfLeg[i] == track) {
                        return legAlone != null ? legAlone[i] : ALONE[i];
                    }
                }
            }
            return on(track);
        }
    }

    /** @return the first leg */
    public Leg firstLeg() {
        return legs.get(0);
    }

    /** @return the last leg */
    public Leg lastLeg() {
        return legs.get(legs.size() - 1);
    }

    /** @return the tracks in order, possibly with repeats on a loop */
    public List<RailwayTrack> tracks() {
        List<RailwayTrack> list = new ArrayList<>(legs.size());
        for (Leg l : legs) {
            list.add(l.track);
        }
        return list;
    }

    /**
     * The total length of the route's tracks.
     *
     * @return metres
     */
    public double length() {
        return lengthM;
    }

    /**
     * Where the journey along this route begins, e.g. the head of a train when the route was found.
     *
     * @return metres along the route
     */
    public double startDistanceM() {
        return startDistanceM;
    }

    /**
     * Where the journey along this route ends: the target offset, or the end of the last track.
     *
     * @return metres along the route
     */
    public double endDistanceM() {
        return endDistanceM;
    }

    /**
     * The leg holding a route distance; a distance at a boundary belongs to the later leg, except at
     * the end of the route.
     *
     * @param routeDistanceM metres along the route, 0 … {@link #length()}
     * @return the leg index
     */
    public int legIndexAt(double routeDistanceM) {
        checkDistance(routeDistanceM);
        // A train asks about the same few legs, period after period: the last answer first. Only a hint, checked
        // before it is used (a route shared by simulations on several threads may see another's).
        int h = legHint;
        if (h < legStartM.length && legStartM[h] <= routeDistanceM
                && (h + 1 == legStartM.length || legStartM[h + 1] > routeDistanceM)) {
            return h;
        }
        int i = searchLeg(routeDistanceM);
        legHint = i;
        return i;
    }

    private int searchLeg(double routeDistanceM) {
        int lo = 0;
        int hi = legStartM.length - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (legStartM[mid] <= routeDistanceM) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        return lo;
    }

    /**
     * The track at a route distance.
     *
     * @param routeDistanceM metres along the route
     * @return the track
     */
    public RailwayTrack trackAt(double routeDistanceM) {
        return legs.get(legIndexAt(routeDistanceM)).track;
    }

    /**
     * The track offset at a route distance, without allocating.
     *
     * @param routeDistanceM metres along the route
     * @return metres from the START of {@link #trackAt(double)}
     */
    public double offsetAt(double routeDistanceM) {
        Leg l = legs.get(legIndexAt(routeDistanceM));
        return clampOffset(l, l.offsetAt(routeDistanceM));
    }

    /**
     * The position at a route distance, facing the direction of travel.
     *
     * @param routeDistanceM metres along the route
     * @return the position
     */
    public TrackPosition positionAt(double routeDistanceM) {
        Leg l = legs.get(legIndexAt(routeDistanceM));
        return TrackPosition.of(l.track, clampOffset(l, l.offsetAt(routeDistanceM)), l.direction);
    }

    /**
     * The route distance of a point on a track, at the track's first occurrence in the route.
     *
     * @param track a track of the route
     * @param offsetM metres from its START
     * @return metres along the route
     * @throws IllegalArgumentException if the track is not on the route
     */
    public double distanceOf(RailwayTrack track, double offsetM) {
        for (Leg l : legs) {
            if (l.track == track) {
                if (!(offsetM >= 0.0 && offsetM <= track.length())) {
                    throw new IllegalArgumentException(String.format(Locale.ROOT,
                            "offset %s m is not on %s (0 … %s m)", offsetM, track, track.length()));
                }
                return l.distanceAt(offsetM);
            }
        }
        throw new IllegalArgumentException(track + " is not on route " + trackNames());
    }

    /**
     * Whether a track is on the route.
     *
     * @param track the track
     * @return true if some leg runs on it
     */
    public boolean contains(RailwayTrack track) {
        for (Leg l : legs) {
            if (l.track == track) {
                return true;
            }
        }
        return false;
    }

    /**
     * The legs {@code from} … {@code to − 1} as a route of their own; start and end marks are moved
     * with them and clamped to it.
     *
     * @param from the first leg kept
     * @param to one past the last leg kept
     * @return the shorter route
     */
    public TrackRoute subRoute(int from, int to) {
        if (from < 0 || to > legs.size() || from >= to) {
            throw new IllegalArgumentException("subRoute(" + from + ", " + to + ") of a route with " + legs.size() + " legs");
        }
        List<RailwayTrack> t = new ArrayList<>();
        List<Direction> d = new ArrayList<>();
        for (int i = from; i < to; i++) {
            t.add(legs.get(i).track);
            d.add(legs.get(i).direction);
        }
        double shift = legStartM[from];
        double len = 0.0;
        for (RailwayTrack track : t) {
            len += track.length(); // summed as the constructor does, so the end mark never exceeds the length
        }
        double s = Math.min(Math.max(startDistanceM - shift, 0.0), len);
        double e = Math.min(Math.max(endDistanceM - shift, s), len);
        return new TrackRoute(t, d, s, e, found);
    }

    /**
     * The same route with other start and end marks.
     *
     * @param startM the new start, metres along the route
     * @param endM the new end, metres along the route, not before the start
     * @return the route
     */
    public TrackRoute withMarks(double startM, double endM) {
        return new TrackRoute(this, startM, endM, found);
    }

    /**
     * Whether the route was found by {@link RailwayNetwork#findRoute} rather than given as a list of tracks: at a
     * passing place dispatching may then give the train another of its tracks (a given route is obeyed as given).
     *
     * @return true for a route found automatically
     */
    public boolean isFound() {
        return found;
    }

    private static double clampOffset(Leg l, double offsetM) {
        return Math.min(Math.max(offsetM, 0.0), l.track.length());
    }

    private void checkDistance(double routeDistanceM) {
        if (!(routeDistanceM >= 0.0 && routeDistanceM <= lengthM)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "route distance %s m is outside route %s (0 … %s m)", routeDistanceM, trackNames(), lengthM));
        }
    }

    /** @return the route's legs in order, for messages: each track with its direction */
    public String trackNames() {
        StringJoiner j = new StringJoiner(", ", "[", "]");
        for (Leg l : legs) {
            j.add(l.toString());
        }
        return j.toString();
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "TrackRoute%s %.3f … %.3f m of %.3f m", trackNames(),
                startDistanceM, endDistanceM, lengthM);
    }
}
