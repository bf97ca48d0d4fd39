package org.traindyn.io;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackEndpoint;
import org.traindyn.network.TrackUse;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Platform;
import org.traindyn.operations.Station;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.RocklCurveResistance;
import org.traindyn.physics.TunnelType;
import org.traindyn.units.Speed;

/**
 * Our network format, {@code "format": "traindyn-network/1"} (docs/formats.md, "Network file"; JSON Schema
 * {@code traindyn-network-1.schema.json} beside this class): tracks as polylines with their own speed
 * limit, the trains it is meant for at a passing place and the features the paper registers in code, switches
 * with their legs, signals, and stations with platforms. Reading builds the objects a Java model builds with {@link RailwayNetwork}'s methods, in the
 * order of the file. Unknown fields are refused; every error names the file, the field and the reason.
 */
public final class NetworkJson {

    /** The value of {@code format} that marks a network file. */
    public static final String FORMAT = "traindyn-network/1";
    /** The most tracks, switches, signals or stations a file may have: a country's network has tens of thousands. */
    static final int MAX_ELEMENTS = 100_000;
    /** The most points of one polyline. */
    static final int MAX_POINTS = 100_000;
    /** The most platforms of one station (a ladder of a big terminus has some 30). */
    static final int MAX_PLATFORMS = 1_000;

    private static final String[] KINDS = {"joint", "turnout", "crossing", "single-slip", "double-slip"};
    private static final String[] TUNNELS = {"none", "single-track", "double-track"};

    private NetworkJson() {
    }

    /**
     * Reads a network file.
     *
     * @param file a JSON file in our network format
     * @return the infrastructure: network, stations and track features
     * @throws DataFormatException naming file, field and reason for any bad input
     */
    public static Infrastructure read(Path file) {
        return read(file, TreeFiles.parseJson(file));
    }

    static Infrastructure read(Path file, JsonNode tree) {
        Node root = Node.root(file, tree).object();
        checkFormat(root, FORMAT);
        root.allowOnly("format", "name", "description", "tracks", "switches", "signals", "stations");
        String name = root.has("name") ? root.get("name").text() : String.valueOf(file.getFileName());
        RailwayNetwork net = new RailwayNetwork();
        List<Node> trackNodes = root.get("tracks").elements(1, MAX_ELEMENTS);
        List<Node> featureNodes = new ArrayList<>();
        Set<String> trackIds = new HashSet<>();
        for (Node t : trackNodes) {
            t.object().allowOnly("id", "points", "speedLimitKmh", "use", "features");
            String id = id(t.get("id"));
            if (!trackIds.add(id)) {
                throw t.get("id").error("track \"%s\" is given twice", id);
            }
            ShapePolyLine shape = shape(t.get("points"));
            if (!PhysicalRange.SECTION_LENGTH_M.contains(shape.length())) {
                throw t.get("points").error("make the track %s m long; a track must be %s", shape.length(),
                        PhysicalRange.SECTION_LENGTH_M.describe(1.0, "m"));
            }
            RailwayTrack track = t.has("speedLimitKmh")
                    ? new RailwayTrack(id, shape, Speed.ofKmh(t.get("speedLimitKmh").within(PhysicalRange.SPEED_LIMIT_KMH)))
                    : new RailwayTrack(id, shape);
            net.addTrack(track);
            if (t.has("use")) {
                net.setPreferredUse(track, use(t.get("use"), id));
            }
            featureNodes.add(t.opt("features"));
        }
        if (root.has("switches")) {
            Set<String> ids = new HashSet<>();
            for (Node s : root.get("switches").elements(0, MAX_ELEMENTS)) {
                RailwaySwitch sw = railwaySwitch(s, net);
                if (!ids.add(sw.id())) {
                    throw s.get("id").error("switch \"%s\" is given twice", sw.id());
                }
                addSwitch(s, net, sw);
            }
        }
        if (root.has("signals")) {
            Set<String> signalIds = new HashSet<>();
            for (Node s : root.get("signals").elements(0, MAX_ELEMENTS)) {
                s.object().allowOnly("id", "track", "offsetM", "direction");
                String id = id(s.get("id"));
                if (!signalIds.add(id)) {
                    throw s.get("id").error("signal \"%s\" is given twice", id);
                }
                RailwayTrack track = track(s.get("track"), net);
                double offset = offsetOn(s.get("offsetM"), track, "signal \"" + id + "\"");
                net.addSignal(id, track, offset, direction(s.get("direction")));
            }
        }
        Infrastructure.Builder b = Infrastructure.builder(name, net);
        for (int i = 0; i < trackNodes.size(); i++) {
            Node f = featureNodes.get(i);
            if (f != null) {
                features(f, net.tracks().get(i), b);
            }
        }
        if (root.has("stations")) {
            Set<String> ids = new HashSet<>();
            for (Node s : root.get("stations").elements(0, MAX_ELEMENTS)) {
                s.object().allowOnly("id", "name", "chainageM", "platforms");
                String id = id(s.get("id"));
                if (!ids.add(id)) {
                    throw s.get("id").error("station \"%s\" is given twice", id);
                }
                String stationName = s.has("name") ? s.get("name").text() : id;
                double chainage = s.get("chainageM").within(PhysicalRange.POSITION_M);
                List<Platform> platforms = new ArrayList<>();
                Set<String> pids = new HashSet<>();
                for (Node p : s.get("platforms").elements(1, MAX_PLATFORMS)) {
                    p.object().allowOnly("id", "track", "forwardStopM", "backwardStopM");
                    String pid = id(p.get("id"));
                    if (!pids.add(pid)) {
                        throw p.get("id").error("station \"%s\" has platform \"%s\" twice", id, pid);
                    }
                    RailwayTrack track = track(p.get("track"), net);
                    if (!p.has("forwardStopM") && !p.has("backwardStopM")) {
                        throw p.error("a platform needs forwardStopM, backwardStopM or both: where the head of a train"
                                + " running that way stops");
                    }
                    String what = "the stop of platform \"" + pid + "\"";
                    double fwd = p.has("forwardStopM") ? offsetOn(p.get("forwardStopM"), track, what) : Double.NaN;
                    double bwd = p.has("backwardStopM") ? offsetOn(p.get("backwardStopM"), track, what) : Double.NaN;
                    platforms.add(new Platform(pid, track, fwd, bwd));
                }
                b.station(new Station(id, stationName, chainage, platforms));
            }
        }
        return b.build();
    }

    static void checkFormat(Node root, String expected) {
        Node f = root.get("format");
        String found = f.text();
        if (!found.equals(expected)) {
            String hint = found.equals(NetworkJson.FORMAT) ? " (a network file)"
                    : found.equals(TimetableJson.FORMAT) ? " (a timetable file)"
                    : found.equals(TrainJson.FORMAT) ? " (a train file)"
                    : found.equals(RouteJson.FORMAT) ? " (a route file)" : "";
            throw f.error("expected \"%s\", found \"%s\"%s", expected, found, hint);
        }
    }

    private static String id(Node n) {
        String s = n.text();
        if (s.isBlank()) {
            throw n.error("must not be blank");
        }
        return s;
    }

    private static ShapePolyLine shape(Node points) {
        List<Node> list = points.elements(2, MAX_POINTS);
        double[] xy = new double[2 * list.size()];
        for (int i = 0; i < list.size(); i++) {
            List<Node> p = list.get(i).tuple(2);
            xy[2 * i] = p.get(0).within(PhysicalRange.POSITION_M);
            xy[2 * i + 1] = p.get(1).within(PhysicalRange.POSITION_M);
        }
        return points.build(() -> ShapePolyLine.of(xy));
    }

    private static RailwayTrack track(Node n, RailwayNetwork net) {
        String id = n.text();
        try {
            return net.track(id);
        } catch (IllegalArgumentException e) {
            throw n.error("no track \"%s\" in this network", id);
        }
    }

    private static double offsetOn(Node n, RailwayTrack track, String what) {
        double d = n.number();
        if (!(d >= 0.0 && d <= track.length())) {
            throw n.error("%s at %s m is off track \"%s\", which is %s m long (0 … %s m)", what, d, track.id(),
                    track.length(), track.length());
        }
        return d;
    }

    /** Which trains a track of a passing place is meant for, when dispatching chooses among its tracks. */
    private static TrackUse use(Node n, String trackId) {
        String u = n.text();
        switch (u) {
            case "through":
                return TrackUse.THROUGH;
            case "stopping":
                return TrackUse.STOPPING;
            default:
                throw n.error("track \"%s\": expected \"through\" (the main track, for trains running through) or"
                        + " \"stopping\" (a platform track, taken last by trains running through), found \"%s\"",
                        trackId, u);
        }
    }

    static Direction direction(Node n) {
        return n.oneOf("forward", "backward").equals("forward") ? Direction.FORWARD : Direction.BACKWARD;
    }

    private static TrackEndpoint end(Node n, RailwayNetwork net) {
        n.object().allowOnly("track", "end");
        RailwayTrack t = track(n.get("track"), net);
        return n.get("end").oneOf("start", "end").equals("start") ? t.start() : t.end();
    }

    private static RailwaySwitch railwaySwitch(Node s, RailwayNetwork net) {
        s.object();
        String kind = s.get("kind").oneOf(KINDS);
        String id = id(s.get("id"));
        switch (kind) {
            case "joint": {
                s.allowOnly("id", "kind", "ends");
                List<Node> ends = s.get("ends").elements();
                if (ends.size() != 2) {
                    throw s.get("ends").error("a joint joins exactly 2 track ends, found %d (a turnout has a toe and"
                            + " branches)", ends.size());
                }
                TrackEndpoint a = end(ends.get(0), net);
                TrackEndpoint b = end(ends.get(1), net);
                return s.get("ends").build(() -> RailwaySwitch.joint(id, a, b));
            }
            case "turnout": {
                s.allowOnly("id", "kind", "toe", "branches");
                TrackEndpoint toe = end(s.get("toe"), net);
                List<Node> bn = s.get("branches").elements(0, MAX_PLATFORMS);
                if (bn.size() < 2) {
                    throw s.get("branches").error("a turnout needs two or more branches besides its toe, found %d",
                            bn.size());
                }
                TrackEndpoint[] branches = new TrackEndpoint[bn.size()];
                for (int i = 0; i < branches.length; i++) {
                    branches[i] = end(bn.get(i), net);
                }
                return s.get("branches").build(() -> RailwaySwitch.turnout(id, toe, branches));
            }
            default: {
                s.allowOnly("id", "kind", "a1", "b1", "a2", "b2");
                TrackEndpoint a1 = end(s.get("a1"), net);
                TrackEndpoint b1 = end(s.get("b1"), net);
                TrackEndpoint a2 = end(s.get("a2"), net);
                TrackEndpoint b2 = end(s.get("b2"), net);
                return s.build(() -> kind.equals("crossing") ? RailwaySwitch.crossing(id, a1, b1, a2, b2)
                        : kind.equals("single-slip") ? RailwaySwitch.singleSlip(id, a1, b1, a2, b2)
                        : RailwaySwitch.doubleSlip(id, a1, b1, a2, b2));
            }
        }
    }

    private static void addSwitch(Node s, RailwayNetwork net, RailwaySwitch sw) {
        for (TrackEndpoint e : sw.endpoints()) {
            net.switchAt(e).ifPresent(other -> {
                throw s.error("switch \"%s\" joins the %s of track \"%s\", which switch \"%s\" joins already (a track"
                        + " end belongs to one switch)", sw.id(), e.end().name().toLowerCase(Locale.ROOT), e.track().id(),
                        other.id());
            });
        }
        s.build(() -> net.addSwitch(sw));
    }

    private static void features(Node f, RailwayTrack track, Infrastructure.Builder b) {
        f.object().allowOnly("curveRadiusM", "gradientPermille", "tunnel", "speedLimitKmh");
        int radius = 0;
        if (f.has("curveRadiusM")) {
            Node r = f.get("curveRadiusM");
            double d = r.within(PhysicalRange.CURVE_RADIUS_M);
            if (d != Math.rint(d)) {
                throw r.error("must be a whole number of metres (TrainDynamics.addArc takes an int), was %s", d);
            }
            r.build(() -> {
                RocklCurveResistance.standardGauge().checkRadius(d);
                return d;
            });
            radius = (int) d;
        }
        double gradient = f.has("gradientPermille") ? f.get("gradientPermille").within(PhysicalRange.GRADIENT_PERMILLE)
                : 0.0;
        TunnelType tunnel = TunnelType.NONE;
        if (f.has("tunnel")) {
            String t = f.get("tunnel").oneOf(TUNNELS);
            tunnel = t.equals("none") ? TunnelType.NONE : t.equals("single-track") ? TunnelType.SINGLE_TRACK
                    : TunnelType.DOUBLE_TRACK;
        }
        double limit = f.has("speedLimitKmh") ? f.get("speedLimitKmh").within(PhysicalRange.SPEED_LIMIT_KMH) : Double.NaN;
        b.features(track, radius, gradient, tunnel, limit);
    }
}
