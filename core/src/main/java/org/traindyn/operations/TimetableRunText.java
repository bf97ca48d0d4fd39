package org.traindyn.operations;

import java.util.Locale;

/** Model times as clock times, for messages. */
final class TimetableRunText {

    private TimetableRunText() {
    }

    /** @return a model time as H:MM:SS */
    static String clock(double s) {
        long t = Math.round(s);
        return String.format(Locale.ROOT, "%d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
    }
}
