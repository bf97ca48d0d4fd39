package org.traindyn.io;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.List;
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
        Node path = root.get("paths").elements(1).get(0).object();
        String name = path.has("name") ? path.get("name").raw() : path.has("id") ? path.get("id").raw() : "path";
        Route.Builder b = Route.builder(name);
        List<Node> rows = path.get("characteristic_sections").elements(2);
        double[] station = new double[rows.size()];
        double[] limitKmh = new double[rows.size()];
        double[] permille = new double[rows.size()];
        for (int i = 0; i < rows.size(); i++) {
            // Every row is checked, the last one too, although only its station is used.
            List<Node> row = rows.get(i).tuple(3);
            station[i] = row.get(0).number();
            limitKmh[i] = row.get(1).positive();
            permille[i] = row.get(2).number();
            if (i > 0 && !(station[i] > station[i - 1])) {
                throw row.get(0).error("stations must increase strictly: %s m follows %s m", station[i], station[i - 1]);
            }
        }
        for (int i = 0; i + 1 < rows.size(); i++) {
            int k = i;
            b.section(rows.get(i).build(() -> Route.Section.of(station[k], station[k + 1], Speed.ofKmh(limitKmh[k]),
                    permille[k])));
        }
        Node points = path.opt("points_of_interest");
        if (points != null) {
            for (Node p : points.elements()) {
                List<Node> row = p.tuple(3);
                double position = row.get(0).number();
                String label = row.get(1).raw();
                Route.Measure measure = row.get(2).oneOf("front", "rear").equals("front")
                        ? Route.Measure.FRONT : Route.Measure.REAR;
                b.pointOfInterest(label, position, measure);
            }
        }
        return path.build(b::build);
    }
}
