package org.traindyn.examples.passingloop;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * Where and when an eastbound and a westbound train passed each other: the moment their heads were at the
 * same place along the line, found from their trajectories (interpolated between two common samples), and
 * which of the two stood waiting then.
 */
public final class Crossing {

    private final String eastbound;
    private final String westbound;
    private final double timeS;
    private final double lineM;
    private final String waiter;
    private final String signal;
    private final double waitS;

    private Crossing(String eastbound, String westbound, double timeS, double lineM, String waiter, String signal,
                     double waitS) {
        this.eastbound = eastbound;
        this.westbound = westbound;
        this.timeS = timeS;
        this.lineM = lineM;
        this.waiter = waiter;
        this.signal = signal;
        this.waitS = waitS;
    }

    /**
     * Finds every crossing among the trains of a run.
     *
     * @param trains the records
     * @return the crossings, in time order
     */
    static List<Crossing> find(List<LoopTrainRecord> trains) {
        List<Crossing> out = new ArrayList<>();
        for (LoopTrainRecord e : trains) {
            for (LoopTrainRecord w : trains) {
                if (e.eastbound() && !w.eastbound()) {
                    Crossing c = between(e, w);
                    if (c != null) {
                        out.add(c);
                    }
                }
            }
        }
        out.sort(Comparator.comparingDouble(Crossing::timeS));
        return out;
    }

    /** The first sign change of (east head − west head) over the samples both trains have, or null. */
    private static Crossing between(LoopTrainRecord e, LoopTrainRecord w) {
        double[] te = e.times();
        double[] tw = w.times();
        double[] xe = e.heads();
        double[] xw = w.heads();
        int j = 0;
        double lastT = Double.NaN;
        double lastD = Double.NaN;
        double lastXe = Double.NaN;
        for (int i = 0; i < te.length; i++) {
            while (j < tw.length && tw[j] < te[i]) {
                j++;
            }
            if (j == tw.length) {
                break;
            }
            if (tw[j] != te[i]) {
                continue;
            }
            double d = xe[i] - xw[j];
            if (!Double.isNaN(lastD) && lastD < 0.0 && d >= 0.0) {
                double f = -lastD / (d - lastD);
                double t = lastT + f * (te[i] - lastT);
                double x = lastXe + f * (xe[i] - lastXe);
                for (LoopTrainRecord r : new LoopTrainRecord[] {e, w}) {
                    for (LoopTrainRecord.Wait wait : r.waits()) {
                        // The wait that was going on when the heads passed, to the sampling period.
                        if (wait.fromS() <= t && t <= wait.fromS() + wait.durationS() + (te[i] - lastT)) {
                            return new Crossing(e.name(), w.name(), t, x, r.name(), wait.signal(), wait.durationS());
                        }
                    }
                }
                return new Crossing(e.name(), w.name(), t, x, "", "", 0.0);
            }
            lastT = te[i];
            lastD = d;
            lastXe = xe[i];
        }
        return null;
    }

    /** @return the eastbound train's name */
    public String eastbound() {
        return eastbound;
    }

    /** @return the westbound train's name */
    public String westbound() {
        return westbound;
    }

    /** @return when their heads passed each other, s */
    public double timeS() {
        return timeS;
    }

    /** @return where, m on the line coordinate */
    public double lineM() {
        return lineM;
    }

    /** @return true if that place lies between the loop's turnouts */
    public boolean atLoop() {
        return lineM >= LoopLine.LOOP_WEST_M && lineM <= LoopLine.LOOP_EAST_M;
    }

    /** @return the name of the train that stood waiting for the other, empty if neither did */
    public String waiter() {
        return waiter;
    }

    /** @return the signal it stood at */
    public String signal() {
        return signal;
    }

    /** @return how long it stood there, s */
    public double waitS() {
        return waitS;
    }
}
