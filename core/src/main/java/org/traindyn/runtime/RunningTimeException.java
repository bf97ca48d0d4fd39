package org.traindyn.runtime;

/**
 * A running time that cannot be computed because the run is physically impossible for the train, or would
 * take more work than any real line needs: it names the position, the speed and the cause.
 */
public final class RunningTimeException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    /** Why the run cannot be computed. */
    public enum Reason {
        /**
         * Full traction cannot move the train on (or start it) on a climb: it stands there, or creeps slower than
         * {@link org.traindyn.driving.Driver#CRAWL_MPS} (1 cm/s) at full power.
         */
        STALL,
        /**
         * The brakes are weaker than a fall: even a train at rest there, braking fully, would exceed a lower
         * limit ahead, the limit of the fall itself, or run past a stop.
         */
        BRAKES_TOO_WEAK,
        /** The calculation of one leg took more integration steps than any line in range needs. */
        TOO_MANY_STEPS
    }

    /** Why the run cannot be computed. */
    private final Reason reason;
    /** Where, m. */
    private final double positionM;
    /** The speed concerned, m/s. */
    private final double speedMps;

    /**
     * @param reason why the run cannot be computed
     * @param positionM where, m (head position on the route)
     * @param speedMps the speed concerned, m/s (the speed the train is at, or must keep to)
     * @param message the whole explanation, with the position, the speed and what to change
     */
    public RunningTimeException(Reason reason, double positionM, double speedMps, String message) {
        super(message);
        this.reason = reason;
        this.positionM = positionM;
        this.speedMps = speedMps;
    }

    /** @return why the run cannot be computed */
    public Reason reason() {
        return reason;
    }

    /** @return where, m */
    public double positionM() {
        return positionM;
    }

    /** @return the speed concerned, m/s */
    public double speedMps() {
        return speedMps;
    }
}
