package org.traindyn.examples.passingloop;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.traindyn.io.AtomicFiles;
import org.traindyn.io.SvgPlot;

/** Writes the files of a passing-loop run, all or nothing: the snapshots, the time–distance graph, the CSV. */
public final class LoopOutputs {

    /** The header row of the trajectories. */
    public static final String CSV_HEADER = "train,direction,type,t_s,head_m,rear_m,speed_mps,track,waiting";

    private LoopOutputs() {
    }

    /**
     * Writes every output file under a directory, atomically.
     *
     * @param dir the output directory (created if needed)
     * @param line the network
     * @param r the run
     * @return the files written
     * @throws java.io.UncheckedIOException if a file cannot be written (none is then left behind)
     */
    public static List<Path> write(Path dir, LoopLine line, PassingLoopResult r) {
        AtomicFiles files = new AtomicFiles();
        List<Path> written = new ArrayList<>();
        for (LoopSnapshot s : r.snapshots()) {
            Path f = dir.resolve(String.format(Locale.ROOT, "snapshot-%05.0f.svg", s.timeS()));
            files.add(f, LoopSvg.render(line, s));
            written.add(f);
        }
        Path td = dir.resolve("time-distance.svg");
        files.add(td, timeDistance(r));
        written.add(td);
        Path csv = dir.resolve("trajectories.csv");
        files.add(csv, csv(r));
        written.add(csv);
        files.commit();
        return written;
    }

    /**
     * The time–distance graph: each train's head along the line over time, the loop drawn as a band. Opposing
     * trains' lines cross inside the band; a wait is a horizontal stretch.
     *
     * @param r the run
     * @return the SVG document
     */
    static String timeDistance(PassingLoopResult r) {
        SvgPlot p = new SvgPlot("Time-distance graph: head of each train; the loop between km 10.6 and 11.4",
                "model time (min)", "position along the line (km, West = 0)");
        double end = r.scenario().durationS / 60.0;
        double w = LoopLine.LOOP_WEST_M / 1000.0;
        double e = LoopLine.LOOP_EAST_M / 1000.0;
        p.line("passing loop", "#aaaaaa", new double[] {0, end, end, 0, 0}, new double[] {w, w, e, e, w});
        for (LoopTrainRecord t : r.trains()) {
            if (t.samples() == 0) {
                continue;
            }
            double[] ts = t.times();
            double[] xs = t.heads();
            for (int i = 0; i < ts.length; i++) {
                ts[i] /= 60.0;
                xs[i] /= 1000.0;
            }
            p.line(t.name() + " " + t.type() + (t.eastbound() ? " eastbound" : " westbound"), colorOf(t), ts, xs);
        }
        return p.toSvg();
    }

    /**
     * @param t a train
     * @return its colour in the graph: reds for eastbound trains, blues for westbound, darker for freight
     */
    static String colorOf(LoopTrainRecord t) {
        boolean regional = t.type().equals("regional");
        if (t.eastbound()) {
            return regional ? "#d62728" : "#7f2704";
        }
        return regional ? "#1f77b4" : "#08306b";
    }

    /**
     * The trajectories as CSV, one row per train and sample, formatted the same on every machine.
     *
     * @param r the run
     * @return the CSV text: train, direction, type, model time (s), head and rear along the line (m), speed
     *         (m/s), track under the head, whether it stood waiting for a route (0/1)
     */
    public static String csv(PassingLoopResult r) {
        StringBuilder b = new StringBuilder(1 << 16);
        b.append(CSV_HEADER).append('\n');
        for (LoopTrainRecord t : r.trains()) {
            double[] ts = t.times();
            double[] h = t.heads();
            double[] rear = t.rears();
            double[] v = t.speeds();
            for (int i = 0; i < ts.length; i++) {
                b.append(String.format(Locale.ROOT, "%s,%s,%s,%.3f,%.3f,%.3f,%.4f,%s,%d\n", t.name(),
                        t.eastbound() ? "east" : "west", t.type(), ts[i], h[i], rear[i], v[i], t.trackAt(i),
                        t.waitingAt(i) ? 1 : 0));
            }
        }
        return b.toString();
    }
}
