package org.traindyn.operations;

/**
 * A replication stopped by an error of the simulation (a collision reported by the occupancy, a train that
 * cannot start on a climb): the seed that gives it, and the error as the cause.
 */
public final class ReplicationException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    /** The seed of the replication that failed. */
    private final long seed;

    ReplicationException(long seed, RuntimeException cause) {
        super("the replication with seed " + seed + " stopped: " + cause.getMessage(), cause);
        this.seed = seed;
    }

    /** @return the seed of the replication that stopped */
    public long seed() {
        return seed;
    }
}
