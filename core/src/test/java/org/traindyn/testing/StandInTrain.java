package org.traindyn.testing;

import org.traindyn.dispatch.DispatchedTrain;
import org.traindyn.dispatch.MovementAuthority;

/**
 * A named stand-in for a train in the occupancy and the interlocking: it stands, waits for nothing and keeps no
 * movement authority (its records are looked up by identity). A test's own occupant may extend it with its place.
 */
public class StandInTrain implements DispatchedTrain {

    private final String name;

    /** @param name its name, for messages */
    public StandInTrain(String name) {
        this.name = name;
    }

    @Override
    public String getName() {
        return name;
    }

    @Override
    public boolean isWaitingForRoute() {
        return false;
    }

    @Override
    public double getSpeedMps() {
        return 0.0;
    }

    @Override
    public MovementAuthority getMovementAuthority() {
        return null;
    }

    @Override
    public String toString() {
        return "train " + name;
    }
}
