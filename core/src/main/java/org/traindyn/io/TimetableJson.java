package org.traindyn.io;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.traindyn.TrainCharacteristics;
import org.traindyn.network.Direction;
import org.traindyn.network.NoRouteException;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackPosition;
import org.traindyn.network.TrackRoute;
import org.traindyn.operations.DelayDistribution;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Perturbation;
import org.traindyn.operations.Platform;
import org.traindyn.operations.Station;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetablePoint;
import org.traindyn.operations.TimetableTrain;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TractiveEffort;

/**
 * Our timetable format, {@code "format": "traindyn-timetable/1"} (docs/formats.md, "Timetable file"; JSON Schema
 * {@code traindyn-timetable-1.schema.json} beside this class), read against the network it runs on: train
 * types with their train files (any format {@link DataFiles#readTrain} reads, relative to the timetable's
 * directory), performance factors and priorities, perturbations, and per train its priority, its entry, its path
 * of stops and passes with planned times and minimum dwells, and its exit. Each train's way is found here, so that
 * a path that cannot be run (a platform off its way, a train too long for a platform, times out of order) is refused
 * before any run, with the file, the field and the reason.
 */
public final class TimetableJson {

    /** The value of {@code format} that marks a timetable file. */
    public static final String FORMAT = "traindyn-timetable/1";
    /** Planned times lie within two days of model time 0 (a day's timetable and trains running past midnight). */
    static final PhysicalRange TIME_S = PhysicalRange.of("s", 0.0, 172_800.0);
    /** The calculation period, as the case study's scenario allows. */
    static final PhysicalRange PERIOD_S = PhysicalRange.of("s", 0.1, 60.0);
    /** A performance factor scales the tractive effort: a tenth to twice the train file's. */
    static final PhysicalRange PERFORMANCE = PhysicalRange.of("", 0.1, 2.0);
    /** The most trains of a timetable, and points of a path. */
    static final int MAX_TRAINS = 100_000;

    private static final Pattern CLOCK = Pattern.compile("(\\d{1,2}):(\\d{2})(?::(\\d{2}(?:\\.\\d{1,3})?))?");

    private TimetableJson() {
    }

    /**
     * Reads a timetable file against its network.
     *
     * @param file a JSON file in our timetable format
     * @param infrastructure the network it runs on
     * @return the timetable
     * @throws DataFormatException naming file, field and reason for any bad input (a train file's own errors
     *         are named with the field that names it)
     */
    public static Timetable read(Path file, Infrastructure infrastructure) {
        return read(file, TreeFiles.parseJson(file), infrastructure);
    }

    static Timetable read(Path file, JsonNode tree, Infrastructure infra) {
        Node root = Node.root(file, tree).object();
        NetworkJson.checkFormat(root, FORMAT);
        root.allowOnly("format", "name", "description", "seed", "calculationPeriodS", "trajectoryPeriodS", "endTime",
                "trainTypes", "perturbations", "trains");
        String name = root.has("name") ? root.get("name").text() : String.valueOf(file.getFileName());
        long seed = root.has("seed") ? integer(root.get("seed")) : 1L;
        double period = root.has("calculationPeriodS") ? root.get("calculationPeriodS").within(PERIOD_S) : 1.0;
        double trajectory = period;
        if (root.has("trajectoryPeriodS")) {
            Node n = root.get("trajectoryPeriodS");
            trajectory = n.within(PhysicalRange.of("s", 0.1, 3600.0));
            double k = trajectory / period;
            if (Math.abs(k - Math.rint(k)) > 1e-9 || k < 1.0 - 1e-9) {
                throw n.error("must be a whole multiple of calculationPeriodS (%s s), was %s s", period, trajectory);
            }
        }
        Path dir = file.toAbsolutePath().getParent();
        Map<String, Type> types = new HashMap<>();
        if (root.has("trainTypes")) {
            for (Node t : root.get("trainTypes").elements(0, MAX_TRAINS)) {
                t.object().allowOnly("id", "trainFile", "performanceFactor", "priority", "description");
                String id = t.get("id").text();
                if (types.containsKey(id)) {
                    throw t.get("id").error("train type \"%s\" is given twice", id);
                }
                double factor = t.has("performanceFactor") ? t.get("performanceFactor").within(PERFORMANCE) : 1.0;
                int priority = t.has("priority") ? priority(t.get("priority")) : 0;
                TrainCharacteristics tc = trainFile(t.get("trainFile"), dir);
                types.put(id, new Type(id, factor == 1.0 ? tc : t.get("performanceFactor").build(() -> scaled(tc, factor)),
                        priority));
            }
        }
        Perturbation entry = null;
        Perturbation dwell = null;
        if (root.has("perturbations")) {
            Node p = root.get("perturbations").object().allowing("entryDelay", "dwellExtension");
            if (p.has("entryDelay")) {
                entry = perturbation(p.get("entryDelay"), types, infra, false);
            }
            if (p.has("dwellExtension")) {
                dwell = perturbation(p.get("dwellExtension"), types, infra, true);
            }
        }
        List<TimetableTrain> trains = new ArrayList<>();
        Set<String> ids = new HashSet<>();
        Map<String, TrainCharacteristics> files = new HashMap<>();
        double latest = 0.0;
        for (Node t : root.get("trains").elements(1, MAX_TRAINS)) {
            TimetableTrain tt = train(t, types, files, dir, infra);
            if (!ids.add(tt.id())) {
                throw t.get("id").error("train \"%s\" is given twice", tt.id());
            }
            trains.add(tt);
            latest = Math.max(latest, latestTime(tt));
        }
        // Without an end given, a run goes on four hours past the last planned time: enough for any delay that
        // a timetable still runs with, and a bound on a run whose trains can never all leave.
        double end = root.has("endTime") ? time(root.get("endTime")) : latest + 4 * 3600.0;
        if (end < latest) {
            throw root.get("endTime").error("is %s, before the last planned time %s", clock(end), clock(latest));
        }
        double endS = end;
        double trajectoryS = trajectory;
        Perturbation e = entry;
        Perturbation d = dwell;
        return root.build(() -> new Timetable(name, infra, trains, e, d, period, trajectoryS, endS, seed));
    }

    private static double latestTime(TimetableTrain t) {
        double latest = t.plannedEntryS();
        for (TimetablePoint p : t.points()) {
            latest = Math.max(latest, p.plannedDepartureS());
        }
        return Double.isNaN(t.plannedExitS()) ? latest : Math.max(latest, t.plannedExitS());
    }

    /** A train type: its characteristics with the performance factor applied, and its trains' priority. */
    private static final class Type {
        final String id;
        final TrainCharacteristics characteristics;
        final int priority;

        Type(String id, TrainCharacteristics characteristics, int priority) {
            this.id = id;
            this.characteristics = characteristics;
            this.priority = priority;
        }
    }

    /** A priority: a whole number, higher goes first when dispatching orders trains by priorities. */
    private static int priority(Node n) {
        return (int) integer(n, TimetableTrain.MIN_PRIORITY, TimetableTrain.MAX_PRIORITY);
    }

    private static TrainCharacteristics trainFile(Node n, Path dir) {
        String name = n.text();
        if (name.isBlank()) {
            throw n.error("must name a train file");
        }
        Path p;
        try {
            p = dir.resolve(name).normalize();
        } catch (java.nio.file.InvalidPathException e) {
            throw n.error("\"%s\" is no valid file name: %s", name, e.getReason());
        }
        try {
            return DataFiles.readTrain(p);
        } catch (DataFormatException e) {
            throw n.error("cannot use the train file: %s", e.getMessage());
        }
    }

    /** The same train with its tractive effort scaled: a weaker or stronger train of the type. */
    static TrainCharacteristics scaled(TrainCharacteristics tc, double factor) {
        TractiveEffort base = tc.tractiveEffort();
        TractiveEffort effort;
        if (base instanceof TabulatedTractiveEffort) {
            TabulatedTractiveEffort t = (TabulatedTractiveEffort) base;
            double[] f = t.forcesN();
            for (int i = 0; i < f.length; i++) {
                f[i] *= factor;
            }
            effort = TabulatedTractiveEffort.ofMpsNewtons(t.speedsMps(), f);
        } else {
            effort = v -> factor * base.maxForceN(v);
        }
        TrainCharacteristics.Builder b = TrainCharacteristics.builder(tc.name());
        tc.vehicles().forEach(b::vehicle);
        return b.tractiveEffort(effort).resistance(tc.vehicleResistance()).braking(tc.braking())
                .maxSpeed(tc.maxSpeed()).rotatingMassFactor(tc.rotatingMassFactor()).lengthM(tc.lengthM()).build();
    }

    private static Perturbation perturbation(Node n, Map<String, Type> types, Infrastructure infra, boolean dwell) {
        if (dwell) {
            n.object().allowOnly("share", "distribution", "trainTypes", "stations");
        } else {
            n.object().allowOnly("share", "distribution", "trainTypes");
        }
        double share = n.has("share") ? n.get("share").within(PhysicalRange.of("", 0.0, 1.0)) : 1.0;
        DelayDistribution d = distribution(n.get("distribution"));
        Set<String> forTypes = new LinkedHashSet<>();
        if (n.has("trainTypes")) {
            for (Node t : n.get("trainTypes").elements(0, MAX_TRAINS)) {
                String id = t.text();
                if (!types.containsKey(id)) {
                    throw t.error("no train type \"%s\" in trainTypes", id);
                }
                forTypes.add(id);
            }
        }
        Set<String> stations = new LinkedHashSet<>();
        if (n.has("stations")) {
            for (Node s : n.get("stations").elements(0, MAX_TRAINS)) {
                String id = s.text();
                if (infra.station(id).isEmpty()) {
                    throw s.error("no station \"%s\" in the network", id);
                }
                stations.add(id);
            }
        }
        return new Perturbation(share, d, forTypes, stations);
    }

    private static DelayDistribution distribution(Node n) {
        n.object();
        String type = n.get("type").oneOf("exponential", "log-normal", "empirical", "uniform", "fixed");
        switch (type) {
            case "exponential":
                n.allowOnly("type", "meanS");
                return n.get("meanS").build(() -> DelayDistribution.exponential(n.get("meanS").number()));
            case "log-normal":
                n.allowOnly("type", "scale", "shape");
                double scale = n.get("scale").number();
                return n.get("shape").build(() -> DelayDistribution.logNormal(scale, n.get("shape").number()));
            case "empirical": {
                n.allowOnly("type", "valuesS", "bins");
                List<Node> vs = n.get("valuesS").elements(0, 1_000_000);
                double[] values = new double[vs.size()];
                for (int i = 0; i < values.length; i++) {
                    values[i] = vs.get(i).within(PhysicalRange.of("s", 0.0, DelayDistribution.MAX_DELAY_S));
                }
                int bins = n.has("bins") ? (int) integer(n.get("bins"), 1, 1000) : Math.min(100, Math.max(1, values.length / 10));
                return n.get("valuesS").build(() -> DelayDistribution.empirical(values, bins));
            }
            case "uniform":
                n.allowOnly("type", "lowerS", "upperS");
                double lower = n.get("lowerS").number();
                return n.get("upperS").build(() -> DelayDistribution.uniform(lower, n.get("upperS").number()));
            default:
                n.allowOnly("type", "valueS");
                return n.get("valueS").build(() -> DelayDistribution.fixed(n.get("valueS").number()));
        }
    }

    private static TimetableTrain train(Node t, Map<String, Type> types, Map<String, TrainCharacteristics> files,
                                        Path base, Infrastructure infra) {
        t.object().allowOnly("id", "type", "trainFile", "priority", "entry", "path", "exit", "description");
        String id = t.get("id").text();
        if (id.isBlank()) {
            throw t.get("id").error("must not be blank");
        }
        String typeId;
        TrainCharacteristics tc;
        int typePriority = 0;
        if (t.has("type") == t.has("trainFile")) {
            throw t.error("give the train either a type (one of trainTypes) or its own trainFile, not %s",
                    t.has("type") ? "both" : "neither");
        }
        if (t.has("type")) {
            typeId = t.get("type").text();
            Type type = types.get(typeId);
            if (type == null) {
                throw t.get("type").error("no train type \"%s\" in trainTypes", typeId);
            }
            tc = type.characteristics;
            typePriority = type.priority;
        } else {
            typeId = t.get("trainFile").text();
            TrainCharacteristics known = files.get(typeId);
            tc = known != null ? known : trainFile(t.get("trainFile"), base);
            files.put(typeId, tc);
        }
        RailwayNetwork net = infra.network();
        Node en = t.get("entry").object();
        en.allowOnly("track", "offsetM", "direction", "station", "platform", "speedKmh", "time", "delayS");
        Direction dir0 = NetworkJson.direction(en.get("direction"));
        TrackPosition entry;
        if (en.has("station")) {
            if (en.has("track") || en.has("offsetM")) {
                throw en.error("give the entry either a station and platform or a track and offsetM, not both");
            }
            Platform p = platform(en, infra);
            if (!p.serves(dir0)) {
                throw en.get("platform").error("platform \"%s\" has no stop for trains running %s", p.id(),
                        dir0.name().toLowerCase(Locale.ROOT));
            }
            entry = TrackPosition.of(p.track(), p.stopOffsetM(dir0), dir0);
        } else {
            RailwayTrack track = track(en.get("track"), net);
            Node off = en.get("offsetM");
            double o = off.number();
            if (!(o >= 0.0 && o <= track.length())) {
                throw off.error("%s m is off track \"%s\", which is %s m long", o, track.id(), track.length());
            }
            entry = TrackPosition.of(track, o, dir0);
        }
        double behind = dir0 == Direction.FORWARD ? entry.offsetM() : entry.track().length() - entry.offsetM();
        if (tc.lengthM() > behind + 1e-6) {
            throw en.error("train \"%s\" (%.1f m long) does not fit on track \"%s\" behind its entry: only %.1f m of the"
                    + " track lie behind it", id, tc.lengthM(), entry.track().id(), behind);
        }
        int priority = t.has("priority") ? priority(t.get("priority")) : typePriority;
        double speed = en.has("speedKmh") ? en.get("speedKmh").within(PhysicalRange.of("km/h", 0.0, 600.0)) / 3.6 : 0.0;
        double entryS = time(en.get("time"));
        double entryDelay = en.has("delayS") ? en.get("delayS").within(PhysicalRange.DWELL_S) : 0.0;

        List<Node> path = t.get("path").elements(1, MAX_TRAINS);
        List<TimetablePoint> points = new ArrayList<>();
        List<List<RailwayTrack>> legs = new ArrayList<>();
        List<RailwayTrack> leg = new ArrayList<>();
        leg.add(entry.track());
        TrackPosition at = entry;
        double previous = entryS;
        String previousWhat = "the entry";
        for (int k = 0; k < path.size(); k++) {
            Node p = path.get(k).object();
            p.allowOnly("station", "platform", "arrival", "departure", "pass", "minDwellS", "extraDwellS");
            boolean last = k == path.size() - 1;
            Station station = station(p.get("station"), infra);
            Platform platform = platformOf(p, station);
            boolean pass = p.has("pass");
            if (pass && (p.has("arrival") || p.has("departure") || p.has("minDwellS") || p.has("extraDwellS"))) {
                throw p.get("pass").error("a pass has one time: give pass, or arrival and departure, not both");
            }
            // The way there: first to the platform track, to learn the direction the train runs on it.
            TrackRoute way;
            try {
                TrackRoute toTrack = net.findRoute(at, platform.track());
                Direction dir = toTrack.lastLeg().direction();
                if (!platform.serves(dir)) {
                    throw p.get("platform").error("platform \"%s\" of station \"%s\" has no stop for trains running %s"
                            + " on track \"%s\", as train \"%s\" does", platform.id(), station.id(),
                            dir.name().toLowerCase(Locale.ROOT), platform.track().id(), id);
                }
                way = net.findRoute(at, platform.track(), platform.stopOffsetM(dir));
            } catch (NoRouteException e) {
                throw p.get("platform").error("train \"%s\" cannot get there from %s: %s", id,
                        k == 0 ? "its entry" : "its previous point", e.getMessage());
            }
            Direction dir = way.lastLeg().direction();
            if (!pass && platform.lengthBehindStopM(dir) < tc.lengthM() - 1e-6) {
                throw p.get("platform").error("train \"%s\" (%.1f m long) does not fit on platform \"%s\": only %.1f m of"
                        + " track \"%s\" lie behind its stop", id, tc.lengthM(), platform.id(),
                        platform.lengthBehindStopM(dir), platform.track().id());
            }
            List<RailwayTrack> tracks = way.tracks();
            for (int i = 1; i < tracks.size(); i++) {
                leg.add(tracks.get(i));
            }
            double arrival;
            double departure;
            double minDwell = 0.0;
            double extra = 0.0;
            if (pass) {
                arrival = time(p.get("pass"));
                departure = arrival;
                checkOrder(p.get("pass"), arrival, previous, previousWhat);
            } else {
                arrival = time(p.get("arrival"));
                checkOrder(p.get("arrival"), arrival, previous, previousWhat);
                boolean terminates = last && !t.has("exit");
                if (terminates) {
                    if (p.has("departure")) {
                        throw p.get("departure").error("the train ends here (it has no exit): its last stop has no"
                                + " departure");
                    }
                    departure = arrival;
                } else {
                    departure = time(p.get("departure"));
                    if (departure < arrival) {
                        throw p.get("departure").error("%s is before the arrival %s", clock(departure), clock(arrival));
                    }
                }
                minDwell = p.has("minDwellS") ? p.get("minDwellS").within(PhysicalRange.DWELL_S) : 0.0;
                if (!terminates && departure - arrival < minDwell) {
                    throw p.get("minDwellS").error("%s s is longer than the planned stop, %s to %s (%s s)", minDwell,
                            clock(arrival), clock(departure), departure - arrival);
                }
                extra = p.has("extraDwellS") ? p.get("extraDwellS").within(PhysicalRange.DWELL_S) : 0.0;
            }
            points.add(new TimetablePoint(station, platform, dir, !pass, arrival, departure, minDwell, extra));
            at = TrackPosition.of(platform.track(), platform.stopOffsetM(dir), dir);
            if (!pass) {
                legs.add(leg);
                leg = new ArrayList<>();
                leg.add(platform.track());
            }
            previous = departure;
            previousWhat = (pass ? "the pass at " : "the departure from ") + station.id() + " (" + clock(departure) + ")";
            if (!pass && last && !t.has("exit")) {
                previousWhat = "the arrival at " + station.id();
            }
        }
        RailwayTrack exit = null;
        double exitS = Double.NaN;
        if (t.has("exit")) {
            Node x = t.get("exit").object().allowing("track", "time");
            exit = track(x.get("track"), net);
            try {
                TrackRoute way = net.findRoute(at, exit);
                List<RailwayTrack> tracks = way.tracks();
                for (int i = 1; i < tracks.size(); i++) {
                    leg.add(tracks.get(i));
                }
            } catch (NoRouteException e) {
                throw x.get("track").error("train \"%s\" cannot get there from its last point: %s", id, e.getMessage());
            }
            legs.add(leg);
            if (x.has("time")) {
                exitS = time(x.get("time"));
                checkOrder(x.get("time"), exitS, previous, previousWhat);
            }
        }
        RailwayTrack exitTrack = exit;
        double plannedExit = exitS;
        TrackPosition e = entry;
        TrainCharacteristics characteristics = tc;
        String type = typeId;
        return t.build(() -> new TimetableTrain(id, type, characteristics, e, speed, entryS, entryDelay, points, exitTrack,
                plannedExit, legs).withPriority(priority));
    }

    private static void checkOrder(Node n, double time, double previous, String previousWhat) {
        if (time < previous) {
            throw n.error("%s is before %s", clock(time), previousWhat.startsWith("the entry")
                    ? "the entry (" + clock(previous) + ")" : previousWhat);
        }
    }

    private static Station station(Node n, Infrastructure infra) {
        String id = n.text();
        return infra.station(id).orElseThrow(() -> n.error("no station \"%s\" in the network", id));
    }

    private static Platform platformOf(Node p, Station station) {
        if (!p.has("platform")) {
            if (station.platforms().size() == 1) {
                return station.platforms().get(0);
            }
            throw p.error("station \"%s\" has %d platforms: say which with \"platform\"", station.id(),
                    station.platforms().size());
        }
        String pid = p.get("platform").text();
        return station.platform(pid).orElseThrow(() -> p.get("platform").error("station \"%s\" has no platform \"%s\"",
                station.id(), pid));
    }

    private static Platform platform(Node en, Infrastructure infra) {
        return platformOf(en, station(en.get("station"), infra));
    }

    private static RailwayTrack track(Node n, RailwayNetwork net) {
        String id = n.text();
        try {
            return net.track(id);
        } catch (IllegalArgumentException e) {
            throw n.error("no track \"%s\" in the network", id);
        }
    }

    private static long integer(Node n) {
        double d = n.number();
        if (d != Math.rint(d) || Math.abs(d) > 9.0e15) {
            throw n.error("must be a whole number (at most 9e15 in size), was %s", n.raw());
        }
        return (long) d;
    }

    private static long integer(Node n, long min, long max) {
        long v = integer(n);
        if (v < min || v > max) {
            throw n.error("must lie between %d and %d, was %d", min, max, v);
        }
        return v;
    }

    /**
     * A planned time: seconds of model time, or a clock time "H:MM", "H:MM:SS" or "H:MM:SS.s" (0:00 being
     * model time 0; hours up to 47 for trains past midnight).
     */
    static double time(Node n) {
        double s;
        if (n.raw() != null && !isNumber(n)) {
            String text = n.text();
            Matcher m = CLOCK.matcher(text);
            if (!m.matches()) {
                throw n.error("expected seconds or a clock time H:MM[:SS], found \"%s\"", text);
            }
            int h = Integer.parseInt(m.group(1));
            int min = Integer.parseInt(m.group(2));
            double sec = m.group(3) == null ? 0.0 : Double.parseDouble(m.group(3));
            if (min > 59 || sec >= 60.0) {
                throw n.error("\"%s\" is no clock time: minutes and seconds run to 59", text);
            }
            s = h * 3600.0 + min * 60.0 + sec;
        } else {
            s = n.number();
        }
        if (!TIME_S.contains(s)) {
            throw n.error("must lie within two days of model time 0 (0 s – 172800 s, 0:00 – 47:59:59), was %s s", s);
        }
        return s;
    }

    private static boolean isNumber(Node n) {
        try {
            n.number();
            return true;
        } catch (DataFormatException e) {
            return false;
        }
    }

    /**
     * @param s model time, s
     * @return it as a clock time H:MM:SS (with tenths when not whole)
     */
    public static String clock(double s) {
        if (Double.isNaN(s)) {
            return "-";
        }
        long tenths = Math.round(s * 10.0);
        long h = tenths / 36_000;
        long m = tenths / 600 % 60;
        long sec = tenths / 10 % 60;
        long t = tenths % 10;
        return t == 0 ? String.format(Locale.ROOT, "%d:%02d:%02d", h, m, sec)
                : String.format(Locale.ROOT, "%d:%02d:%02d.%d", h, m, sec, t);
    }
}
