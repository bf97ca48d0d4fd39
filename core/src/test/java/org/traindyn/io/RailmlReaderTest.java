package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;

import java.net.URISyntaxException;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.Signal;
import org.traindyn.network.TrackPosition;
import org.traindyn.network.TrackRoute;
import org.traindyn.operations.GradientSection;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.NetworkPath;
import org.traindyn.operations.Platform;
import org.traindyn.operations.SpeedSection;
import org.traindyn.operations.Station;
import org.traindyn.runtime.Route;
import org.w3c.dom.Document;
import org.w3c.dom.Element;

/**
 * The railML readers: the counts read from every reference file against the elements the file holds
 * (counted here with the JDK's own XML parser, independently of ours), the counts known for the Norwegian and
 * Finnish files, a small synthetic network in railML 3.2 and the same in 2.4 read exactly, and the Finnish
 * export's defects refused, or repaired with recovery.
 */
class RailmlReaderTest {

    /** railML kinds and the element names that are counted for them, for 3.x and 2.x files. */
    private static final Map<String, String[]> KINDS_3 = new LinkedHashMap<>();
    private static final Map<String, String[]> KINDS_2 = new LinkedHashMap<>();

    static {
        KINDS_3.put("net elements", new String[] {"netElement"});
        KINDS_3.put("net relations", new String[] {"netRelation"});
        KINDS_3.put("switches", new String[] {"switchIS"});
        KINDS_3.put("signals", new String[] {"signalIS"});
        KINDS_3.put("speed sections", new String[] {"speedSection"});
        KINDS_3.put("gradient curves", new String[] {"gradientCurve"});
        KINDS_3.put("operational points", new String[] {"operationalPoint"});
        KINDS_3.put("platform edges", new String[] {"platformEdge"});
        KINDS_3.put("routes", new String[] {"route"});
        KINDS_2.put("tracks", new String[] {"track"});
        KINDS_2.put("switches", new String[] {"switch", "crossing"});
        KINDS_2.put("signals", new String[] {"signal"});
        KINDS_2.put("speed changes", new String[] {"speedChange"});
        KINDS_2.put("gradient changes", new String[] {"gradientChange"});
        KINDS_2.put("operation control points", new String[] {"ocp"});
        KINDS_2.put("platform edges", new String[] {"platformEdge"});
        KINDS_2.put("stop posts", new String[] {"stopPost"});
    }

    static Path resource(String name) {
        try {
            return Paths.get(RailmlReaderTest.class.getResource("railml/" + name).toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    private static Infrastructure read(Path file, boolean recover, RailmlCounts[] counts) {
        return RailmlReader.read(XmlFiles.read(file), recover, counts);
    }

    /** How many elements of a local name the file holds, by the JDK's DOM parser (railML's namespace only). */
    private static int count(Path file, String... names) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        Document d = f.newDocumentBuilder().parse(file.toFile());
        String ns = d.getDocumentElement().getNamespaceURI();
        int n = 0;
        for (String name : names) {
            n += d.getElementsByTagNameNS(ns == null ? "" : ns, name).getLength();
        }
        return n;
    }

    @ParameterizedTest
    @ValueSource(strings = {"norway-simplest-example-3.2.xml", "norway-simple-example-rtc-3.2.xml",
        "norway-simplest-example-2.4.xml", "norway-simple-example-rtc-2.4.xml", "finland-track-007-km28-47-2.2.xml"})
    void countsReadFromEachReferenceFileAreTheElementsItHolds(String name) throws Exception {
        Path file = Reference.file("railml/" + name);
        RailmlCounts[] c = new RailmlCounts[1];
        Infrastructure infra = read(file, name.startsWith("finland"), c);
        boolean v3 = name.endsWith("3.2.xml");
        List<String> lines = new ArrayList<>();
        for (Map.Entry<String, String[]> k : (v3 ? KINDS_3 : KINDS_2).entrySet()) {
            int inFile = count(file, k.getValue());
            assertEquals(inFile, c[0].inFile(k.getKey()), name + ": " + k.getKey());
            lines.add(k.getKey() + " " + inFile + "/" + c[0].taken(k.getKey()));
        }
        RailwayNetwork net = infra.network();
        assertEquals(c[0].taken(v3 ? "net elements" : "tracks"), net.tracks().size(), name + ": tracks");
        assertEquals(c[0].taken("signals"), net.signals().size(), name + ": block signals");
        assertEquals(c[0].taken(v3 ? "operational points" : "operation control points"), infra.stations().size(),
                name + ": stations");
        System.out.println(name + " (in file/taken): " + String.join(", ", lines) + "; model: " + net.tracks().size()
                + " tracks, " + net.switches().size() + " switches " + kinds(net) + ", " + net.signals().size()
                + " block signals, " + infra.speedSections().size() + " speed sections, "
                + infra.gradientSections().size() + " gradient sections, " + infra.stations().size() + " stations");
    }

    private static Map<RailwaySwitch.Kind, Integer> kinds(RailwayNetwork net) {
        Map<RailwaySwitch.Kind, Integer> k = new java.util.TreeMap<>();
        for (RailwaySwitch s : net.switches()) {
            k.merge(s.kind(), 1, Integer::sum);
        }
        return k;
    }

    @Test
    void theNorwegianAndFinnishFilesHoldTheElementsCountedInThem() {
        // Figures of issue 28: Simple Example + RTC (3.2): 14 net elements, 5 switches, 28 signals, 16 speed
        // sections, 4 gradient curves, 11 routes; the Finnish line: 19 tracks, 6 switches, 34 signals.
        RailmlCounts[] c = new RailmlCounts[1];
        Infrastructure rtc = read(Reference.file("railml/norway-simple-example-rtc-3.2.xml"), false, c);
        assertEquals(List.of(14, 5, 28, 16, 4, 11), List.of(c[0].inFile("net elements"), c[0].inFile("switches"),
                c[0].inFile("signals"), c[0].inFile("speed sections"), c[0].inFile("gradient curves"),
                c[0].inFile("routes")));
        // 2 turnouts and a double slip (its two parts are named by it), 3 joints; 20 block signals, 8 stop posts
        assertEquals(Map.of(RailwaySwitch.Kind.TURNOUT, 2, RailwaySwitch.Kind.DOUBLE_SLIP, 1, RailwaySwitch.Kind.JOINT, 3),
                kinds(rtc.network()));
        assertEquals(20, rtc.network().signals().size());
        Infrastructure rtc24 = read(Reference.file("railml/norway-simple-example-rtc-2.4.xml"), false, c);
        assertEquals(Map.of(RailwaySwitch.Kind.TURNOUT, 2, RailwaySwitch.Kind.DOUBLE_SLIP, 1, RailwaySwitch.Kind.JOINT, 2),
                kinds(rtc24.network()), "the same station in railML 2.4, where ne_7 and ne_133 are one track");
        Infrastructure fin = read(Reference.file("railml/finland-track-007-km28-47-2.2.xml"), true, c);
        assertEquals(List.of(19, 6, 34), List.of(c[0].inFile("tracks"), c[0].inFile("switches"), c[0].inFile("signals")));
        assertEquals(Map.of(RailwaySwitch.Kind.JOINT, 18), kinds(fin.network()), "one line of 19 tracks");
        assertEquals(24, fin.network().signals().size(), "main and combined signals; the 10 distant ones are no block"
                + " signals");
    }

    @Test
    void theFinnishExportIsRefusedAsItIsAndReadWithRecovery() {
        Path file = Reference.file("railml/finland-track-007-km28-47-2.2.xml");
        DataFormatException e = assertThrows(DataFormatException.class, () -> DataFiles.readInfrastructure(file));
        assertEquals("/railml/infrastructure[@id='infra_007_28-47']/trackGroups/line[@id='line_007_28_47']"
                + "/trackRef[@id='x.x.xxx.LIVI.INFRA.41.1000283158071']/@id", e.field());
        assertTrue(e.reason().startsWith("id \"x.x.xxx.LIVI.INFRA.41.1000283158071\" is given twice: <track> on line 53"),
                e.reason());
        Infrastructure infra = DataFiles.recoverInfrastructure(file);
        RailwayNetwork net = infra.network();
        TrackRoute line = net.findRoute(TrackPosition.of(net.tracks().get(0), 0.0, Direction.FORWARD),
                net.tracks().get(18));
        // 19 tracks of 1000 m, but for 007-32 (1003 m) and 007-43 (1002 m): trackEnd pos − trackBegin pos
        assertEquals(19_005.0, line.length(), POSITION_ROUNDING_M);
        String notes = String.join("\n", infra.notes());
        assertTrue(notes.contains("19 <trackRef> elements give the track they refer to as their own id"), notes);
        assertTrue(notes.contains("tbc_40 with tec_38"), notes);
        assertTrue(notes.contains("16 elements stand beyond the end of the track"), notes);
        // E544 is given at pos 1084 of 007-41 (40,003 … 41,003 m), absPos 41,087: 84 m into 007-42
        Signal e544 = net.signal("x.x.xxx.LIVI.INFRA.14.222588");
        assertEquals("x.x.xxx.LIVI.INFRA.41.1000423158071", e544.track().id());
        assertEquals(84.0, e544.offsetM(), POSITION_ROUNDING_M);
    }

    @Test
    void aSmallRailml3NetworkIsReadExactly() {
        Infrastructure infra = DataFiles.readInfrastructure(resource("small-3.2.xml"));
        RailwayNetwork net = infra.network();
        assertEquals(List.of("ne_a", "ne_b", "ne_c", "ne_d"), ids(net.tracks()));
        for (double[] l : new double[][] {{0, 1000}, {1, 500}, {2, 400}, {3, 300}}) {
            assertEquals(l[1], net.tracks().get((int) l[0]).length(), POSITION_ROUNDING_M);
        }
        // The drawing is scaled by 10 (every part is drawn 1/10 of its length), so no third coordinate is needed.
        ShapePolyLine c = net.track("ne_c").shape();
        assertEquals(List.of(ShapePolyLine.Point.of(1000, 0, 0), ShapePolyLine.Point.of(1060, -80, 0),
                ShapePolyLine.Point.of(1360, -80, 0)), c.points());
        RailwaySwitch sw = net.railwaySwitch("sw1");
        assertEquals(RailwaySwitch.Kind.TURNOUT, sw.kind());
        assertEquals(List.of(net.track("ne_a").end(), net.track("ne_b").start(), net.track("ne_c").start()),
                sw.endpoints());
        assertEquals(RailwaySwitch.Kind.JOINT, net.railwaySwitch("nr_bd").kind());
        assertEquals(List.of("signal 'sig1' (ne_a at 900.0 m, FORWARD)", "signal 'sig2' (ne_d at 250.0 m, FORWARD)",
                "signal 'sig3' (ne_b at 50.0 m, BACKWARD)"), strings(net.signals()));
        assertEquals(List.of("100.0 km/h on ne_a 0.0 … 1000.0 m", "120.0 km/h on ne_a 0.0 … 1000.0 m (spp_tilt)",
                "60.0 km/h on ne_c 0.0 … 400.0 m", "40.0 km/h on ne_b 100.0 … 200.0 m FORWARD (spp_temp)",
                "80.0 km/h on ne_b 0.0 … 500.0 m", "80.0 km/h on ne_d 0.0 … 300.0 m"), strings(infra.speedSections()));
        assertEquals(SpeedSection.Influence.RESTRICTION, infra.speedSections().get(3).influence());
        assertEquals(List.of("5.0 permille on ne_a 0.0 … 500.0 m", "-3.0 permille on ne_b 0.0 … 500.0 m"),
                strings(infra.gradientSections()));
        Station s = infra.station("op1").orElseThrow();
        assertEquals("Testby", s.name());
        assertEquals(1300.0, s.chainageM());
        Platform p = s.platforms().get(0);
        assertEquals("ple1", p.id());
        // forward: the stop post at 400 m; backward: none given, the platform's far end in that direction, 250 m
        assertEquals(400.0, p.stopOffsetM(Direction.FORWARD));
        assertEquals(250.0, p.stopOffsetM(Direction.BACKWARD));
    }

    @Test
    void theSameNetworkInRailml24GivesTheSameWayAsInRailml32() {
        Infrastructure v3 = DataFiles.readInfrastructure(resource("small-3.2.xml"));
        Infrastructure v2 = DataFiles.readInfrastructure(resource("small-2.4.xml"));
        assertEquals(List.of("tr_a", "tr_b", "tr_c", "tr_d"), ids(v2.network().tracks()));
        assertEquals(List.of(v2.network().track("tr_a").end(), v2.network().track("tr_b").start(),
                v2.network().track("tr_c").start()), v2.network().railwaySwitch("sw1").endpoints());
        // by hand from the file: A 100 km/h, +5 permille to 500 m; B 80 km/h but 40 from 100 to 200 m, -3 permille;
        // D 80 km/h (brought from B), level; signals and the platform stop on the way
        List<String> expected = List.of("0.0-500.0 100.0 5.0", "500.0-1000.0 100.0 0.0", "1000.0-1100.0 80.0 -3.0",
                "1100.0-1200.0 40.0 -3.0", "1200.0-1500.0 80.0 -3.0", "1500.0-1800.0 80.0 0.0");
        List<String> points = List.of("signal sig1 900.0", "Testby platform ple1 1400.0", "signal sig2 1750.0");
        for (Infrastructure infra : List.of(v3, v2)) {
            String p = infra == v3 ? "ne_" : "tr_";
            Route r = way(infra, p + "a", p + "d", "");
            assertEquals(expected, sections(r), infra.name());
            assertEquals(points, points(r), infra.name());
        }
        assertEquals("0.0-500.0 120.0 5.0", sections(way(v3, "ne_a", "ne_d", "spp_tilt")).get(0));
        assertEquals("0.0-500.0 120.0 5.0", sections(way(v2, "tr_a", "tr_d", "prof_tilt")).get(0));
        assertEquals(expected.subList(2, 6), sections(way(v2, "tr_a", "tr_d", "prof_tilt")).subList(2, 6),
                "the tilting profile ends at the end of A");
    }

    private static Route way(Infrastructure infra, String from, String to, String profile) {
        RailwayNetwork net = infra.network();
        TrackRoute path = net.findRoute(TrackPosition.of(net.track(from), 0.0, Direction.FORWARD), net.track(to));
        return NetworkPath.of(infra, path, profile).route("test");
    }

    private static List<String> sections(Route r) {
        List<String> out = new ArrayList<>();
        for (Route.Section s : r.sections()) {
            // km/h through m/s and back: rounded to the micrometre per hour
            out.add(s.startM() + "-" + s.endM() + " " + Math.rint(s.speedLimit().toKmh() * 1e6) / 1e6 + " "
                    + s.gradientPermille());
        }
        return out;
    }

    private static List<String> points(Route r) {
        List<String> out = new ArrayList<>();
        for (Route.PointOfInterest p : r.pointsOfInterest()) {
            out.add(p.name() + " " + p.positionM());
        }
        return out;
    }

    private static List<String> ids(List<RailwayTrack> tracks) {
        List<String> out = new ArrayList<>();
        for (RailwayTrack t : tracks) {
            out.add(t.id());
        }
        return out;
    }

    private static List<String> strings(List<?> items) {
        List<String> out = new ArrayList<>();
        for (Object o : items) {
            out.add(o.toString());
        }
        return out;
    }

    @Test
    void xmlNestedDeeperThanTheLimitIsRefused(@org.junit.jupiter.api.io.TempDir Path tmp) throws Exception {
        // XmlFiles.MAX_DEPTH = 64: railML needs about 10; a deeper file is refused before any tree is built
        Path deep = tmp.resolve("deep.xml");
        java.nio.file.Files.writeString(deep, "<railML xmlns=\"https://www.railml.org/schemas/3.2\" version=\"3.2\">"
                + "<a>".repeat(100) + "</a>".repeat(100) + "</railML>");
        DataFormatException e = assertThrows(DataFormatException.class, () -> DataFiles.readInfrastructure(deep));
        assertTrue(e.reason().startsWith("XML file refused") && e.reason().contains("Maximum Element Depth limit (64)"),
                e.reason());
    }

    @Test
    void anXmlFileOfAnotherKindIsRefusedNamingItsRoot() {
        DataFormatException e = assertThrows(DataFormatException.class,
                () -> DataFiles.readInfrastructure(resource("not-railml.xml")));
        assertEquals("/svg", e.field());
        assertTrue(e.reason().contains("not railML"), e.reason());
    }

    @Test
    void anElementIsUnusedWhenItIsOfAnotherNamespace() throws Exception {
        // small-3.2.xml holds an <x:ignored> of another namespace: it is no element of the tree
        XmlElement root = XmlFiles.read(resource("small-3.2.xml"));
        Element dom = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(resource("small-3.2.xml")
                .toFile()).getDocumentElement();
        assertEquals("railML", dom.getTagName());
        assertEquals(List.of(), root.all("infrastructure/functionalInfrastructure/ignored"));
        assertEquals("https://www.railml.org/schemas/3.2", root.namespace());
    }
}
