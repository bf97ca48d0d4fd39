package org.traindyn.host;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.motion.MotionChain;
import org.traindyn.physics.motion.MotionPiece;

/**
 * What a plan of one train until the next calculation found (see {@link PeriodPlanner}): the first piece, the halt,
 * the braking point, whether the plan holds one speed, and whether the host was asked for a re-plan. One object per
 * planner, filled anew by each plan (a calculation allocates nothing). Positions are in the course's distances, m;
 * times from the start of the plan, s.
 */
final class PeriodPlan {

    /** The train's place and speed at the start, m and m/s. */
    double startM;
    double startSpeedMps;
    /** How long the plan runs, s. */
    double horizonS;
    /** The first piece of time: its duration, end speed and end position (NaN if there was none). */
    double firstS;
    double firstEndSpeedMps;
    double firstEndM;
    /** The driver's mode in the first piece (null if there was none). */
    DrivingMode firstMode;
    /**
     * The first piece as the chain of closed forms the driver followed, or null (integrated, none, or one part); the
     * one part it followed throughout, or null.
     */
    MotionChain firstChain;
    MotionPiece firstPart;
    /** True if the first piece changes the speed at a constant rate (a cruise, a landing). */
    boolean firstConstantAcceleration;
    /** The course's commitment after the first piece (restored when the host runs only that piece). */
    int commitmentAfterFirst;
    /** True while every piece after the first cruises (or stands) at the first piece's end speed. */
    boolean holds;
    /** When and where the train first stands, s and m (NaN if it does not within the plan). */
    double haltS;
    double haltM;
    /** True if a piece ended with the train standing at its stop point. */
    boolean haltedAtStop;
    /** When, where and at what speed braking began, s, m and m/s (NaN if it does not). */
    double brakingFromS;
    double brakingFromM;
    double brakingFromMps;
    /** Whether the host was asked for a re-plan at the end of the first piece, and what it answered. */
    boolean askedReplan;
    boolean willReplan;
    /** Where and at what speed the plan ends, m and m/s. */
    double endM;
    double endSpeedMps;

    void reset(double s0, double v0, double horizon) {
        startM = s0;
        startSpeedMps = v0;
        horizonS = horizon;
        firstS = Double.NaN;
        firstEndSpeedMps = Double.NaN;
        firstEndM = Double.NaN;
        firstMode = null;
        firstConstantAcceleration = false;
        firstChain = null;
        firstPart = null;
        commitmentAfterFirst = 0;
        holds = true;
        haltS = Double.NaN;
        haltM = Double.NaN;
        haltedAtStop = false;
        brakingFromS = Double.NaN;
        brakingFromM = Double.NaN;
        brakingFromMps = Double.NaN;
        askedReplan = false;
        willReplan = false;
        endM = s0;
        endSpeedMps = v0;
    }

    /**
     * @param periodKnown whether two calculations have shown the period
     * @return true if the first piece ends within the plan (or the period is still a guess): the host may run just
     *     that piece
     */
    boolean firstPieceEndsWithin(boolean periodKnown) {
        return !Double.isNaN(firstS) && (firstS < horizonS - 1e-9 || !periodKnown) && firstS > 1e-6;
    }
}
