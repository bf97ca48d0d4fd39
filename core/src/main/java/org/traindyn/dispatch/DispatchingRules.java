package org.traindyn.dispatch;

import java.util.Locale;
import java.util.Objects;

/**
 * The order in which dispatching gives single line to trains that want it at once: first come, first served (the
 * default), or by the trains' priorities, then by their planned times (the timetable's order), a train waiting for
 * one that comes before it by that order at most a given time. Immutable; {@code with…} copies.
 */
public final class DispatchingRules {

    /** How trains are ordered. */
    public enum Order {
        /** The train that reaches the single line first (or has waited longest for it) gets it first. */
        FIRST_COME_FIRST_SERVED,
        /**
         * The train of higher priority gets it first, between equal priorities the one planned earlier, if it comes
         * within the hold time; otherwise first come, first served.
         */
        PRIORITIES
    }

    /** The hold time of {@link #priorities()}: a train waits for one before it by priority up to this, s. */
    public static final double DEFAULT_HOLD_S = 300.0;

    private static final DispatchingRules FCFS = new DispatchingRules(Order.FIRST_COME_FIRST_SERVED, DEFAULT_HOLD_S);

    private final Order order;
    private final double holdS;

    private DispatchingRules(Order order, double holdS) {
        this.order = order;
        this.holdS = holdS;
    }

    /** @return first come, first served */
    public static DispatchingRules firstComeFirstServed() {
        return FCFS;
    }

    /** @return priorities, then planned times, holding a train at most {@value #DEFAULT_HOLD_S} s */
    public static DispatchingRules priorities() {
        return new DispatchingRules(Order.PRIORITIES, DEFAULT_HOLD_S);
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
        return new DispatchingRules(order, holdS);
    }

    /**
     * @param order the order
     * @return these rules with that order
     */
    public DispatchingRules withOrder(Order order) {
        return new DispatchingRules(Objects.requireNonNull(order, "order"), holdS);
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
                && ((DispatchingRules) o).holdS == holdS;
    }

    @Override
    public int hashCode() {
        return order.hashCode() * 31 + Double.hashCode(holdS);
    }

    @Override
    public String toString() {
        return order == Order.FIRST_COME_FIRST_SERVED ? "first come, first served"
                : String.format(Locale.ROOT, "priorities (a train held at most %.0f s)", holdS);
    }
}
