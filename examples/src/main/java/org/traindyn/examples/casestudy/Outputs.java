package org.traindyn.examples.casestudy;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.traindyn.io.AtomicFiles;
import org.traindyn.io.SvgPlot;

/** Writes the files of a case-study run, all or nothing: snapshots, charts and CSV trajectories. */
public final class Outputs {

    private Outputs() {
    }

    /**
     * Writes every output file under a directory, atomically.
     *
     * @param dir the output directory (created if needed)
     * @param dyn the run with the dynamics
     * @param constant the run at constant rates
     * @return the files written
     * @throws java.io.UncheckedIOException if a file cannot be written (none is then left behind)
     */
    public static List<Path> write(Path dir, CaseStudyResult dyn, CaseStudyResult constant) {
        AtomicFiles files = new AtomicFiles();
        List<Path> written = new ArrayList<>();
        for (Snapshot s : dyn.snapshots()) {
            add(files, written, dir.resolve(String.format(Locale.ROOT, "snapshot-%05.0f.svg", s.timeS())),
                    NetworkSvg.render(dyn.topology(), s));
        }
        add(files, written, dir.resolve("time-distance.svg"), timeDistance(dyn));
        for (TrainType type : TrainType.values()) {
            add(files, written, dir.resolve("speed-distance-" + type.label() + ".svg"), speedDistance(dyn, type));
        }
        add(files, written, dir.resolve("trajectories.csv"), TrajectoryCsv.of(dyn));
        add(files, written, dir.resolve("trajectories-constant-acceleration.csv"), TrajectoryCsv.of(constant));
        add(files, written, dir.resolve("comparison.svg"), comparison(dyn, constant));
        files.commit();
        return written;
    }

    private static void add(AtomicFiles files, List<Path> written, Path file, String text) {
        files.add(file, text);
        written.add(file);
    }

    /** Position of every train's head along the line over time, with the stations marked. */
    static String timeDistance(CaseStudyResult r) {
        SvgPlot p = new SvgPlot("Time-distance graph, " + r.kinematics().label() + " (head of each train)",
                "model time (s)", "position along the line (km)");
        for (TrainRecord t : r.trains()) {
            if (t.samples() > 0) {
                p.line(t.name() + " " + t.type().label(), t.type().color(), t.times(), km(t.positions()));
            }
        }
        return p.toSvg();
    }

    /** Speed over position of all trains of one type. */
    static String speedDistance(CaseStudyResult r, TrainType type) {
        SvgPlot p = new SvgPlot("Speed-distance, " + type.label() + " trains, " + r.kinematics().label(),
                "position along the line (km)", "speed (km/h)");
        String[] shades = {type.color(), "#2ca02c", "#ff7f0e", "#9467bd", "#17becf", "#7f7f7f", "#bcbd22", "#e377c2"};
        double[][] limits = r.topology().limitStepsKmh(r.scenario().lineSpeedKmh);
        p.steps("line limit (A: A1, A3)", "#000000", km(limits[0]), limits[1]);
        int i = 0;
        for (TrainRecord t : r.trains()) {
            if (t.type() == type && t.samples() > 0) {
                p.line(t.name(), shades[i++ % shades.length], km(t.positions()), kmh(t.speeds()));
            }
        }
        return p.toSvg();
    }

    /** Speed over position of the first complete train of each type under both kinds of motion. */
    static String comparison(CaseStudyResult dyn, CaseStudyResult constant) {
        SvgPlot p = new SvgPlot("Dynamics (dark) against constant 0.5 m/s\u00b2 rates (light), first train of each type",
                "position along the line (km)", "speed (km/h)");
        String[] light = {"#ff9896", "#aec7e8", "#c49c94"};
        double[][] limits = dyn.topology().limitStepsKmh(dyn.scenario().lineSpeedKmh);
        p.steps("line limit (A: A1, A3)", "#000000", km(limits[0]), limits[1]);
        for (TrainType type : TrainType.values()) {
            TrainRecord d = firstComplete(dyn, type);
            if (d == null) {
                continue;
            }
            TrainRecord c = constant.trains().stream().filter(x -> x.name().equals(d.name())).findFirst().orElse(null);
            p.line(d.name() + " dynamics", type.color(), km(d.positions()), kmh(d.speeds()));
            if (c != null && c.samples() > 0) {
                p.line(c.name() + " constant rates", light[type.ordinal()], km(c.positions()), kmh(c.speeds()));
            }
        }
        return p.toSvg();
    }

    static TrainRecord firstComplete(CaseStudyResult r, TrainType type) {
        return r.trains().stream().filter(t -> t.type() == type && Double.isFinite(t.exitS())).findFirst().orElse(null);
    }

    private static double[] km(double[] m) {
        double[] k = new double[m.length];
        for (int i = 0; i < m.length; i++) {
            k[i] = m[i] / 1000.0;
        }
        return k;
    }

    private static double[] kmh(double[] mps) {
        double[] k = new double[mps.length];
        for (int i = 0; i < mps.length; i++) {
            k[i] = mps[i] * 3.6;
        }
        return k;
    }
}
