package org.traindyn.kernel;

import java.util.Objects;

/** A one-shot event that runs an action when it fires; see {@link Simulation#schedule(double, Runnable)}. */
public final class TimeoutEvent extends Event {

    private final Runnable action;

    /**
     * Creates an unscheduled one-shot event.
     *
     * @param simulation the simulation it belongs to
     * @param action what to do when it fires
     */
    public TimeoutEvent(Simulation simulation, Runnable action) {
        super(simulation);
        this.action = Objects.requireNonNull(action, "action");
    }

    @Override
    protected void actions() {
        action.run();
    }
}
