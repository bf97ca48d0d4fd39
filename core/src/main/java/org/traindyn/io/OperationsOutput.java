package org.traindyn.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.traindyn.dispatch.DispatchingRules;
import org.traindyn.operations.Punctuality;
import org.traindyn.operations.Replication;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableEvent;
import org.traindyn.operations.TrainLog;

/**
 * The outputs of timetable runs as text: the event log, the trajectories, the punctuality tables and the
 * propagation of delays as CSV, the planned against the actual time–distance graph and the distribution
 * of delays per station as SVG, and the console summary. Numbers are written with a fixed number of
 * decimals in the root locale, so that the same runs give the same bytes.
 */
public final class OperationsOutput {

    private static final String[] COLOURS = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
        "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};

    private OperationsOutput() {
    }

    /** The files that {@link #write} writes, in the order it names them. */
    public static final List<String> FILES = List.of("events.csv", "trajectories.csv", "punctuality-stations.csv",
            "punctuality-trains.csv", "propagation.csv", "replications.csv", "time-distance.svg",
            "delay-distribution.svg");

    /**
     * Writes every output of a timetable's replications into a folder, all of them or none ({@link AtomicFiles}):
     * the event log, the first replication's trajectories and time–distance graph, the punctuality tables, the
     * propagation of delays, one line per replication and the distribution of delays.
     *
     * @param dir the folder, made if missing
     * @param timetable the timetable they ran
     * @param replications the replications, in seed order, the first run with trajectories
     * @param stats their statistics
     * @throws java.io.UncheckedIOException if a file cannot be written (then none is)
     */
    public static void write(Path dir, Timetable timetable, List<Replication> replications, Punctuality stats) {
        Replication first = replications.get(0);
        new AtomicFiles()
                .add(dir.resolve(FILES.get(0)), eventsCsv(replications))
                .add(dir.resolve(FILES.get(1)), trajectoriesCsv(first))
                .add(dir.resolve(FILES.get(2)), punctualityCsv(stats.byStation(), "station"))
                .add(dir.resolve(FILES.get(3)), punctualityCsv(stats.byTrain(), "train"))
                .add(dir.resolve(FILES.get(4)), propagationCsv(stats))
                .add(dir.resolve(FILES.get(5)), replicationsCsv(replications))
                .add(dir.resolve(FILES.get(6)), timeDistanceSvg(timetable, first))
                .add(dir.resolve(FILES.get(7)), delayDistributionSvg(stats))
                .commit();
    }

    private static String f3(double v) {
        return Double.isNaN(v) ? "" : String.format(Locale.ROOT, "%.3f", v);
    }

    private static String csv(String s) {
        if (s == null) {
            return "";
        }
        return s.contains(",") || s.contains("\"") || s.contains("\n") ? "\"" + s.replace("\"", "\"\"") + "\"" : s;
    }

    private static String kind(TimetableEvent.Kind k) {
        return k.name().toLowerCase(Locale.ROOT);
    }

    private static String from(Map<String, Double> caught) {
        StringBuilder b = new StringBuilder();
        for (Map.Entry<String, Double> e : caught.entrySet()) {
            b.append(b.length() == 0 ? "" : " ").append(e.getKey()).append(':').append(f3(e.getValue()));
        }
        return b.toString();
    }

    /**
     * The event log of every replication: per train and event the plan, the actual time, the delay with its
     * primary and caught parts, and whom it was caught from.
     *
     * @param replications the replications, in order
     * @return CSV with a header line
     */
    public static String eventsCsv(List<Replication> replications) {
        StringBuilder b = new StringBuilder(1 << 16);
        b.append("replication,seed,train,type,event,station,platform,planned,actual,planned_s,actual_s,deviation_s,"
                + "delay_s,primary_s,caught_s,caught_from,speed_mps,journey_m,chainage_m\n");
        for (int i = 0; i < replications.size(); i++) {
            Replication r = replications.get(i);
            for (TrainLog t : r.trains()) {
                for (TimetableEvent e : t.events()) {
                    b.append(i + 1).append(',').append(r.seed()).append(',').append(csv(e.train())).append(',')
                            .append(csv(t.train().type())).append(',').append(kind(e.kind())).append(',')
                            .append(csv(e.station() == null ? "" : e.station().id())).append(',')
                            .append(csv(e.platform() == null ? "" : e.platform().id())).append(',')
                            .append(Double.isNaN(e.plannedS()) ? "" : TimetableJson.clock(e.plannedS())).append(',')
                            .append(Double.isNaN(e.actualS()) ? "" : TimetableJson.clock(e.actualS())).append(',')
                            .append(f3(e.plannedS())).append(',').append(f3(e.actualS())).append(',')
                            .append(f3(e.deviationS())).append(',').append(f3(e.delayS())).append(',')
                            .append(f3(e.primaryDelayS())).append(',').append(f3(e.caughtDelayS())).append(',')
                            .append(csv(from(e.caughtFromS()))).append(',').append(f3(e.speedMps())).append(',')
                            .append(f3(e.journeyM())).append(',').append(f3(e.chainageM())).append('\n');
                }
            }
        }
        return b.toString();
    }

    /**
     * The trajectories of one replication's trains, as sampled.
     *
     * @param r a replication run with trajectories
     * @return CSV with a header line
     */
    public static String trajectoriesCsv(Replication r) {
        StringBuilder b = new StringBuilder(1 << 16);
        b.append("train,t_s,journey_m,chainage_m,track,offset_m,speed_mps,acceleration_mps2,mode,traction\n");
        for (TrainLog t : r.trains()) {
            for (int i = 0; i < t.sampleCount(); i++) {
                double[] s = t.sample(i);
                b.append(csv(t.train().id())).append(',').append(f3(s[0])).append(',').append(f3(s[1])).append(',')
                        .append(f3(s[2])).append(',').append(csv(t.sampleTrack(i))).append(',').append(f3(s[3]))
                        .append(',').append(String.format(Locale.ROOT, "%.4f", s[4])).append(',')
                        .append(String.format(Locale.ROOT, "%.4f", s[5])).append(',').append(t.sampleMode(i))
                        .append(',').append(csv(t.sampleTraction(i))).append('\n');
            }
        }
        return b.toString();
    }

    /**
     * A punctuality table.
     *
     * @param rows the rows (per station or per train)
     * @param groupName the name of the first column
     * @return CSV with a header line
     */
    public static String punctualityCsv(List<Punctuality.Row> rows, String groupName) {
        StringBuilder b = new StringBuilder();
        b.append(groupName).append(",event,count,missing,mean_delay_s,p50_s,p90_s,p95_s,max_s,within_1min,within_3min,"
                + "within_5min,mean_primary_s,mean_caught_s\n");
        for (Punctuality.Row r : rows) {
            b.append(csv(r.group())).append(',').append(r.kind()).append(',').append(r.count()).append(',')
                    .append(r.missing()).append(',').append(f3(r.meanS())).append(',').append(f3(r.percentileS(50)))
                    .append(',').append(f3(r.percentileS(90))).append(',').append(f3(r.percentileS(95))).append(',')
                    .append(f3(r.maxS()));
            for (double w : Punctuality.WITHIN_S) {
                b.append(',').append(String.format(Locale.ROOT, "%.4f", r.shareWithin(w)));
            }
            b.append(',').append(f3(r.meanPrimaryS())).append(',').append(f3(r.meanCaughtS())).append('\n');
        }
        return b.toString().replace(",NaN", ",");
    }

    /**
     * The propagation of delays.
     *
     * @param p the statistics
     * @return CSV: from, to, seconds caught per replication
     */
    public static String propagationCsv(Punctuality p) {
        StringBuilder b = new StringBuilder("from,to,caught_s_per_replication\n");
        for (Map.Entry<String, Map<String, Double>> e : p.caughtFrom().entrySet()) {
            for (Map.Entry<String, Double> v : e.getValue().entrySet()) {
                b.append(csv(e.getKey())).append(',').append(csv(v.getKey())).append(',').append(f3(v.getValue()))
                        .append('\n');
            }
        }
        return b.toString();
    }

    /**
     * One line per replication: seed, trains that left, total delay at the trains' last points, deadlock, failure,
     * a train that could not obey (a stall, brakes weaker than the fall).
     *
     * @param replications the replications
     * @return CSV with a header line
     */
    public static String replicationsCsv(List<Replication> replications) {
        StringBuilder b = new StringBuilder("replication,seed,trains,finished,end_s,total_final_delay_s,"
                + "total_final_primary_s,total_final_caught_s,deadlock,failure,cannot_obey\n");
        for (int i = 0; i < replications.size(); i++) {
            Replication r = replications.get(i);
            int finished = 0;
            double d = 0.0;
            double p = 0.0;
            double c = 0.0;
            for (TrainLog t : r.trains()) {
                finished += t.finished() ? 1 : 0;
                TimetableEvent last = lastPlanned(t);
                if (last != null && !Double.isNaN(last.delayS())) {
                    d += last.delayS();
                    p += last.primaryDelayS();
                    c += last.caughtDelayS();
                }
            }
            b.append(i + 1).append(',').append(r.seed()).append(',').append(r.trains().size()).append(',')
                    .append(finished).append(',').append(f3(r.endS())).append(',').append(f3(d)).append(',')
                    .append(f3(p)).append(',').append(f3(c)).append(',').append(csv(r.deadlock())).append(',')
                    .append(csv(r.failure())).append(',').append(csv(r.cannotObey())).append('\n');
        }
        return b.toString();
    }

    private static TimetableEvent lastPlanned(TrainLog t) {
        TimetableEvent last = null;
        for (TimetableEvent e : t.events()) {
            if (!Double.isNaN(e.plannedS()) && e.kind() != TimetableEvent.Kind.ENTRY) {
                last = e;
            }
        }
        return last;
    }

    /**
     * The planned (light) against the actual (dark) time–distance graph of one replication: each train's head
     * over the line's chainage, planned as straight lines between its timetable points.
     *
     * @param timetable the timetable
     * @param r a replication run with trajectories
     * @return an SVG document
     */
    public static String timeDistanceSvg(Timetable timetable, Replication r) {
        SvgPlot p = new SvgPlot("Planned (light) and actual (dark) time-distance graph, " + timetable.name()
                + " (seed " + r.seed() + ")", "time (h)", "place on the line (km)");
        int k = 0;
        for (TrainLog t : r.trains()) {
            String colour = COLOURS[k % COLOURS.length];
            List<double[]> plan = new ArrayList<>();
            for (TimetableEvent e : t.events()) {
                // The entry and exit have no station: they are drawn where the train was then.
                double place = e.station() != null ? e.station().chainageM() : e.chainageM();
                if (!Double.isNaN(e.plannedS()) && !Double.isNaN(place)) {
                    plan.add(new double[] {e.plannedS() / 3600.0, place / 1000.0});
                }
            }
            if (plan.size() > 1) {
                p.line(k == 0 ? "planned" : "", light(colour), col(plan, 0), col(plan, 1));
            }
            List<double[]> actual = new ArrayList<>();
            for (int i = 0; i < t.sampleCount(); i++) {
                double[] s = t.sample(i);
                actual.add(new double[] {s[0] / 3600.0, s[2] / 1000.0});
            }
            if (actual.size() > 1) {
                p.line(k == 0 ? "actual" : "", colour, col(actual, 0), col(actual, 1));
            }
            k++;
        }
        return p.toSvg();
    }

    /**
     * The distribution of arrival and pass delays at each station over all replications: the share of
     * events with at most a given delay.
     *
     * @param p the statistics
     * @return an SVG document
     */
    public static String delayDistributionSvg(Punctuality p) {
        SvgPlot plot = new SvgPlot("Delays of arrivals and passes per station, " + p.replications() + " replication"
                + (p.replications() == 1 ? "" : "s"), "delay (min)", "share of events with at most this delay (%)");
        int k = 0;
        for (Map.Entry<String, double[]> e : p.arrivalDelaysByStation().entrySet()) {
            double[] d = quantiles(e.getValue(), 1000);
            double[] x = new double[d.length + 2];
            double[] y = new double[d.length + 1];
            x[0] = 0.0;
            for (int i = 0; i < d.length; i++) {
                x[i + 1] = d[i] / 60.0;
                y[i] = 100.0 * i / d.length;
            }
            x[d.length + 1] = Math.max(d[d.length - 1] / 60.0 * 1.05, d[d.length - 1] / 60.0 + 0.5);
            y[d.length] = 100.0;
            plot.steps(e.getKey(), COLOURS[k++ % COLOURS.length], x, y);
        }
        return plot.toSvg();
    }

    /** At most n evenly spaced order statistics of sorted values (the curve looks the same; the file stays small). */
    private static double[] quantiles(double[] sorted, int n) {
        if (sorted.length <= n) {
            return sorted;
        }
        double[] out = new double[n];
        for (int i = 0; i < n; i++) {
            out[i] = sorted[(int) Math.round((double) i * (sorted.length - 1) / (n - 1))];
        }
        return out;
    }

    private static double[] col(List<double[]> rows, int c) {
        double[] out = new double[rows.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = rows.get(i)[c];
        }
        return out;
    }

    private static String light(String hex) {
        int v = Integer.parseInt(hex.substring(1), 16);
        int r = (v >> 16 & 255) + (255 - (v >> 16 & 255)) * 3 / 5;
        int g = (v >> 8 & 255) + (255 - (v >> 8 & 255)) * 3 / 5;
        int b = (v & 255) + (255 - (v & 255)) * 3 / 5;
        return String.format(Locale.ROOT, "#%02x%02x%02x", r, g, b);
    }

    /**
     * The console summary of replications dispatched first come, first served: see
     * {@link #summary(Timetable, List, Punctuality, DispatchingRules)}.
     *
     * @param timetable the timetable
     * @param replications the replications
     * @param p their statistics
     * @return lines of text
     */
    public static String summary(Timetable timetable, List<Replication> replications, Punctuality p) {
        return summary(timetable, replications, p, DispatchingRules.firstComeFirstServed());
    }

    /**
     * The console summary: the dispatching rule in force, punctuality per station and per train, and the delays
     * passed on between trains.
     *
     * @param timetable the timetable
     * @param replications the replications
     * @param p their statistics
     * @param rules the dispatching rules they ran with
     * @return lines of text
     */
    public static String summary(Timetable timetable, List<Replication> replications, Punctuality p,
                                 DispatchingRules rules) {
        StringBuilder b = new StringBuilder();
        Replication first = replications.get(0);
        b.append(String.format(Locale.ROOT, "timetable \"%s\" on \"%s\": %d trains, %d replication%s (seeds %d to %d)%n",
                timetable.name(), timetable.infrastructure().name(), timetable.trains().size(), replications.size(),
                replications.size() == 1 ? "" : "s", first.seed(), replications.get(replications.size() - 1).seed()));
        b.append("dispatching: ").append(rules.name());
        if (rules.dispatches() && rules.order() == DispatchingRules.Order.PRIORITIES) {
            double h = rules.holdS();
            b.append(", hold ").append(h == Math.rint(h) && Math.abs(h) < 1e15 ? String.format(Locale.ROOT, "%.0f", h)
                    : String.valueOf(h)).append(" s");
        }
        b.append('\n');
        int stopped = 0;
        int deadlocks = 0;
        int cannotObey = 0;
        for (Replication r : replications) {
            if (!r.complete()) {
                deadlocks += r.deadlock() != null ? 1 : 0;
                cannotObey += r.deadlock() == null && r.cannotObey() != null ? 1 : 0;
                if (stopped++ < 3) {
                    b.append("seed ").append(r.seed()).append(" stopped at ").append(TimetableJson.clock(r.endS()))
                            .append(": ").append(r.deadlock() != null ? r.deadlock() : r.cannotObey() != null
                                    ? r.cannotObey() : r.failure()).append('\n');
                }
            }
        }
        if (stopped > 0) {
            b.append(stopped).append(String.format(Locale.ROOT, " replication(s) stopped before the end (%d by a"
                    + " deadlock, %d by a train that could not obey: a stall or brakes weaker than the fall, %d by a"
                    + " failure); their unreached events count as missing%n", deadlocks, cannotObey,
                    stopped - deadlocks - cannotObey));
        }
        b.append("delay = lateness against the plan, s; primary: the train's own perturbations; caught: from other trains\n");
        table(b, "station", p.byStation());
        table(b, "train", p.byTrain());
        List<String[]> pairs = new ArrayList<>();
        for (Map.Entry<String, Map<String, Double>> e : p.caughtFrom().entrySet()) {
            for (Map.Entry<String, Double> v : e.getValue().entrySet()) {
                // Tenths of a second a day are not worth a line here; propagation.csv has them all.
                if (v.getValue() >= 0.05) {
                    pairs.add(new String[] {v.getKey(), e.getKey(), String.format(Locale.ROOT, "%.1f", v.getValue())});
                }
            }
        }
        if (!pairs.isEmpty()) {
            pairs.sort((x, y) -> Double.compare(Double.parseDouble(y[2]), Double.parseDouble(x[2])));
            b.append("delay caught from other trains, s per replication (the largest):\n");
            for (String[] x : pairs.subList(0, Math.min(20, pairs.size()))) {
                b.append(String.format(Locale.ROOT, "  %-12s from %-12s %10s%n", x[0], x[1], x[2]));
            }
        }
        return b.toString();
    }

    private static void table(StringBuilder b, String group, List<Punctuality.Row> rows) {
        b.append(String.format(Locale.ROOT, "%-12s %-9s %6s %8s %8s %8s %8s %6s %6s %6s %8s %8s%n", group, "event", "n",
                "mean", "p50", "p90", "max", "<=1min", "<=3min", "<=5min", "primary", "caught"));
        for (Punctuality.Row r : rows) {
            b.append(String.format(Locale.ROOT, "%-12s %-9s %6d %8.1f %8.1f %8.1f %8.1f %5.0f%% %5.0f%% %5.0f%% %8.1f %8.1f%s%n",
                    cut(r.group()), r.kind(), r.count(), r.meanS(), r.percentileS(50), r.percentileS(90), r.maxS(),
                    100 * r.shareWithin(60), 100 * r.shareWithin(180), 100 * r.shareWithin(300), r.meanPrimaryS(),
                    r.meanCaughtS(), r.missing() > 0 ? "  (" + r.missing() + " never reached)" : ""));
        }
    }

    private static String cut(String s) {
        return s.length() > 12 ? s.substring(0, 11) + "~" : s;
    }
}
