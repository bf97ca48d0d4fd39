package org.traindyn.dispatch;

import java.util.Locale;
import java.util.Objects;

/**
 * How dispatching gives single line to trains: with direction locks up to a place to stand clear, a track of a passing
 * place chosen for routes found automatically, the last free track of a place kept for the other direction, and the
 * trains that want the same single line at once ordered first come, first served (the default) or by their
 * priorities, then by their planned times (the timetable's order), a train waiting for one that comes before it by
 * that order at most a given time. Or without any of it ({@link #reservationOnly()}): trains reserve their routes as
 * they come, and deadlocks are only reported. Immutable; {@code with…} copies.
 */
public final class DispatchingRules {

    /** How trains are ordered. */
    public enum Order {
        /** The train that reaches the single line first (or has waited longest for it) gets it first. */
        FIRST_COME_FIRST_SERVED,
        /**
         * The train of higher priority gets it first, between equal priorities the one planned earlier, if it comes
         * within the hold time; otherwise first come, first served. So a train coming behind in the same direction
         * that comes first by this order passes another at the passing place where that one stands (or is about to
         * stand, fitting there): that one is held there, if the train behind can take another of the place's tracks
         * and no train comes the other way towards the place or over the line beyond it.
         */
        PRIORITIES
    }

    /** The hold time of {@link #priorities()}: a train waits for one before it by priority up to this, s. */
    public static final double DEFAULT_HOLD_S = 300.0;

    private static final DispatchingRules FCFS = new DispatchingRules(Order.FIRST_COME_FIRST_SERVED, DEFAULT_HOLD_S,
            true);

    private final Order order;
    private final double holdS;
    private final boolean dispatches;

    private DispatchingRules(Order order, double holdS, boolean dispatches) {
        this.order = order;
        this.holdS = holdS;
        this.dispatches = dispatches;
    }

    /**
     * @return route reservation alone, as an interlocking without a dispatcher: no direction locks, no choice of track,
     *     no order; trains that lock each other on single line stand and are reported as a deadlock
     */
    public static DispatchingRules reservationOnly() {
        return new DispatchingRules(Order.FIRST_COME_FIRST_SERVED, DEFAULT_HOLD_S, false);
    }

    /** @return false for {@link #reservationOnly()}: single line is not dispatched */
    public boolean dispatches() {
        return dispatches;
    }

    /** @return first come, first served */
    public static DispatchingRules firstComeFirstServed() {
        return FCFS;
    }

    /** @return priorities, then planned times, holding a train at most {@value #DEFAULT_HOLD_S} s */
    public static DispatchingRules priorities() {
        return new DispatchingRules(Order.PRIORITIES, DEFAULT_HOLD_S, true);
    }

    /**
     * @param holdS how long a train waits at most for a train that comes before it by priority or plan, s, &gt;= 0
     * @return these rules with that hold time
     */
    public DispatchingRules withHoldS(double holdS) {
        if (!(holdS >= 0.0) || Double.isInfinite(holdS)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "the hold time must be a finite number of seconds >= 0, was %s", holdS));
        }
        return new DispatchingRules(order, holdS, dispatches);
    }

    /**
     * @param order the order
     * @return these rules with that order
     */
    public DispatchingRules withOrder(Order order) {
        return new DispatchingRules(Objects.requireNonNull(order, "order"), holdS, true);
    }

    /** @return the order */
    public Order order() {
        return order;
    }

    /** @return the hold time, s (used by {@link Order#PRIORITIES}) */
    public double holdS() {
        return holdS;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof DispatchingRules && ((DispatchingRules) o).order == order
                && ((DispatchingRules) o).holdS == holdS && ((DispatchingRules) o).dispatches == dispatches;
    }

    @Override
    public int hashCode() {
        return (order.hashCode() * 31 + Double.hashCode(holdS)) * 2 + (dispatches ? 1 : 0);
    }

    /**
     * The rules named as on the command line.
     *
     * @param name {@code first-come-first-served}, {@code priorities} or {@code reservation-only}
     * @return the rules
     * @throws IllegalArgumentException for another name
     */
    public static DispatchingRules named(String name) {
        switch (name) {
            case "first-come-first-served":
                return firstComeFirstServed();
            case "priorities":
                return priorities();
            case "reservation-only":
                return reservationOnly();
            default:
                throw new IllegalArgumentException("dispatching must be first-come-first-served, priorities or"
                        + " reservation-only, was '" + name + "'");
        }
    }

    /** @return the name {@link #named} takes */
    public String name() {
        return !dispatches ? "reservation-only" : order == Order.PRIORITIES ? "priorities" : "first-come-first-served";
    }

    @Override
    public String toString() {
        if (!dispatches) {
            return "route reservation only";
        }
        return order == Order.FIRST_COME_FIRST_SERVED ? "first come, first served"
                : String.format(Locale.ROOT, "priorities (a train held at most %.0f s)", holdS);
    }
}
