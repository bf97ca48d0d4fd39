package org.traindyn.host;

import org.traindyn.driving.Course;
import org.traindyn.driving.Driver;
import org.traindyn.driving.Piece;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.motion.MotionChain;
import org.traindyn.physics.motion.MotionPiece;

/**
 * Plans one train's motion from now until the next calculation with the one driving strategy, piece by piece, and
 * says what it found ({@link PeriodPlan}). A host that can be planned again is asked for a re-plan at the end of the
 * first piece as soon as the outcome is settled; the rest of the plan would change nothing for it.
 */
final class PeriodPlanner {

    /** More pieces than any calculation period needs: each piece is an event or one step. */
    private static final int MAX_PIECES_PER_PLAN = 100_000;
    /** More pieces of no time in a row than a change of mode takes: the plan has reached its end. */
    private static final int MAX_IDLE_PIECES = 8;

    /** The longest whole first piece, s: a piece of constant forces is shorter; a cruise with nothing ahead is cut. */
    static final double WHOLE_PIECE_CAP_S = 3600.0;
    /** The longest whole first piece of the next plan, s: {@link #WHOLE_PIECE_CAP_S} unless the engine bounds it. */
    private double wholeCapS = WHOLE_PIECE_CAP_S;
    /** The speed cap of the next plan only (see {@link #capNextPlan}), m/s. */
    private double capNextMps = Double.POSITIVE_INFINITY;

    private final double[] y = new double[MotionIntegrator.STATE_SIZE];
    private final PeriodPlan plan = new PeriodPlan();
    /** The first piece's closed-form parts, copied out of the driver's piece for its chain. */
    private MotionPiece[] parts = new MotionPiece[8];
    private double[] partStartS = new double[8];
    private double[] partStartM = new double[8];
    private double[] partDurationS = new double[8];

    /**
     * Plans a train.
     *
     * @param st the train
     * @param c its course, with its stop point set
     * @param d the driver
     * @param s0 where it is on the course, m
     * @param v0 its speed, m/s
     * @param horizonS how long to plan, s
     * @param maxStepS the longest piece before the host is first commanded, s
     * @param coarse true for a host kept to one command a period (never asked for a re-plan)
     * @param periodKnown whether two calculations have shown the period
     * @param timeS model time now, s (for messages)
     * @param onRoute whether the course runs along the host's route (for messages)
     * @param wholeFirstPiece true to drive the first piece to its natural end (a corner, a limit, a breakpoint, a
     *                        braking point, a halt), however long, for a host that runs it exactly
     * @return the plan (this planner's one object, filled anew)
     * @throws TrainCannotObeyException if the train stalls or cannot hold a limit, naming the place, the time and the
     *     figures
     */
    PeriodPlan plan(HostedTrain st, Course c, Driver d, double s0, double v0, double horizonS, double maxStepS,
                    boolean coarse, boolean periodKnown, double timeS, boolean onRoute, boolean wholeFirstPiece) {
        PeriodPlan p = plan;
        p.reset(s0, v0, horizonS);
        y[MotionIntegrator.POSITION] = s0;
        y[MotionIntegrator.SPEED] = v0;
        y[MotionIntegrator.WORK] = 0.0;
        double tau = 0.0;
        int idle = 0;
        for (int guard = 0; tau < horizonS - 1e-12 && guard < MAX_PIECES_PER_PLAN; guard++) {
            double allowed = !Double.isNaN(p.firstS) ? horizonS - tau
                    : wholeFirstPiece ? (wholeCapS < WHOLE_PIECE_CAP_S ? wholeCapS : Math.max(horizonS, WHOLE_PIECE_CAP_S))
                    : Math.min(horizonS, maxStepS) - tau;
            Piece piece = d.drive(c, y, Math.min(st.requiredMps, capNextMps), allowed, maxStepS);
            if (piece.ending() == Piece.Ending.STALL || piece.ending() == Piece.Ending.LIMIT_NOT_HELD) {
                throw cannotObey(st.train, c, piece, timeS + tau, onRoute);
            }
            double dt = piece.durationS();
            if (!(dt > 0.0)) {
                // A piece of no time changes the driver's mode; many in a row change nothing: far along a route
                // a rest of the period too short to move the position by one ulp gives nothing but these.
                if (++idle > MAX_IDLE_PIECES) {
                    break;
                }
                continue;
            }
            idle = 0;
            if (Double.isNaN(p.firstS) && wholeFirstPiece) {
                if (piece.closedFormParts() == 1 && piece.closedFormPartStartS(0) == 0.0
                        && piece.closedFormPartDurationS(0) == dt) {
                    // One part throughout: the host runs it as it is, no chain to make.
                    p.firstPart = piece.closedFormPart(0);
                } else {
                    p.firstChain = chainOf(piece);
                }
            }
            note(p, c, piece, tau, dt);
            tau += dt;
            if (!p.holds && !coarse && !p.askedReplan && p.firstEndSpeedMps > 0.0 && p.firstS > 1e-6
                    && (p.firstS < horizonS - 1e-9 || !periodKnown)) {
                // The outcome is settled: the host runs the first piece and is planned again at its end. The
                // rest of the plan would change nothing (it only matters to a host that holds or refuses).
                p.askedReplan = true;
                p.willReplan = st.commands.replan(st, p.firstS);
                if (p.willReplan) {
                    break;
                }
            }
        }
        p.endM = y[MotionIntegrator.POSITION];
        p.endSpeedMps = y[MotionIntegrator.SPEED];
        wholeCapS = WHOLE_PIECE_CAP_S;
        capNextMps = Double.POSITIVE_INFINITY;
        return p;
    }

    /**
     * Bounds the whole first piece of the next plan only (a cruise of a follower, to where it would come near the
     * curve of its lead).
     *
     * @param capS the longest it may run, s, &gt; 0
     */
    void boundNextWholePiece(double capS) {
        wholeCapS = capS;
    }

    /**
     * Caps the speed of the next plan only, below the required speed (a follower's speed to hold behind the motion
     * of the train ahead).
     *
     * @param speedMps the cap, m/s, &gt;= 0
     */
    void capNextPlan(double speedMps) {
        capNextMps = speedMps;
    }

    /** The piece's closed-form parts as a chain, or null if it has none (the driver's piece is reused: copied). */
    private MotionChain chainOf(Piece piece) {
        int n = piece.closedFormParts();
        if (n == 0) {
            return null;
        }
        if (parts.length < n) {
            parts = new MotionPiece[2 * n];
            partStartS = new double[2 * n];
            partStartM = new double[2 * n];
            partDurationS = new double[2 * n];
        }
        for (int i = 0; i < n; i++) {
            parts[i] = piece.closedFormPart(i);
            partStartS[i] = piece.closedFormPartStartS(i);
            partStartM[i] = piece.closedFormPartStartM(i);
            partDurationS[i] = piece.closedFormPartDurationS(i);
        }
        MotionChain chain = MotionChain.of(parts, partStartS, partStartM, partDurationS, n, piece.endPositionM(),
                piece.endSpeedMps());
        java.util.Arrays.fill(parts, 0, n, null);
        return chain;
    }

    /** Notes what a piece of time tells: the first piece, a change from holding, the braking point, the halt. */
    private static void note(PeriodPlan p, Course c, Piece piece, double tau, double dt) {
        if (Double.isNaN(p.firstS)) {
            p.firstS = dt;
            p.firstEndSpeedMps = piece.endSpeedMps();
            p.firstEndM = piece.endPositionM();
            p.firstMode = piece.mode();
            p.firstConstantAcceleration = piece.isConstantAcceleration();
            p.commitmentAfterFirst = c.commitment();
        } else if ((piece.mode() != DrivingMode.CRUISING && piece.mode() != DrivingMode.STOPPED)
                || piece.endSpeedMps() != p.firstEndSpeedMps) {
            p.holds = false;
        }
        if (Double.isNaN(p.brakingFromS) && piece.mode() == DrivingMode.BRAKING) {
            p.brakingFromS = tau;
            p.brakingFromM = piece.startPositionM();
            p.brakingFromMps = piece.startSpeedMps();
        }
        if (Double.isNaN(p.haltS) && piece.endSpeedMps() == 0.0) {
            p.haltS = piece.mode() == DrivingMode.STOPPED ? tau : tau + dt;
            p.haltM = piece.endPositionM();
        }
        p.haltedAtStop |= piece.ending() == Piece.Ending.STOPPED_AT_STOP;
    }

    private static TrainCannotObeyException cannotObey(TrainHost train, Course c, Piece p, double timeS,
                                                       boolean onRoute) {
        boolean stall = p.ending() == Piece.Ending.STALL;
        double found = p.startPositionM();
        double at = found;
        double v = p.startSpeedMps();
        double a = c.breakdown(stall ? DrivingMode.ACCELERATING : DrivingMode.BRAKING, at, v).accelerationMps2();
        if (!stall && !(a > 0.0)) {
            // Found out where it stands: even a standstill there cannot be braked to its target beyond a fall.
            double fall = c.fallSteeperThanTheBrakesAfter(at, v);
            if (!Double.isNaN(fall)) {
                double probe = Math.nextUp(fall);
                at = fall;
                a = c.breakdown(DrivingMode.BRAKING, probe, v).accelerationMps2();
            }
        }
        return new TrainCannotObeyException(String.valueOf(train), stall ? TrainCannotObeyException.Reason.STALL
                : TrainCannotObeyException.Reason.LIMIT_NOT_HELD, at, onRoute, found, timeS, v, a);
    }
}
