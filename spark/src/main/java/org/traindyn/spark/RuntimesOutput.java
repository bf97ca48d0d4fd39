package org.traindyn.spark;

import java.util.List;
import java.util.Locale;

/**
 * The results of a running-time batch as text: one CSV line per pair, one per stop or point of interest, and the
 * console summary. Figures are rounded as {@code traindyn runtime --json} rounds them (times and distances to the
 * millisecond and millimetre, energy to 0.1 Wh, speeds to 0.1 mm/s), so that the two give the same numbers.
 */
final class RuntimesOutput {

    /** The console lists this many pairs at most; the files have them all. */
    static final int LISTED = 50;

    private RuntimesOutput() {
    }

    /**
     * One line per pair.
     *
     * @param results the results, in pair order
     * @return CSV with a header line
     */
    static String runtimesCsv(List<RuntimeRecord> results) {
        StringBuilder b = new StringBuilder("pair,train,path,train_name,path_name,running_time_s,distance_m,energy_kwh,"
                + "max_speed_mps,points,error\n");
        for (RuntimeRecord r : results) {
            b.append(r.getPair()).append(',').append(csv(r.getTrain())).append(',').append(csv(r.getPath())).append(',')
                    .append(csv(r.getTrainName())).append(',').append(csv(r.getPathName())).append(',')
                    .append(fixed(r.getRunningTimeS(), 3)).append(',').append(fixed(r.getDistanceM(), 3)).append(',')
                    .append(fixed(r.getEnergyKWh(), 4)).append(',').append(fixed(r.getMaxSpeedMps(), 4)).append(',')
                    .append(r.getPoints().size()).append(',').append(csv(r.getError())).append('\n');
        }
        return b.toString();
    }

    /**
     * One line per stop and point of interest of every pair.
     *
     * @param results the results, in pair order
     * @return CSV with a header line
     */
    static String pointsCsv(List<RuntimeRecord> results) {
        StringBuilder b = new StringBuilder("pair,train,path,point,name,kind,position_m,time_s,speed_mps,departure_s\n");
        for (RuntimeRecord r : results) {
            for (PointRecord p : r.getPoints()) {
                b.append(r.getPair()).append(',').append(csv(r.getTrain())).append(',').append(csv(r.getPath()))
                        .append(',').append(p.getIndex()).append(',').append(csv(p.getName())).append(',')
                        .append(p.getKind()).append(',').append(fixed(p.getPositionM(), 3)).append(',')
                        .append(fixed(p.getTimeS(), 3)).append(',').append(fixed(p.getSpeedMps(), 4)).append(',')
                        .append(fixed(p.getDepartureS(), 3)).append('\n');
            }
        }
        return b.toString();
    }

    /**
     * The console summary: a line per pair (the first {@link #LISTED}), and the count of those that failed.
     *
     * @param results the results, in pair order
     * @return lines of text
     */
    static String summary(List<RuntimeRecord> results) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "%-5s %-28s %-28s %10s %10s %10s %9s%n", "pair", "train", "path",
                "time s", "km", "kWh", "max km/h"));
        int failed = 0;
        for (RuntimeRecord r : results) {
            if (r.getError() != null) {
                failed++;
            }
            if (r.getPair() > LISTED) {
                continue;
            }
            if (r.getError() != null) {
                b.append(String.format(Locale.ROOT, "%-5d %-28s %-28s failed: %s%n", r.getPair(), cut(r.getTrainName()),
                        cut(r.getPathName()), r.getError()));
            } else {
                b.append(String.format(Locale.ROOT, "%-5d %-28s %-28s %10.1f %10.3f %10.1f %9.1f%n", r.getPair(),
                        cut(r.getTrainName()), cut(r.getPathName()), r.getRunningTimeS(), r.getDistanceM() / 1000.0,
                        r.getEnergyKWh(), r.getMaxSpeedMps() * 3.6));
            }
        }
        if (results.size() > LISTED) {
            b.append("... ").append(results.size() - LISTED).append(" more pairs in runtimes.csv\n");
        }
        b.append(results.size()).append(" pair").append(results.size() == 1 ? "" : "s").append(": ")
                .append(results.size() - failed).append(" computed, ").append(failed).append(" failed\n");
        return b.toString();
    }

    /** A figure rounded as {@code traindyn runtime --json} rounds it, written with that many decimals. */
    static String fixed(double v, int digits) {
        if (Double.isNaN(v)) {
            return "";
        }
        return String.format(Locale.ROOT, "%." + digits + "f", round(v, digits));
    }

    /** Rounds as {@code traindyn runtime --json} does. */
    static double round(double v, int digits) {
        double f = Math.pow(10, digits);
        return Math.round(v * f) / f;
    }

    private static String csv(String s) {
        if (s == null) {
            return "";
        }
        return s.contains(",") || s.contains("\"") || s.contains("\n") ? "\"" + s.replace("\"", "\"\"") + "\"" : s;
    }

    private static String cut(String s) {
        return s == null ? "" : s.length() > 28 ? s.substring(0, 27) + "~" : s;
    }
}
