package org.traindyn.examples.casestudy;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.traindyn.io.DataFiles;
import org.traindyn.io.DataFormatException;
import org.traindyn.physics.PhysicalRange;

/**
 * Reads a scenario file: a JSON object whose fields override {@link Scenario#DEFAULTS} (all are
 * optional; the field list is in {@code examples/data/scenario.md}). Unknown fields, wrong types and
 * impossible values are refused with a {@link DataFormatException} naming the file and the field.
 */
public final class ScenarioJson {

    /** Simulated time, s: up to a day of traffic (a day at a 1 s period takes about 12 s and 0.5 GB). */
    static final PhysicalRange DURATION_S = PhysicalRange.of("s", 1.0, 86_400.0);
    /** Time between two trains, s: no line runs trains closer than about 90 s. */
    static final PhysicalRange INTERARRIVAL_S = PhysicalRange.of("s", 60.0, 86_400.0);
    /** Relative frequency of a train type. */
    static final PhysicalRange WEIGHT = PhysicalRange.of("", 0.0, 1000.0);
    /** Period of the calculation event, s (and of the trajectory samples). */
    static final PhysicalRange PERIOD_S = PhysicalRange.of("s", 0.1, 60.0);
    /** Acceleration or deceleration of the constant-rate run, m/s². */
    static final PhysicalRange RATE_MPS2 = PhysicalRange.of("m/s^2", 0.01, 5.0);
    /** Most calculation cycles of one run (durationS / calculationPeriodS): every cycle keeps a sample of every train. */
    static final double MAX_CYCLES = 100_000.0;
    /** Most snapshot times: each is a file written. */
    static final int MAX_SNAPSHOTS = 100;
    static final List<String> FIELDS = List.of("description", "seed", "durationS", "arrivalsUntilS",
            "interarrivalMinS", "interarrivalMaxS", "weightRegional", "weightIntercity", "weightFreight",
            "entrySpeedKmh", "lineSpeedKmh", "dwellStationAS", "dwellRegionalS", "calculationPeriodS",
            "snapshotTimesS", "constantAccelerationMps2", "constantDecelerationMps2");

    private ScenarioJson() {
    }

    /**
     * Reads a scenario file.
     *
     * @param file the file
     * @return the scenario: the file's values over the defaults
     * @throws DataFormatException for an unreadable file or any bad field
     */
    public static Scenario read(Path file) {
        JsonNode root = parse(file);
        if (!root.isObject()) {
            throw new DataFormatException(file, "", "a scenario is a JSON object { ... }");
        }
        for (Iterator<String> it = root.fieldNames(); it.hasNext(); ) {
            String name = it.next();
            if (!FIELDS.contains(name)) {
                throw new DataFormatException(file, name, "unknown field; known fields: " + String.join(", ", FIELDS));
            }
        }
        Fields f = new Fields(file, root);
        Scenario d = Scenario.DEFAULTS;
        double duration = f.in("durationS", d.durationS, DURATION_S);
        double until = f.in("arrivalsUntilS", Math.min(d.arrivalsUntilS, duration), PhysicalRange.of("s", 0.0, duration));
        double min = f.in("interarrivalMinS", d.interarrivalMinS, INTERARRIVAL_S);
        double max = f.in("interarrivalMaxS", Math.max(d.interarrivalMaxS, min), INTERARRIVAL_S);
        if (max < min) {
            throw new DataFormatException(file, "interarrivalMaxS", String.format(Locale.ROOT,
                    "%s s is less than interarrivalMinS (%s s)", max, min));
        }
        double[] weights = {f.in("weightRegional", d.weights[0], WEIGHT),
            f.in("weightIntercity", d.weights[1], WEIGHT), f.in("weightFreight", d.weights[2], WEIGHT)};
        if (weights[0] + weights[1] + weights[2] <= 0.0) {
            throw new DataFormatException(file, "weightRegional", "the three weights add up to 0: no train could be made");
        }
        double period = f.in("calculationPeriodS", d.calculationPeriodS, PERIOD_S);
        String cycles = cycles(duration, period);
        if (cycles != null) {
            throw new DataFormatException(file, root.has("calculationPeriodS") ? "calculationPeriodS" : "durationS",
                    cycles);
        }
        return new Scenario(f.seed(d.seed), duration, until, min, max, weights,
                f.in("entrySpeedKmh", d.entrySpeedKmh, PhysicalRange.SPEED_LIMIT_KMH),
                f.in("lineSpeedKmh", d.lineSpeedKmh, PhysicalRange.SPEED_LIMIT_KMH),
                f.in("dwellStationAS", d.dwellStationAS, PhysicalRange.DWELL_S),
                f.in("dwellRegionalS", d.dwellRegionalS, PhysicalRange.DWELL_S),
                period, f.times("snapshotTimesS", d.snapshotTimesS, duration),
                f.in("constantAccelerationMps2", d.constantAccelerationMps2, RATE_MPS2),
                f.in("constantDecelerationMps2", d.constantDecelerationMps2, RATE_MPS2));
    }

    /**
     * @param durationS simulated time, s
     * @param periodS calculation period, s
     * @return why the two make too many calculation cycles, or null when they do not
     */
    static String cycles(double durationS, double periodS) {
        double n = durationS / periodS;
        return n <= MAX_CYCLES ? null : String.format(Locale.ROOT, "durationS / calculationPeriodS = %s s / %s s makes"
                + " %.0f calculation cycles, more than the %.0f allowed (each keeps a sample of every train)",
                durationS, periodS, n, MAX_CYCLES);
    }

    private static JsonNode parse(Path file) {
        JsonNode root = DataFiles.readJsonTree(file);
        if (root.isNull()) {
            throw new DataFormatException(file, "", "the file is empty");
        }
        return root;
    }

    /** Typed access to the fields of one file, each error naming file and field. */
    private static final class Fields {
        private final Path file;
        private final JsonNode root;

        Fields(Path file, JsonNode root) {
            this.file = file;
            this.root = root;
        }

        long seed(long fallback) {
            JsonNode n = root.get("seed");
            if (n == null) {
                return fallback;
            }
            if (!n.isIntegralNumber() || !n.canConvertToLong()) {
                throw new DataFormatException(file, "seed", "expected a whole number, found " + abbreviated(n));
            }
            return n.asLong();
        }

        double number(String field, double fallback) {
            JsonNode n = root.get(field);
            if (n == null) {
                return fallback;
            }
            if (!n.isNumber() || !Double.isFinite(n.asDouble())) {
                throw new DataFormatException(file, field, "expected a number, found " + abbreviated(n));
            }
            return n.asDouble();
        }

        double in(String field, double fallback, PhysicalRange range) {
            double v = number(field, fallback);
            if (!range.contains(v)) {
                throw new DataFormatException(file, field, range.refusal(v, 1.0, range.unit()));
            }
            return v;
        }

        double[] times(String field, double[] fallback, double durationS) {
            JsonNode n = root.get(field);
            if (n == null) {
                return java.util.Arrays.stream(fallback).filter(t -> t <= durationS).toArray();
            }
            if (!n.isArray()) {
                throw new DataFormatException(file, field, "expected an array of times in s, found " + abbreviated(n));
            }
            if (n.size() > MAX_SNAPSHOTS) {
                throw new DataFormatException(file, field, "expected at most " + MAX_SNAPSHOTS + " times, found "
                        + n.size());
            }
            double[] t = new double[n.size()];
            for (int i = 0; i < t.length; i++) {
                JsonNode e = n.get(i);
                if (!e.isNumber() || !(e.asDouble() >= 0.0) || e.asDouble() > durationS) {
                    throw new DataFormatException(file, field + "[" + i + "]",
                            "expected a time in s between 0 and durationS (" + durationS + "), found " + abbreviated(e));
                }
                t[i] = e.asDouble();
            }
            return t;
        }
    }

    /** A value for a message: at most 60 characters of it. */
    private static String abbreviated(JsonNode n) {
        String s = n.toString();
        return s.length() > 60 ? s.substring(0, 60) + "..." : s;
    }

    /** @return the fields and their default values, for the help text */
    static Map<String, String> defaults() {
        Scenario d = Scenario.DEFAULTS;
        Map<String, String> m = new java.util.LinkedHashMap<>();
        m.put("seed", Long.toString(d.seed));
        m.put("durationS", num(d.durationS));
        m.put("arrivalsUntilS", num(d.arrivalsUntilS));
        m.put("interarrivalMinS", num(d.interarrivalMinS));
        m.put("interarrivalMaxS", num(d.interarrivalMaxS));
        m.put("weightRegional", num(d.weights[0]));
        m.put("weightIntercity", num(d.weights[1]));
        m.put("weightFreight", num(d.weights[2]));
        m.put("entrySpeedKmh", num(d.entrySpeedKmh));
        m.put("lineSpeedKmh", num(d.lineSpeedKmh));
        m.put("dwellStationAS", num(d.dwellStationAS));
        m.put("dwellRegionalS", num(d.dwellRegionalS));
        m.put("calculationPeriodS", num(d.calculationPeriodS));
        m.put("snapshotTimesS", java.util.Arrays.toString(d.snapshotTimesS));
        m.put("constantAccelerationMps2", num(d.constantAccelerationMps2));
        m.put("constantDecelerationMps2", num(d.constantDecelerationMps2));
        return m;
    }

    private static String num(double v) {
        return v == Math.rint(v) ? String.format(Locale.ROOT, "%.0f", v) : Double.toString(v);
    }
}
