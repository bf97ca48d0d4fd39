package org.traindyn.examples.casestudy;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.traindyn.TrainDynamics;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackPosition;

/**
 * The network of the case study (the paper's Figure 1, one direction, west to east): entry track,
 * station A with three 500 m platform tracks between two switches, a line with two curves, a climb
 * through a single-track tunnel, station B, a falling line, station C and an exit track. Every track
 * has a place on one line coordinate (m from the start of the entry track), used by charts and CSV.
 */
public final class Topology {

    /** Names of the stations, in running order. */
    public static final List<String> STATIONS = List.of("A", "B", "C");
    /** Where the entering trains' heads are put, m from the start of the entry track. */
    public static final double ENTRY_OFFSET_M = 400.0;
    /** Platform track length at the stations, m. */
    static final double PLATFORM_M = 500.0;
    /** Trains stop this far before the end of a platform track, m (the stop marker before the exit signal). */
    public static final double STOP_BEFORE_END_M = 10.0;
    /** Drawn distance between parallel platform tracks, m: schematic, so the tracks show apart at full-line scale. */
    static final double TRACK_SPACING_M = 60.0;
    /** Gradient of the climb A→B (through the tunnel), ‰. */
    static final double CLIMB_PERMILLE = 6.0;
    /** Gradient of the descent B→C, ‰ (negative: falling in the direction of travel). */
    static final double FALL_PERMILLE = -5.0;
    static final int CURVE1_RADIUS_M = 1200;
    static final int CURVE2_RADIUS_M = 700;

    private final RailwayNetwork network = new RailwayNetwork();
    private final Map<RailwayTrack, double[]> chainage = new IdentityHashMap<>();
    private final List<RailwayTrack> platformsA = new ArrayList<>();
    private final List<RailwayTrack> lineTracks = new ArrayList<>();
    private final RailwayTrack entry;
    private final RailwayTrack platformB;
    private final RailwayTrack platformC;
    private final RailwayTrack exit;
    private final RailwayTrack curve1;
    private final RailwayTrack curve2;
    private final RailwayTrack climb;
    private final RailwayTrack tunnel;
    private final RailwayTrack fall;
    private final double[] stopPositionsM = new double[3];

    /** Builds the network; call {@link #registerTrackFeatures()} inside the simulation to make it felt. */
    public Topology() {
        Cursor c = new Cursor();
        entry = straight(c, "entry", 2000.0);
        double aStart = c.s;
        for (int i = 0; i < 3; i++) {
            platformsA.add(platform("A" + (i + 1), c.x, c.y, (1 - i) * TRACK_SPACING_M));
            chainage.put(platformsA.get(i), new double[] {aStart, PLATFORM_M});
        }
        c.x += PLATFORM_M;
        c.s += PLATFORM_M;
        stopPositionsM[0] = c.s - STOP_BEFORE_END_M;
        RailwayTrack ab1 = straight(c, "A-B 1", 800.0);
        curve1 = arc(c, "A-B curve 1", CURVE1_RADIUS_M, Math.toRadians(60.0));
        climb = straight(c, "A-B climb", 1500.0);
        tunnel = straight(c, "A-B tunnel", 1000.0);
        curve2 = arc(c, "A-B curve 2", CURVE2_RADIUS_M, Math.toRadians(-60.0));
        RailwayTrack ab3 = straight(c, "A-B 3", 700.0);
        platformB = straight(c, "B", PLATFORM_M);
        stopPositionsM[1] = c.s - STOP_BEFORE_END_M;
        fall = straight(c, "B-C fall", 2000.0);
        RailwayTrack bc2 = straight(c, "B-C 2", 600.0);
        platformC = straight(c, "C", PLATFORM_M);
        stopPositionsM[2] = c.s - STOP_BEFORE_END_M;
        exit = straight(c, "exit", 1500.0);
        network.addTurnout("A west", entry.end(), platformsA.get(0).start(), platformsA.get(1).start(),
                platformsA.get(2).start());
        network.addTurnout("A east", ab1.start(), platformsA.get(0).end(), platformsA.get(1).end(),
                platformsA.get(2).end());
        List<RailwayTrack> chain = List.of(ab1, curve1, climb, tunnel, curve2, ab3, platformB, fall, bc2, platformC, exit);
        for (int i = 0; i + 1 < chain.size(); i++) {
            network.addSwitch("joint " + (i + 1), chain.get(i).end(), chain.get(i + 1).start());
        }
    }

    /** Registers the curves, gradients and tunnel with the dynamics of the current simulation (startup code). */
    public void registerTrackFeatures() {
        registerTrackFeatures(TrainDynamics.getInstance());
    }

    /**
     * Registers the curves, gradients and tunnel with a given dynamics, e.g. one held in a model
     * variable as an AnyLogic model holds it.
     *
     * @param td the dynamics
     */
    public void registerTrackFeatures(TrainDynamics td) {
        td.addArc(curve1.shape(), CURVE1_RADIUS_M);
        td.addArc(curve2.shape(), CURVE2_RADIUS_M);
        td.addGradient(climb.shape(), CLIMB_PERMILLE);
        td.addGradient(tunnel.shape(), CLIMB_PERMILLE);
        td.addTunnel(tunnel.shape(), true);
        td.addGradient(fall.shape(), FALL_PERMILLE);
    }

    /**
     * The line limits, km/h, of each track: the line speed everywhere but in the station throats
     * and the curves. Platforms A1 and A3 are reached over the diverging legs of A's turnouts
     * (40 km/h), A2 over the straight ones (60 km/h), B and C are passed at 80 km/h; a curve
     * allows V = √(R·(h + h_f)/11.8) km/h with 100 mm of cant h and 80 mm of cant deficiency h_f
     * (the usual rule for conventional lines, e.g. EN 13803), rounded down to 10 km/h: 130 km/h for
     * 1200 m, 100 km/h for 700 m.
     *
     * @param lineSpeedKmh the line speed, km/h
     * @return each track with its limit, in line order
     */
    public Map<RailwayTrack, Double> lineLimitsKmh(double lineSpeedKmh) {
        Map<RailwayTrack, Double> m = new java.util.LinkedHashMap<>();
        m.put(entry, lineSpeedKmh);
        m.put(platformsA.get(0), Math.min(lineSpeedKmh, 40.0));
        m.put(platformsA.get(1), Math.min(lineSpeedKmh, 60.0));
        m.put(platformsA.get(2), Math.min(lineSpeedKmh, 40.0));
        for (RailwayTrack t : lineTracks) {
            if (!m.containsKey(t)) {
                m.put(t, lineSpeedKmh);
            }
        }
        m.put(curve1, Math.min(lineSpeedKmh, curveLimitKmh(CURVE1_RADIUS_M)));
        m.put(curve2, Math.min(lineSpeedKmh, curveLimitKmh(CURVE2_RADIUS_M)));
        m.put(platformB, Math.min(lineSpeedKmh, 80.0));
        m.put(platformC, Math.min(lineSpeedKmh, 80.0));
        return m;
    }

    /** √(R·(100 + 80)/11.8) km/h, rounded down to 10 km/h. */
    static double curveLimitKmh(double radiusM) {
        return Math.floor(Math.sqrt(radiusM * (100.0 + 80.0) / 11.8) / 10.0) * 10.0;
    }

    /**
     * Registers the line limits of {@link #lineLimitsKmh} with the dynamics of the current simulation;
     * trains at constant rates obey them too.
     *
     * @param lineSpeedKmh the line speed, km/h
     */
    public void registerLineLimits(double lineSpeedKmh) {
        TrainDynamics td = TrainDynamics.getInstance();
        for (Map.Entry<RailwayTrack, Double> e : lineLimitsKmh(lineSpeedKmh).entrySet()) {
            td.addSpeedLimit(e.getKey().shape(), e.getValue());
        }
    }

    /**
     * The limits along the line coordinate, for charts: the lowest of A's platforms at A.
     *
     * @param lineSpeedKmh the line speed, km/h
     * @return {breakpoints (m), limits (km/h)}, one more breakpoint than limits
     */
    public double[][] limitStepsKmh(double lineSpeedKmh) {
        Map<RailwayTrack, Double> m = lineLimitsKmh(lineSpeedKmh);
        List<double[]> spans = new ArrayList<>();
        for (Map.Entry<RailwayTrack, Double> e : m.entrySet()) {
            double[] c = chainage.get(e.getKey());
            spans.add(new double[] {c[0], c[0] + c[1], e.getValue()});
        }
        spans.sort((a, b) -> a[0] != b[0] ? Double.compare(a[0], b[0]) : Double.compare(a[2], b[2]));
        List<double[]> kept = new ArrayList<>();
        for (double[] sp : spans) {
            if (kept.isEmpty() || sp[0] >= kept.get(kept.size() - 1)[1] - 1e-9) {
                kept.add(sp);
            }
        }
        double[] x = new double[kept.size() + 1];
        double[] y = new double[kept.size()];
        for (int i = 0; i < kept.size(); i++) {
            x[i] = kept.get(i)[0];
            y[i] = kept.get(i)[2];
        }
        x[kept.size()] = kept.get(kept.size() - 1)[1];
        return new double[][] {x, y};
    }

    private RailwayTrack straight(Cursor c, String id, double length) {
        double x1 = c.x + length * Math.cos(c.heading);
        double y1 = c.y + length * Math.sin(c.heading);
        RailwayTrack t = add(c, id, ShapePolyLine.of(c.x, c.y, x1, y1), length);
        c.x = x1;
        c.y = y1;
        return t;
    }

    /** A curve drawn as a polyline of 2° chords; positive angle turns left. */
    private RailwayTrack arc(Cursor c, String id, double radius, double angle) {
        int n = (int) Math.ceil(Math.abs(Math.toDegrees(angle)) / 2.0);
        double side = Math.signum(angle);
        double cx = c.x - side * radius * Math.sin(c.heading);
        double cy = c.y + side * radius * Math.cos(c.heading);
        double a0 = c.heading - side * Math.PI / 2.0;
        double[] xy = new double[2 * (n + 1)];
        for (int i = 0; i <= n; i++) {
            double a = a0 + angle * i / n;
            xy[2 * i] = cx + radius * Math.cos(a);
            xy[2 * i + 1] = cy + radius * Math.sin(a);
        }
        ShapePolyLine shape = ShapePolyLine.of(xy);
        RailwayTrack t = add(c, id, shape, shape.length());
        c.x = xy[2 * n];
        c.y = xy[2 * n + 1];
        c.heading += angle;
        return t;
    }

    /** A platform track, drawn {@code lateral} m to the side with diverging ends 100 m long. */
    private RailwayTrack platform(String id, double x, double y, double lateral) {
        ShapePolyLine shape = lateral == 0.0 ? ShapePolyLine.of(x, y, x + PLATFORM_M, y)
                : ShapePolyLine.of(x, y, x + 100.0, y + lateral, x + PLATFORM_M - 100.0, y + lateral, x + PLATFORM_M, y);
        return network.addTrack(id, shape);
    }

    private RailwayTrack add(Cursor c, String id, ShapePolyLine shape, double span) {
        RailwayTrack t = network.addTrack(id, shape);
        chainage.put(t, new double[] {c.s, span});
        lineTracks.add(t);
        c.s += span;
        return t;
    }

    /** @return the network */
    public RailwayNetwork network() {
        return network;
    }

    /** @return the entry track */
    public RailwayTrack entry() {
        return entry;
    }

    /** @return the platform tracks of station A, north to south */
    public List<RailwayTrack> platformsA() {
        return platformsA;
    }

    /** @return the platform track of station B */
    public RailwayTrack platformB() {
        return platformB;
    }

    /** @return the platform track of station C */
    public RailwayTrack platformC() {
        return platformC;
    }

    /** @return the exit track, whose far end leads to the dispose */
    public RailwayTrack exit() {
        return exit;
    }

    /** @return the single-track tunnel */
    public RailwayTrack tunnel() {
        return tunnel;
    }

    /** @param station 0, 1, 2 for A, B, C @return its stop position (end of its platforms) on the line coordinate, m */
    public double stopPositionM(int station) {
        return stopPositionsM[station];
    }

    /** @return the length of the line from the start of the entry track to the end of the exit track, m */
    public double lengthM() {
        double[] c = chainage.get(exit);
        return c[0] + c[1];
    }

    /**
     * @param p a position on a track of this network
     * @return its place on the line coordinate, m (platform tracks of A share one stretch, scaled)
     */
    public double lineCoordinateM(TrackPosition p) {
        double[] c = chainage.get(p.track());
        return c[0] + p.offsetM() * c[1] / p.track().length();
    }

    /** Where the next track begins while laying out the line. */
    private static final class Cursor {
        double x;
        double y;
        double heading;
        double s;
    }
}
