package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.RELATIVE_ROUNDING;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.IdentityHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.Signal;
import org.traindyn.network.TrackMarker;
import org.traindyn.network.TrackPosition;
import org.traindyn.network.TrackSection;
import org.traindyn.network.TrackSpeedLimit;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Platform;
import org.traindyn.operations.Station;

class OsrdInfraReaderTest {

    static Path synthetic(String name) {
        try {
            return Paths.get(OsrdInfraReaderTest.class.getResource("osrd/" + name).toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Our switch kind for each of OSRD's built-in switch types. */
    private static final Map<String, RailwaySwitch.Kind> KIND = Map.of("point_switch", RailwaySwitch.Kind.TURNOUT,
            "link", RailwaySwitch.Kind.JOINT, "crossing", RailwaySwitch.Kind.CROSSING,
            "single_slip_switch", RailwaySwitch.Kind.SINGLE_SLIP, "double_slip_switch", RailwaySwitch.Kind.DOUBLE_SLIP);

    /** The counts the file gives, taken with Jackson from the file itself, and the counts read, side by side. */
    @Test
    void everyReferenceInfrastructureIsReadWithTheCountsOfItsFile() throws IOException {
        StringBuilder table = new StringBuilder(String.format(Locale.ROOT,
                "%-24s %-14s %-28s %-9s %-9s %-9s %-11s %-9s %s%n", "file", "tracks", "switches by type", "signals",
                "detectors", "buffers", "speed sect.", "op. pts", "length (m)"));
        for (Path f : Reference.files("osrd/infras")) {
            JsonNode file = new ObjectMapper().readTree(f.toFile());
            Infrastructure infra = OsrdInfraReader.read(f);
            RailwayNetwork net = infra.network();
            String name = f.getFileName().toString();

            assertEquals(file.get("track_sections").size(), infra.sections().size(), name + ": track sections");
            double lengthInFile = 0.0;
            for (JsonNode t : file.get("track_sections")) {
                lengthInFile += t.get("length").asDouble();
                TrackSection s = infra.section(t.get("id").asText()).orElseThrow();
                double pieces = 0.0;
                for (RailwayTrack p : s.pieces()) {
                    pieces += p.length();
                }
                // The pieces are the section's line scaled to its length: equal to rounding.
                assertEquals(t.get("length").asDouble(), pieces, RELATIVE_ROUNDING * t.get("length").asDouble(),
                        s.toString());
            }
            double lengthRead = net.tracks().stream().mapToDouble(RailwayTrack::length).sum();
            assertEquals(lengthInFile, lengthRead, 1e-6, name + ": total length");

            Map<RailwaySwitch.Kind, Integer> kindsInFile = new TreeMap<>();
            Map<String, Integer> typesInFile = new TreeMap<>();
            for (JsonNode s : file.get("switches")) {
                kindsInFile.merge(KIND.get(s.get("switch_type").asText()), 1, Integer::sum);
                typesInFile.merge(s.get("switch_type").asText(), 1, Integer::sum);
            }
            Map<RailwaySwitch.Kind, Integer> kindsRead = new TreeMap<>();
            int joints = 0;
            for (RailwaySwitch s : net.switches()) {
                if (isPieceJoint(infra, s)) {
                    joints++;
                } else {
                    kindsRead.merge(s.kind(), 1, Integer::sum);
                }
            }
            assertEquals(kindsInFile, kindsRead, name + ": switches by kind");
            assertEquals(net.tracks().size() - infra.sections().size(), joints, name + ": one joint per cut");

            assertEquals(file.get("signals").size(), net.signals().size(), name + ": signals");
            long detectors = infra.markers().stream().filter(m -> m.kind() == TrackMarker.Kind.DETECTOR).count();
            long buffers = infra.markers().stream().filter(m -> m.kind() == TrackMarker.Kind.BUFFER_STOP).count();
            assertEquals(file.get("detectors").size(), detectors, name + ": detectors");
            assertEquals(file.get("buffer_stops").size(), buffers, name + ": buffer stops");

            int applicable = 0;
            for (JsonNode s : file.get("speed_sections")) {
                boolean onRoutes = s.hasNonNull("on_routes") && s.get("on_routes").size() > 0;
                applicable += onRoutes ? 0 : 1;
            }
            Map<TrackSpeedLimit, Boolean> limits = new IdentityHashMap<>();
            for (RailwayTrack t : net.tracks()) {
                for (TrackSpeedLimit l : t.speedLimits()) {
                    limits.put(l, true);
                }
            }
            // Each reference section applies to both directions or one, never to a mix: one limit object each.
            assertEquals(applicable, limits.size(), name + ": speed sections applied");

            int parts = 0;
            for (JsonNode op : file.get("operational_points")) {
                parts += op.get("parts").size();
            }
            assertEquals(file.get("operational_points").size(), infra.stations().size(), name + ": operational points");
            assertEquals(parts, infra.stations().stream().mapToInt(s -> s.platforms().size()).sum(), name + ": parts");

            Map<String, Double> electrifiedInFile = new TreeMap<>();
            for (JsonNode e : file.get("electrifications")) {
                for (JsonNode r : e.get("track_ranges")) {
                    electrifiedInFile.merge(e.get("voltage").asText(), r.get("end").asDouble() - r.get("begin").asDouble(),
                            Double::sum);
                }
            }
            Map<String, Double> electrifiedRead = new TreeMap<>();
            for (RailwayTrack t : net.tracks()) {
                t.electrification().ifPresent(m -> electrifiedRead.merge(m, t.length(), Double::sum));
            }
            assertEquals(electrifiedInFile.keySet(), electrifiedRead.keySet(), name + ": modes");
            for (String m : electrifiedInFile.keySet()) {
                assertEquals(electrifiedInFile.get(m), electrifiedRead.get(m), 1e-6, name + ": electrified " + m);
            }
            table.append(String.format(Locale.ROOT, "%-24s %-14s %-28s %-9s %-9s %-9s %-11s %-9s %.0f%n", name,
                    infra.sections().size() + " (" + net.tracks().size() + ")", typesInFile.toString().replace(" ", ""),
                    net.signals().size(), detectors, buffers, limits.size() + "/" + file.get("speed_sections").size(),
                    infra.stations().size(), lengthRead));
        }
        System.out.print("OSRD reference infrastructures, read (file counts asserted equal; tracks: sections (our"
                + " tracks); speed sections: applied/in file):\n" + table);
    }

    /** A joint this reader made between two pieces of one track section (its id names the cut). */
    private static boolean isPieceJoint(Infrastructure infra, RailwaySwitch s) {
        if (s.kind() != RailwaySwitch.Kind.JOINT || !s.id().endsWith(" joint")) {
            return false;
        }
        for (TrackSection sec : infra.sections()) {
            if (sec.pieces().contains(s.endpoints().get(0).track()) && sec.pieces().contains(s.endpoints().get(1).track())) {
                return true;
            }
        }
        return false;
    }

    // ----------------------------------------------------------------------- a synthetic file, every value checked

    private static Infrastructure syntheticInfra() {
        return OsrdInfraReader.read(synthetic("synthetic_infra.json"));
    }

    @Test
    void aTrackIsCutWhereItsSlopeCurveLimitOrElectrificationChanges() {
        Infrastructure infra = syntheticInfra();
        TrackSection a = infra.section("A").orElseThrow();
        // Cuts: slope 500–1000, curve 1200–1500, electrification ends at 1000; the speed sections cover it all.
        assertEquals(5, a.pieces().size());
        double[] starts = {0, 500, 1000, 1200, 1500};
        double[] gradients = {0, 5, 0, 0, 0};
        int[] radii = {0, 0, 0, 3000, 0};
        String[] modes = {"25000V", "25000V", null, null, null};
        for (int i = 0; i < starts.length; i++) {
            RailwayTrack p = a.pieces().get(i);
            assertEquals(starts[i], a.startM(i), 0.0);
            assertEquals("A@" + (int) starts[i], p.id());
            double end = i + 1 < starts.length ? starts[i + 1] : 2000.0;
            // A's line is drawn to scale along x from (1000, 0): each piece from x = 1000 + start to 1000 + end.
            assertEquals(end - starts[i], p.length(), 0.0, p.id());
            assertEquals(1000.0 + starts[i], p.shape().point(0).x(), 0.0);
            assertEquals(1000.0 + end, p.shape().point(p.shape().pointCount() - 1).x(), 0.0);
            double[] f = infra.featuresOf(p);
            assertEquals(radii[i], f[0], 0.0, p.id() + " radius (OSRD's -3000 m: a curve the other way)");
            assertEquals(gradients[i], f[1], 0.0, p.id() + " gradient");
            assertEquals(modes[i], p.electrification().orElse(null), p.id());
            // S_line: 40 m/s, 25 m/s for FRET; S_route (on_routes) is not applied.
            assertEquals(40.0, p.speedLimitMps(Direction.FORWARD, null), EXACT);
            assertEquals(25.0, p.speedLimitMps(Direction.BACKWARD, "FRET"), EXACT);
            assertEquals(40.0, p.speedLimitMps(Direction.FORWARD, "OTHER"), EXACT);
        }
        // The pieces are joined end to end.
        RailwayNetwork net = infra.network();
        for (int i = 1; i < a.pieces().size(); i++) {
            RailwaySwitch j = net.switchAt(a.pieces().get(i).start()).orElseThrow();
            assertEquals(RailwaySwitch.Kind.JOINT, j.kind());
            assertTrue(j.connects(a.pieces().get(i - 1).end(), a.pieces().get(i).start()));
        }
    }

    @Test
    void aLineNotDrawnToScaleIsScaledAboutTheMiddleOfItsChordToTheSectionsLength() {
        Infrastructure infra = syntheticInfra();
        // B is drawn (3000,0) (4000,0) (4000,1000), 2000 m, for 1500 m: scaled by 0.75 about (3500, 500).
        TrackSection b = infra.section("B").orElseThrow();
        assertEquals(3, b.pieces().size(), "cut at 500 and 1000 by the one-way limit S_curve_up");
        RailwayTrack first = b.pieces().get(0);
        assertEquals(3125.0, first.shape().point(0).x(), POSITION_ROUNDING_M);
        assertEquals(125.0, first.shape().point(0).y(), POSITION_ROUNDING_M);
        // 500 m along: 3125 + 500 on the first leg (750 m long in the plan).
        assertEquals(3625.0, first.shape().point(1).x(), POSITION_ROUNDING_M);
        RailwayTrack last = b.pieces().get(2);
        assertEquals(3875.0, last.shape().point(last.shape().pointCount() - 1).x(), POSITION_ROUNDING_M);
        assertEquals(875.0, last.shape().point(last.shape().pointCount() - 1).y(), POSITION_ROUNDING_M);
        assertEquals(3875.0, last.shape().point(0).x(), POSITION_ROUNDING_M, "B@1000 starts 250 m up the second leg");
        assertEquals(375.0, last.shape().point(0).y(), POSITION_ROUNDING_M);
        // S_curve_up: 20 m/s on B 500–1000 for trains running START_TO_STOP only.
        RailwayTrack mid = b.pieces().get(1);
        assertEquals(20.0, mid.speedLimitMps(Direction.FORWARD, null), EXACT);
        assertEquals(20.0, mid.speedLimitMps(Direction.FORWARD, "FRET"), EXACT);
        assertEquals(40.0, mid.speedLimitMps(Direction.BACKWARD, null), EXACT);
        assertEquals(25.0, mid.speedLimitMps(Direction.BACKWARD, "FRET"), EXACT);
        assertEquals(Double.POSITIVE_INFINITY, infra.section("C").orElseThrow().pieces().get(0)
                .speedLimitMps(Direction.FORWARD, null));
    }

    @Test
    void geographicCoordinatesAreProjectedAboutTheMeanLatitude() {
        // small_infra's TA0: (-0.4, 49.5) to (-0.365, 49.5), 2000 m long. All its points and the others' lie near
        // 49.5°: the projection is x = R·cos(φ0)·λ. Its chord is along x, so the scaled line keeps y and the
        // middle of the chord, and has the section's length.
        Infrastructure infra = OsrdInfraReader.read(Reference.file("osrd/infras/small_infra.json"));
        RailwayTrack ta0 = infra.section("TA0").orElseThrow().pieces().get(0);
        ShapePolyLine s = ta0.shape();
        assertEquals(2, s.pointCount());
        assertEquals(2000.0, s.length(), POSITION_ROUNDING_M);
        assertEquals(s.point(0).y(), s.point(1).y(), 0.0);
        assertEquals(Math.toRadians(49.5) * OsrdTrackSections.EARTH_RADIUS_M, s.point(0).y(), 1e-6);
        JsonNode tree = TreeFiles.parseJson(Reference.file("osrd/infras/small_infra.json"));
        double sum = 0;
        int n = 0;
        for (JsonNode t : tree.get("track_sections")) {
            for (JsonNode c : t.get("geo").get("coordinates")) {
                sum += c.get(1).asDouble();
                n++;
            }
        }
        double k = OsrdTrackSections.EARTH_RADIUS_M * Math.cos(Math.toRadians(sum / n)) * Math.PI / 180.0;
        double middle = k * (-0.4 + -0.365) / 2.0;
        assertEquals(middle, 0.5 * (s.point(0).x() + s.point(1).x()), 1e-6);
        assertEquals(middle - 1000.0, s.point(0).x(), 1e-6);
    }

    @Test
    void switchTypesBecomeOurKindsWithTheirLegs() {
        RailwayNetwork net = syntheticInfra().network();
        RailwaySwitch p1 = net.railwaySwitch("P1");
        assertEquals(RailwaySwitch.Kind.TURNOUT, p1.kind());
        RailwayTrack aEnd = net.track("A@1500");
        assertTrue(p1.connects(aEnd.end(), net.track("B@0").start()));
        assertTrue(p1.connects(aEnd.end(), net.track("C").start()));
        assertFalse(p1.connects(net.track("B@0").start(), net.track("C").start()));
        assertEquals(RailwaySwitch.Kind.JOINT, net.railwaySwitch("L1").kind());
        RailwaySwitch y = net.railwaySwitch("Y1");
        assertEquals(RailwaySwitch.Kind.TURNOUT, y.kind(), "the extended type y_switch: T to L or R");
        assertEquals(net.track("J").end(), y.endpoints().get(0), "its toe is port T");
        RailwaySwitch x = net.railwaySwitch("XC");
        assertEquals(RailwaySwitch.Kind.CROSSING, x.kind());
        assertTrue(x.connects(net.track("X1").end(), net.track("X2").start()));
        assertFalse(x.connects(net.track("X1").end(), net.track("X4").start()));
        RailwaySwitch d = net.railwaySwitch("DS");
        assertEquals(RailwaySwitch.Kind.DOUBLE_SLIP, d.kind());
        for (String[] leg : new String[][] {{"D1", "D2"}, {"D1", "D4"}, {"D3", "D2"}, {"D3", "D4"}}) {
            assertTrue(d.connects(net.track(leg[0]).end(), net.track(leg[1]).start()), String.join("-", leg));
        }
        assertFalse(d.connects(net.track("D1").end(), net.track("D3").end()));
        RailwaySwitch s = net.railwaySwitch("SS");
        assertEquals(RailwaySwitch.Kind.SINGLE_SLIP, s.kind());
        assertTrue(s.connects(net.track("S1").end(), net.track("S2").start()));
        assertTrue(s.connects(net.track("S3").end(), net.track("S4").start()));
        assertTrue(s.connects(net.track("S1").end(), net.track("S4").start()), "OSRD's A1_B2");
        assertFalse(s.connects(net.track("S3").end(), net.track("S2").start()));
    }

    @Test
    void signalsMarkersAndOperationalPointsStandOnThePieceAtTheirPosition() {
        Infrastructure infra = syntheticInfra();
        RailwayNetwork net = infra.network();
        Signal sa = net.signal("SA");
        assertEquals("A@1500", sa.track().id());
        assertEquals(300.0, sa.offsetM(), POSITION_ROUNDING_M);
        assertEquals(Direction.FORWARD, sa.direction());
        // SB at B 1000 m, where two pieces meet, for trains running STOP_TO_START: on the piece they run along
        // to reach it, B@1000 (at its START).
        Signal sb = net.signal("SB");
        assertEquals("B@1000", sb.track().id());
        assertEquals(0.0, sb.offsetM(), POSITION_ROUNDING_M);
        assertEquals(Direction.BACKWARD, sb.direction());
        assertEquals(4, infra.markers().size());
        TrackMarker da = infra.markers().stream().filter(m -> m.id().equals("dA")).findFirst().orElseThrow();
        assertEquals(TrackMarker.Kind.DETECTOR, da.kind());
        assertEquals("A@1500", da.track().id());
        assertEquals(350.0, da.offsetM(), POSITION_ROUNDING_M);

        Station alpha = infra.station("Alpha").orElseThrow();
        assertEquals("Alpha town", alpha.name());
        assertEquals(Map.of("uic", "11", "trigram", "ALP", "ch", "BV"), alpha.codes());
        Platform p = alpha.platforms().get(0);
        assertEquals("A", p.id());
        assertEquals("A@0", p.track().id());
        assertEquals(300.0, p.stopOffsetM(Direction.FORWARD), POSITION_ROUNDING_M);
        assertEquals(300.0, p.stopOffsetM(Direction.BACKWARD), POSITION_ROUNDING_M);
        // The chainage: east of the westernmost point of the drawing, A's start at x = 1000.
        assertEquals(300.0, alpha.chainageM(), POSITION_ROUNDING_M);
        Station beta = infra.station("Beta").orElseThrow();
        assertEquals(2, beta.platforms().size());
        assertEquals("B@1000", beta.platforms().get(0).track().id());
        assertEquals(200.0, beta.platforms().get(0).stopOffsetM(Direction.FORWARD), POSITION_ROUNDING_M);

        TrackSection b = infra.section("B").orElseThrow();
        TrackPosition fwd = b.positionAt(500.0, Direction.FORWARD);
        assertEquals("B@0", fwd.track().id());
        assertEquals(500.0, fwd.offsetM(), POSITION_ROUNDING_M);
        TrackPosition bwd = b.positionAt(500.0, Direction.BACKWARD);
        assertEquals("B@500", bwd.track().id());
        assertEquals(0.0, bwd.offsetM(), 0.0);
    }
}
