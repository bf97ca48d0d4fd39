package org.traindyn.io;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.List;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.runtime.Route;
import org.traindyn.units.Speed;

/**
 * Reads a railtoolkit running-path YAML file (schema 2022.05, as used by TrainRuns.jl) into a
 * {@link Route}: the first path of {@code paths}. Each row {@code [station m, speed limit km/h,
 * resistance ‰]} of {@code characteristic_sections} holds up to the next row's station; the last row
 * only marks the end. The resistance is taken as a gradient (‰, uphill positive), as TrainRuns.jl
 * applies it ({@code ‰ · m · g / 1000}). {@code points_of_interest} rows {@code [station m, name,
 * front|rear]} become points of interest. There are no stops but the final one at the end.
 */
public final class RailtoolkitPathReader {

    /** Most paths in one file (only the first is read). */
    private static final int MAX_PATHS = 1_000;

    private RailtoolkitPathReader() {
    }

    /**
     * Reads a path file.
     *
     * @param file a railtoolkit running-path YAML file
     * @return the first path of the file
     * @throws DataFormatException naming file, field and reason for any bad input
     */
    public static Route read(Path file) {
        return read(file, TreeFiles.parse(file));
    }

    static Route read(Path file, JsonNode tree) {
        Node root = Node.root(file, tree).object();
        Railtoolkit.checkSchema(root, Railtoolkit.RUNNING_PATH);
        Node path = root.get("paths").elements(1, MAX_PATHS).get(0).object();
        String name = path.has("name") ? path.get("name").raw() : path.has("id") ? path.get("id").raw() : "path";
        Route.Builder b = Route.builder(name);
        List<Node> rows = path.get("characteristic_sections").elements(2, PhysicalRange.MAX_SECTIONS + 1);
        double[] station = new double[rows.size()];
        double[] limitKmh = new double[rows.size()];
        double[] permille = new double[rows.size()];
        for (int i = 0; i < rows.size(); i++) {
            // Every row is checked, the last one too, although only its station is used.
            List<Node> row = rows.get(i).tuple(3);
            station[i] = row.get(0).within(PhysicalRange.POSITION_M);
            limitKmh[i] = row.get(1).within(PhysicalRange.SPEED_LIMIT_KMH);
            permille[i] = row.get(2).within(PhysicalRange.GRADIENT_PERMILLE);
            if (i > 0 && !(station[i] > station[i - 1])) {
                throw row.get(0).error("stations must increase strictly: %s m follows %s m", station[i], station[i - 1]);
            }
            if (i > 0 && !PhysicalRange.SECTION_LENGTH_M.contains(station[i] - station[i - 1])) {
                throw row.get(0).error("the section from %s m to %s m is %s m long; a section must be %s", station[i - 1],
                        station[i], station[i] - station[i - 1], PhysicalRange.SECTION_LENGTH_M.describe(1.0, "m"));
            }
        }
        double lengthM = station[rows.size() - 1] - station[0];
        if (!PhysicalRange.ROUTE_LENGTH_M.contains(lengthM)) {
            throw rows.get(rows.size() - 1).tuple(3).get(0).error("the path is %s m long; a path must be %s", lengthM,
                    PhysicalRange.ROUTE_LENGTH_M.describe(1.0, "m"));
        }
        for (int i = 0; i + 1 < rows.size(); i++) {
            int k = i;
            b.section(rows.get(i).build(() -> Route.Section.of(station[k], station[k + 1], Speed.ofKmh(limitKmh[k]),
                    permille[k])));
        }
        Node points = path.opt("points_of_interest");
        if (points != null) {
            for (Node p : points.elements(0, PhysicalRange.MAX_POINTS_OF_INTEREST)) {
                List<Node> row = p.tuple(3);
                double position = row.get(0).number();
                if (!(position >= station[0] && position <= station[rows.size() - 1])) {
                    throw row.get(0).error("must lie on the path [%s m, %s m], was %s m", station[0],
                            station[rows.size() - 1], position);
                }
                String label = row.get(1).raw();
                Route.Measure measure = row.get(2).oneOf("front", "rear").equals("front")
                        ? Route.Measure.FRONT : Route.Measure.REAR;
                b.pointOfInterest(label, position, measure);
            }
        }
        return path.build(b::build);
    }
}
