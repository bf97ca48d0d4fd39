package org.traindyn.kernel;

import java.util.Locale;
import java.util.Objects;

/**
 * An event that fires at t0, t0 + period, t0 + 2·period, … until cancelled. The k-th time is
 * computed as t0 + k·period rather than by adding the period repeatedly, so that a 0.1 s period does
 * not drift. The next occurrence is scheduled just before the action runs, so cancelling from inside
 * the action stops the cycle.
 */
public final class CyclicEvent extends Event {

    private final double periodS;
    private final Runnable action;
    private double baseS = Double.NaN;
    private long cycle;
    private long occurrences;

    /**
     * Creates an unscheduled cyclic event; schedule its first occurrence with {@link #schedule(double)}.
     *
     * @param simulation the simulation it belongs to
     * @param periodS the time between occurrences in seconds, finite and &gt; 0
     * @param action what to do at each occurrence
     */
    public CyclicEvent(Simulation simulation, double periodS, Runnable action) {
        super(simulation);
        if (!(periodS > 0.0) || Double.isInfinite(periodS)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "the period of a cyclic event must be a finite number of seconds > 0, was %s", periodS));
        }
        this.periodS = periodS;
        this.action = Objects.requireNonNull(action, "action");
    }

    /**
     * The time between occurrences.
     *
     * @return the period in seconds
     */
    public double periodS() {
        return periodS;
    }

    /**
     * How many times the action has run.
     *
     * @return the number of occurrences so far
     */
    public long occurrences() {
        return occurrences;
    }

    @Override
    protected void actions() {
        // A user may have rescheduled the event by hand: restart the grid from where it fired.
        if (Double.isNaN(baseS) || time() != baseS + cycle * periodS) {
            baseS = time();
            cycle = 0;
        }
        cycle++;
        scheduleAt(baseS + cycle * periodS);
        occurrences++;
        action.run();
    }
}
