package org.traindyn.examples.passingloop;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/** The console tables of a passing-loop run: one line per train, the crossings, and the verdict. */
public final class LoopTables {

    private LoopTables() {
    }

    /**
     * Per train: planned departure, entry (departure), arrival at and departure from its loop track, exit,
     * running time, the time it stood waiting for a route, and where. Times are model times h:mm:ss; "-"
     * is what did not happen.
     *
     * @param r the run
     * @return the table
     */
    public static String trains(PassingLoopResult r) {
        StringBuilder b = new StringBuilder();
        String f = "%-5s %-8s %-4s %8s %8s %8s %8s %8s %7s %6s  %s%n";
        b.append(String.format(Locale.ROOT, f, "train", "type", "dir", "planned", "entry", "loop arr", "loop dep", "exit",
                "run s", "wait s", "waited at (signal, s)"));
        for (LoopTrainRecord t : r.trains()) {
            b.append(String.format(Locale.ROOT, f, t.name(), t.type(), t.eastbound() ? "east" : "west",
                    clock(t.plannedDepartureS()), clock(t.entryS()), clock(t.loopArrivalS()), clock(t.loopDepartureS()),
                    clock(t.exitS()), num(t.runningTimeS(), 1), num(t.entryS() >= 0 ? t.waitingS() : Double.NaN, 0),
                    waits(t)));
        }
        return b.toString();
    }

    /**
     * Every crossing: the two trains, when and where their heads passed, and who waited for whom.
     *
     * @param r the run
     * @return the table
     */
    public static String crossings(PassingLoopResult r) {
        StringBuilder b = new StringBuilder();
        String f = "%-9s %8s %9s %-9s %s%n";
        b.append(String.format(Locale.ROOT, f, "crossing", "time", "at km", "where", "who waited"));
        for (Crossing c : r.crossings()) {
            b.append(String.format(Locale.ROOT, f, c.eastbound() + " x " + c.westbound(), clock(c.timeS()),
                    num(c.lineM() / 1000.0, 3), c.atLoop() ? "loop" : "NOT loop",
                    c.waiter().isEmpty() ? "neither stood" : String.format(Locale.ROOT, "%s, %.0f s at %s", c.waiter(),
                            c.waitS(), c.signal())));
        }
        return b.toString();
    }

    /**
     * The verdict: did every train cross at the loop and leave, with no overlap? Each claim is checked, and
     * a failed one is named.
     *
     * @param r the run
     * @return one line
     */
    public static String verdict(PassingLoopResult r) {
        List<String> wrong = new ArrayList<>();
        int planned = r.trains().size();
        if (r.left() != planned) {
            wrong.add(String.format(Locale.ROOT, "%d of %d trains left, %d still on the network", r.left(), planned,
                    r.onNetworkAtEnd()));
        }
        long away = r.crossings().stream().filter(c -> !c.atLoop()).count();
        if (away > 0) {
            wrong.add(away + " crossings away from the loop");
        }
        for (LoopTrainRecord t : r.trains()) {
            boolean crossed = r.crossings().stream().anyMatch(c -> c.eastbound().equals(t.name())
                    || c.westbound().equals(t.name()));
            if (!crossed) {
                wrong.add(t.name() + " met no train");
            }
        }
        String counts = String.format(Locale.ROOT, "%d crossings, %d of %d trains left; %d overlaps found in %d"
                + " calculations", r.crossings().size(), r.left(), planned, r.collisions(), r.calculations());
        if (r.collisions() > 0) {
            wrong.add("overlaps found");
        }
        return wrong.isEmpty() ? "Every train crossed at the loop and left: " + counts + String.format("%n")
                : "NOT every train crossed at the loop and left (" + String.join("; ", wrong) + "): " + counts
                + String.format("%n");
    }

    private static String waits(LoopTrainRecord t) {
        List<String> parts = new ArrayList<>();
        for (LoopTrainRecord.Wait w : t.waits()) {
            parts.add(String.format(Locale.ROOT, "%s %.0f", w.signal().isEmpty() ? "?" : w.signal(), w.durationS()));
        }
        return parts.isEmpty() ? "-" : String.join(", ", parts);
    }

    static String clock(double s) {
        if (!Double.isFinite(s)) {
            return "-";
        }
        long r = Math.round(s);
        return String.format(Locale.ROOT, "%d:%02d:%02d", r / 3600, r / 60 % 60, r % 60);
    }

    static String num(double v, int decimals) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%." + decimals + "f", v) : "-";
    }
}
