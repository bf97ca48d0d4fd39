package org.traindyn.examples.passingloop;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;

/**
 * What one train did in a passing-loop run: its times (s; NaN for what did not happen before the run ended),
 * its waits at signals and its trajectory, sampled at every calculation: time (s), head and rear on the line
 * coordinate (m), speed (m/s), the track under its head, and whether it stood waiting for a route.
 */
public final class LoopTrainRecord {

    private final String name;
    private final String type;
    private final boolean eastbound;
    double plannedDepartureS = Double.NaN;
    double entryS = Double.NaN;
    double loopArrivalS = Double.NaN;
    double loopDepartureS = Double.NaN;
    double exitS = Double.NaN;
    double waitingS;
    final List<Wait> waits = new ArrayList<>();
    private int n;
    private double[] t = new double[512];
    private double[] head = new double[512];
    private double[] rear = new double[512];
    private double[] v = new double[512];
    private String[] track = new String[512];
    private boolean[] waiting = new boolean[512];

    LoopTrainRecord(String name, String type, boolean eastbound) {
        this.name = name;
        this.type = type;
        this.eastbound = eastbound;
    }

    /** One stand at a signal, waiting for the route beyond it. */
    public static final class Wait {
        private final String signal;
        private final double fromS;
        double durationS;

        Wait(String signal, double fromS) {
            this.signal = signal;
            this.fromS = fromS;
        }

        /** @return the id of the signal the train stood at (empty if it stood elsewhere) */
        public String signal() {
            return signal;
        }

        /** @return when it was first seen standing there, s */
        public double fromS() {
            return fromS;
        }

        /** @return how long it stood there, s (to the calculation period) */
        public double durationS() {
            return durationS;
        }
    }

    void sample(double timeS, double headM, double rearM, double speedMps, String trackId, boolean standingWaiting) {
        if (n == t.length) {
            t = Arrays.copyOf(t, 2 * n);
            head = Arrays.copyOf(head, 2 * n);
            rear = Arrays.copyOf(rear, 2 * n);
            v = Arrays.copyOf(v, 2 * n);
            track = Arrays.copyOf(track, 2 * n);
            waiting = Arrays.copyOf(waiting, 2 * n);
        }
        t[n] = timeS;
        head[n] = headM;
        rear[n] = rearM;
        v[n] = speedMps;
        track[n] = trackId;
        waiting[n] = standingWaiting;
        n++;
    }

    /** @return the name, e.g. {@code E1} */
    public String name() {
        return name;
    }

    /** @return the train type's label: {@code regional} or {@code freight} */
    public String type() {
        return type;
    }

    /** @return true for a train running west to east */
    public boolean eastbound() {
        return eastbound;
    }

    /** @return the departure it was sent for, before its random delay, s */
    public double plannedDepartureS() {
        return plannedDepartureS;
    }

    /** @return when it entered the network (departed), s */
    public double entryS() {
        return entryS;
    }

    /** @return when its head entered its loop track, s (interpolated between samples) */
    public double loopArrivalS() {
        return loopArrivalS;
    }

    /** @return when its head left its loop track, s (interpolated between samples) */
    public double loopDepartureS() {
        return loopDepartureS;
    }

    /** @return when it left the network at the far end, s */
    public double exitS() {
        return exitS;
    }

    /** @return running time from entry to exit, s */
    public double runningTimeS() {
        return exitS - entryS;
    }

    /** @return the time it stood waiting for a route, s (to the calculation period) */
    public double waitingS() {
        return waitingS;
    }

    /** @return its waits, in order */
    public List<Wait> waits() {
        return Collections.unmodifiableList(waits);
    }

    /** @return number of samples */
    public int samples() {
        return n;
    }

    /** @return sample times, s */
    public double[] times() {
        return Arrays.copyOf(t, n);
    }

    /** @return head positions on the line coordinate, m */
    public double[] heads() {
        return Arrays.copyOf(head, n);
    }

    /** @return rear positions on the line coordinate, m */
    public double[] rears() {
        return Arrays.copyOf(rear, n);
    }

    /** @return speeds, m/s */
    public double[] speeds() {
        return Arrays.copyOf(v, n);
    }

    /** @param i a sample @return the id of the track under the head then */
    public String trackAt(int i) {
        return track[i];
    }

    /** @param i a sample @return true if the train then stood waiting for a route */
    public boolean waitingAt(int i) {
        return waiting[i];
    }

    double lastTime() {
        return t[n - 1];
    }

    double lastHead() {
        return head[n - 1];
    }

    boolean lastWaiting() {
        return waiting[n - 1];
    }
}
