package org.traindyn.io;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.RocklCurveResistance;
import org.traindyn.physics.TunnelType;
import org.traindyn.runtime.Route;
import org.traindyn.units.Speed;

/**
 * Our route format, {@code "format": "traindyn-route/1"}: JSON with the unit in every field name
 * (docs/formats.md; example {@code examples/data/route.json}). Sections must follow each
 * other without gaps; curves use Röckl's standard-gauge formula. Unknown fields are refused.
 */
public final class RouteJson {

    /** The value of {@code format} that marks a route file. */
    public static final String FORMAT = "traindyn-route/1";

    private static final String[] TUNNELS = {"none", "single-track", "double-track"};

    private RouteJson() {
    }

    /**
     * Reads a route file.
     *
     * @param file a JSON file in our route format
     * @return the route
     * @throws DataFormatException naming file, field and reason for any bad input
     */
    public static Route read(Path file) {
        return read(file, TreeFiles.parse(file));
    }

    static Route read(Path file, JsonNode tree) {
        Node root = Node.root(file, tree).object();
        TrainJson.checkFormat(root, FORMAT);
        root.allowOnly("format", "name", "description", "sections", "stops", "pointsOfInterest");
        Route.Builder b = Route.builder(root.has("name") ? root.get("name").text() : "route");
        List<Node> sections = root.get("sections").elements(1, PhysicalRange.MAX_SECTIONS);
        double previousEnd = Double.NaN;
        double first = Double.NaN;
        for (Node s : sections) {
            s.object().allowOnly("startM", "endM", "speedLimitKmh", "gradientPermille", "curveRadiusM", "tunnel");
            double start = s.get("startM").within(PhysicalRange.POSITION_M);
            if (!Double.isNaN(previousEnd) && start != previousEnd) {
                throw s.get("startM").error("must equal the previous section's endM %s m (sections must be"
                        + " consecutive and sorted)", previousEnd);
            }
            double end = s.get("endM").within(PhysicalRange.POSITION_M);
            if (!(end > start)) {
                throw s.get("endM").error("must be greater than startM %s m, was %s m", start, end);
            }
            if (!PhysicalRange.SECTION_LENGTH_M.contains(end - start)) {
                throw s.get("endM").error("makes the section %s m long; a section must be %s", end - start,
                        PhysicalRange.SECTION_LENGTH_M.describe(1.0, "m"));
            }
            if (!Double.isNaN(first) && !PhysicalRange.ROUTE_LENGTH_M.contains(end - first)) {
                throw s.get("endM").error("makes the route %s m long; a route must be %s", end - first,
                        PhysicalRange.ROUTE_LENGTH_M.describe(1.0, "m"));
            }
            double limit = s.get("speedLimitKmh").within(PhysicalRange.SPEED_LIMIT_KMH);
            double gradient = s.has("gradientPermille") ? s.get("gradientPermille").within(PhysicalRange.GRADIENT_PERMILLE)
                    : 0.0;
            double radius = 0.0;
            if (s.has("curveRadiusM")) {
                Node r = s.get("curveRadiusM");
                radius = r.notNegative();
                double checked = radius;
                if (radius != 0.0) {
                    r.within(PhysicalRange.CURVE_RADIUS_M);
                    r.build(() -> {
                        RocklCurveResistance.standardGauge().checkRadius(checked);
                        return checked;
                    });
                }
            }
            TunnelType tunnel = s.has("tunnel") ? tunnel(s.get("tunnel").oneOf(TUNNELS)) : TunnelType.NONE;
            double curve = radius;
            b.section(s.build(() -> Route.Section.of(start, end, Speed.ofKmh(limit), gradient, curve, tunnel)));
            first = Double.isNaN(first) ? start : first;
            previousEnd = end;
        }
        if (root.has("stops")) {
            Map<Double, String> stopAt = new HashMap<>();
            for (Node st : root.get("stops").elements(0, PhysicalRange.MAX_STOPS)) {
                st.object().allowOnly("name", "positionM", "dwellS");
                Node p = st.get("positionM");
                double position = p.number();
                if (!(position > first && position <= previousEnd)) {
                    throw p.error("must lie in the route (%s m, %s m], was %s m", first, previousEnd, position);
                }
                String other = stopAt.put(position, st.get("name").text());
                if (other != null) {
                    throw p.error("stop \"%s\" is already at %s m (give one stop with the whole dwell)", other, position);
                }
                b.stop(st.get("name").text(), position, st.has("dwellS") ? st.get("dwellS").within(PhysicalRange.DWELL_S)
                        : 0.0);
            }
        }
        if (root.has("pointsOfInterest")) {
            for (Node p : root.get("pointsOfInterest").elements(0, PhysicalRange.MAX_POINTS_OF_INTEREST)) {
                p.object().allowOnly("name", "positionM", "measuredAt");
                String at = p.has("measuredAt") ? p.get("measuredAt").oneOf("front", "rear") : "front";
                Node position = p.get("positionM");
                if (!(position.number() >= first && position.number() <= previousEnd)) {
                    throw position.error("must lie on the route [%s m, %s m], was %s m", first, previousEnd,
                            position.number());
                }
                b.pointOfInterest(p.get("name").text(), position.number(),
                        at.equals("front") ? Route.Measure.FRONT : Route.Measure.REAR);
            }
        }
        return root.build(b::build);
    }

    private static TunnelType tunnel(String name) {
        return name.equals("none") ? TunnelType.NONE
                : name.equals("single-track") ? TunnelType.SINGLE_TRACK : TunnelType.DOUBLE_TRACK;
    }

    private static String tunnelName(TunnelType t) {
        return t.name().toLowerCase(Locale.ROOT).replace('_', '-');
    }

    /**
     * Writes a route in our format.
     *
     * @param route the route; its curves must use Röckl's standard-gauge formula
     * @param file the file, replaced if it exists
     * @throws DataFormatException when the route cannot be expressed in the format, or the file cannot be written
     */
    public static void write(Route route, Path file) {
        TreeFiles.write(toTree(route, file), file);
    }

    static ObjectNode toTree(Route route, Path file) {
        if (route.curveFormula() != RocklCurveResistance.standardGauge()) {
            throw new DataFormatException(file, "sections", "the route uses another curve formula than Röckl's"
                    + " standard-gauge one, which the format cannot express");
        }
        ObjectNode root = TreeFiles.newObject();
        root.put("format", FORMAT);
        root.put("name", route.name());
        ArrayNode sections = root.putArray("sections");
        for (Route.Section s : route.sections()) {
            ObjectNode o = sections.addObject();
            o.put("startM", s.startM());
            o.put("endM", s.endM());
            o.put("speedLimitKmh", ResistanceJson.tidy(s.speedLimit().toKmh()));
            o.put("gradientPermille", s.gradientPermille());
            o.put("curveRadiusM", s.curveRadiusM());
            o.put("tunnel", tunnelName(s.tunnel()));
        }
        ArrayNode stops = root.putArray("stops");
        for (Route.Stop s : route.stops()) {
            ObjectNode o = stops.addObject();
            o.put("name", s.name());
            o.put("positionM", s.positionM());
            o.put("dwellS", s.dwellS());
        }
        ArrayNode points = root.putArray("pointsOfInterest");
        for (Route.PointOfInterest p : route.pointsOfInterest()) {
            ObjectNode o = points.addObject();
            o.put("name", p.name());
            o.put("positionM", p.positionM());
            o.put("measuredAt", p.measuredAt() == Route.Measure.FRONT ? "front" : "rear");
        }
        return root;
    }
}
