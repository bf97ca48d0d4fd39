package org.traindyn.host;

import java.util.Locale;

/**
 * A train in a simulation that the physics does not let do what it is told: full traction cannot move it on (a
 * stall), or full braking cannot hold the speed it must keep (its brakes are weaker than the fall). A domain
 * outcome, not a fault of the library: the run stops there, and the exception names the train, the place, the time
 * and the figures. {@code traindyn simulate} counts such a replication apart, as it does a deadlock.
 */
public final class TrainCannotObeyException extends IllegalStateException {

    private static final long serialVersionUID = 1L;

    /** What the train could not do. */
    public enum Reason {
        /** Full traction cannot move it on against the resistance there. */
        STALL,
        /** Full braking cannot hold the speed it must keep: the fall there is steeper than its brakes hold. */
        LIMIT_NOT_HELD
    }

    /** The train, as its host names it. */
    private final String train;
    /** What it could not do. */
    private final Reason reason;
    /** Where, m: along its route, or ahead of where it was at the calculation (see {@link #onRoute}). */
    private final double positionM;
    /** Whether {@link #positionM} is along the train's route. */
    private final boolean onRoute;
    /** Where the train was when it found out, m (as {@link #positionM}): before the fall when braking for a target. */
    private final double foundAtM;
    /** Model time it found out, s. */
    private final double timeS;
    /** Its speed there, m/s: the speed it could not hold, or the one it stalled at. */
    private final double speedMps;
    /**
     * Its acceleration there, m/s²: at full traction for a stall (not above zero, or too small to reach the crawl
     * speed), at full braking where it cannot hold the speed (above zero: it still speeds up).
     */
    private final double accelerationMps2;

    /**
     * @param train the train, as its host names it
     * @param reason what it could not do
     * @param positionM where, m
     * @param onRoute whether the position is along its route (else ahead of where it was at the calculation)
     * @param foundAtM where the train was when it found out, m (measured as the position)
     * @param timeS model time it found out, s
     * @param speedMps its speed there, m/s
     * @param accelerationMps2 its acceleration there at full traction (a stall) or full braking, m/s²
     */
    public TrainCannotObeyException(String train, Reason reason, double positionM, boolean onRoute, double foundAtM,
                                    double timeS, double speedMps, double accelerationMps2) {
        super(message(train, reason, positionM, onRoute, foundAtM, timeS, speedMps, accelerationMps2));
        this.train = train;
        this.reason = reason;
        this.positionM = positionM;
        this.onRoute = onRoute;
        this.foundAtM = foundAtM;
        this.timeS = timeS;
        this.speedMps = speedMps;
        this.accelerationMps2 = accelerationMps2;
    }

    private static String message(String train, Reason reason, double positionM, boolean onRoute, double foundAtM,
                                  double timeS, double speedMps, double accelerationMps2) {
        String along = onRoute ? "along its route" : "ahead of where it was at the calculation";
        if (reason == Reason.STALL) {
            return String.format(Locale.ROOT, "%s stalls at %.1f m %s at %.3f s: its tractive effort cannot overcome"
                    + " the resistance there (at %.3g m/s full traction gives %.3g m/s^2)", train, positionM, along,
                    timeS, speedMps, accelerationMps2);
        }
        String found = foundAtM == positionM ? String.format(Locale.ROOT, "at %.3f s", timeS)
                : String.format(Locale.ROOT, "found at %.1f m at %.3f s", foundAtM, timeS);
        return String.format(Locale.ROOT, "%s cannot hold %.1f km/h at %.1f m %s (%s): its brakes are weaker than"
                + " the fall there (braking fully it still speeds up by %.3g m/s^2)", train, speedMps * 3.6, positionM,
                along, found, accelerationMps2);
    }

    /** @return the train, as its host names it */
    public String train() {
        return train;
    }

    /** @return what it could not do */
    public Reason reason() {
        return reason;
    }

    /** @return where, m: along its route if {@link #onRoute()}, else ahead of where it was at the calculation */
    public double positionM() {
        return positionM;
    }

    /** @return whether {@link #positionM()} is along the train's route */
    public boolean onRoute() {
        return onRoute;
    }

    /** @return where the train was when it found out, m: before the fall when it could not brake for a target */
    public double foundAtM() {
        return foundAtM;
    }

    /** @return model time it found out, s */
    public double timeS() {
        return timeS;
    }

    /** @return its speed there, m/s */
    public double speedMps() {
        return speedMps;
    }

    /** @return its acceleration there at full traction (a stall) or at full braking, m/s² */
    public double accelerationMps2() {
        return accelerationMps2;
    }
}
