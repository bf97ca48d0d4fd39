package org.traindyn;

import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.ConstantDecelerationBraking;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionEvent;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;

/**
 * Plans one train's motion over one calculation period from its present speed: which driving mode
 * applies, when it changes (reaching the required speed, a braking point, a change of track
 * resistance, a halt), and the speed at the first change. Positions are relative to the head at
 * the start of the period. One planner serves all trains of a {@link TrainDynamics} in turn.
 */
final class SpeedPlanner {

    private static final double EPS_SPEED = 1e-9;
    /** Braking for a stop point is released when it needs less than this share of the service deceleration. */
    private static final double RELEASE_FRACTION = 0.5;
    private static final int POSITION_EVENT = 0;
    private static final int SPEED_EVENT = 1;
    private static final int BRAKE_EVENT = 2;

    private final MotionPropagator propagator;
    private final double maxStepS;
    private final double[] y = new double[MotionIntegrator.STATE_SIZE];
    private final MotionEvent[] events;

    private MotionEquation eq;
    private WindowTrack track;
    private double nextPosition;
    private double speedTarget;
    private double stopAtM;
    private double availableDeceleration;
    private boolean brakeWatch;
    /** The acceleration when holding the required speed, from the last {@link #chooseMode} that chose to cruise. */
    private double cruiseAcceleration = Double.NaN;
    /** Once braking for the stop point has begun it goes on to the halt: no release and re-apply. */
    boolean targetBraking;
    /** {@link #targetBraking} when the first piece ended: what a host that runs only that piece has done. */
    boolean targetBrakingAfterFirstPiece;

    /** Result of the last plan: duration, speed and mode of its first piece, speed at its end. */
    double firstPieceS;
    double firstPieceEndSpeed;
    DrivingMode firstMode;
    double endSpeed;
    double endPosition;
    boolean halted;
    /** Time into the period at which the train came to rest, s (NaN if it did not). */
    double haltS;
    /** True when after the first piece the train only holds the speed it ended with. */
    boolean holdsAfterFirstPiece;

    SpeedPlanner(MotionIntegrator integrator, double maxStepS) {
        this.propagator = new MotionPropagator(integrator);
        this.maxStepS = maxStepS;
        this.events = new MotionEvent[] {
            MotionEvent.when("track change", (s, v) -> s - nextPosition, (s, v, a) -> v),
            MotionEvent.when("required speed", (s, v) -> v - speedTarget, (s, v, a) -> a),
            MotionEvent.when("braking point", (s, v) -> brakeWatch ? brakingMargin(s, v) : -1.0),
        };
    }

    /** Positive once the train must brake to stand at the stop point. */
    private double brakingMargin(double s, double v) {
        return v * v - 2.0 * availableDeceleration * (stopAtM - s);
    }

    /**
     * Plans a period.
     *
     * @param equation the train's forces (its track view is {@code window})
     * @param window the track around the train, relative to the head
     * @param speedMps present speed
     * @param requiredMps speed asked for by accelerate()
     * @param stopping stop() was called: brake to a halt
     * @param distanceToStopM where the train must stand, m ahead (+∞ if nowhere)
     * @param horizonS length of the period, s
     * @param alreadyBrakingToStop the last plan had begun braking for the stop point
     * @param firstPieceCapS the first piece ends here at the latest, s: a host that can be planned
     *                       again then follows the traction curve more closely than one constant
     *                       acceleration per period allows
     */
    void plan(MotionEquation equation, WindowTrack window, double speedMps, double requiredMps, boolean stopping,
              double distanceToStopM, double horizonS, boolean alreadyBrakingToStop, double firstPieceCapS) {
        this.targetBraking = alreadyBrakingToStop;
        this.eq = equation;
        this.track = window;
        this.stopAtM = distanceToStopM;
        y[MotionIntegrator.POSITION] = 0.0;
        y[MotionIntegrator.SPEED] = speedMps;
        y[MotionIntegrator.WORK] = 0.0;
        firstPieceS = Double.NaN;
        firstMode = null;
        halted = false;
        haltS = Double.NaN;
        holdsAfterFirstPiece = true;
        double tau = 0.0;
        int guard = 0;
        while (tau < horizonS - 1e-12 && guard++ < 10_000) {
            double s = y[MotionIntegrator.POSITION];
            double v = y[MotionIntegrator.SPEED];
            DrivingMode mode = chooseMode(s, v, requiredMps, stopping);
            if (firstMode == null) {
                firstMode = mode;
            } else if (!Double.isNaN(firstPieceS) && mode != DrivingMode.CRUISING && mode != DrivingMode.STOPPED) {
                holdsAfterFirstPiece = false;
            }
            double dt;
            boolean pieceEnds;
            if (mode == DrivingMode.STOPPED) {
                y[MotionIntegrator.SPEED] = 0.0;
                dt = horizonS - tau;
                pieceEnds = false;
                halted = true;
            } else if (mode == DrivingMode.BRAKING && targetBraking) {
                dt = brakeToStopPoint(available(horizonS, tau, firstPieceCapS));
                pieceEnds = y[MotionIntegrator.SPEED] == 0.0;
                halted = pieceEnds;
            } else {
                dt = integrate(mode, s, requiredMps, stopping, available(horizonS, tau, firstPieceCapS));
                pieceEnds = lastEvent() != MotionPropagator.NO_EVENT;
                if (lastEvent() == MotionPropagator.HALT) {
                    halted = true;
                }
            }
            if (halted && Double.isNaN(haltS)) {
                haltS = mode == DrivingMode.STOPPED ? tau : tau + dt;
            }
            tau += dt;
            if (Double.isNaN(firstPieceS) && (pieceEnds || tau >= horizonS - 1e-12 || tau >= firstPieceCapS - 1e-12)) {
                targetBrakingAfterFirstPiece = targetBraking;
                firstPieceS = tau;
                firstPieceEndSpeed = y[MotionIntegrator.SPEED];
            }
        }
        endSpeed = y[MotionIntegrator.SPEED];
        holdsAfterFirstPiece &= endSpeed == firstPieceEndSpeed || Double.isNaN(firstPieceS);
        endPosition = y[MotionIntegrator.POSITION];
        if (Double.isNaN(firstPieceS)) {
            firstPieceS = horizonS;
            firstPieceEndSpeed = endSpeed;
        }
    }

    /** Time left in the period, or in the first piece while it is capped. */
    private double available(double horizonS, double tau, double firstPieceCapS) {
        double left = horizonS - tau;
        return Double.isNaN(firstPieceS) ? Math.min(left, firstPieceCapS - tau) : left;
    }

    private DrivingMode chooseMode(double s, double v, double requiredMps, boolean stopping) {
        availableDeceleration = availableDeceleration(s, v);
        if (stopping) {
            return v > 0.0 ? DrivingMode.BRAKING : DrivingMode.STOPPED;
        }
        double toStop = stopAtM - s;
        if (targetBraking && (!(toStop > 1e-9) || v <= 0.0
                || v * v / (2.0 * toStop) < RELEASE_FRACTION * availableDeceleration)) {
            // Standing at the stop point, or it has moved well ahead (the train in front left).
            targetBraking = toStop > 1e-9 && v > 0.0 && Double.isFinite(toStop)
                    && v * v / (2.0 * toStop) >= RELEASE_FRACTION * availableDeceleration;
        }
        if (toStop <= 1e-9) {
            targetBraking = false;
            if (v > 0.0) {
                // Overrun of a stop point that moved back under the train: brake as hard as the brakes allow.
                return DrivingMode.BRAKING;
            }
            return DrivingMode.STOPPED;
        }
        if (targetBraking || (Double.isFinite(toStop) && v > 0.0
                && v * v >= 2.0 * availableDeceleration * toStop * (1.0 - 1e-9))) {
            targetBraking = true;
            return DrivingMode.BRAKING;
        }
        if (v < requiredMps - EPS_SPEED) {
            return DrivingMode.ACCELERATING;
        }
        if (v > requiredMps + EPS_SPEED) {
            return DrivingMode.BRAKING;
        }
        if (requiredMps == 0.0) {
            return DrivingMode.STOPPED;
        }
        y[MotionIntegrator.SPEED] = requiredMps;
        cruiseAcceleration = eq.acceleration(DrivingMode.CRUISING, s, requiredMps);
        return cruiseAcceleration < 0.0 ? DrivingMode.ACCELERATING : DrivingMode.CRUISING;
    }

    /** Service braking available at the state, m/s², positive. */
    private double availableDeceleration(double s, double v) {
        BrakingModel braking = eq.train().braking();
        if (braking instanceof ConstantDecelerationBraking) {
            return ((ConstantDecelerationBraking) braking).decelerationMps2();
        }
        return Math.max(1e-3, -eq.acceleration(DrivingMode.BRAKING, s, v));
    }

    /**
     * Past the braking point the driver applies just the deceleration that stands the train at the
     * stop point, v²/(2·d): constant, so the halt is exact and there is no creeping.
     */
    private double brakeToStopPoint(double availableS) {
        double s = y[MotionIntegrator.POSITION];
        double v = y[MotionIntegrator.SPEED];
        double d = stopAtM - s;
        double decel = v * v / (2.0 * d);
        double tHalt = v / decel;
        if (tHalt <= availableS) {
            y[MotionIntegrator.POSITION] = stopAtM;
            y[MotionIntegrator.SPEED] = 0.0;
            return tHalt;
        }
        double v1 = v - decel * availableS;
        y[MotionIntegrator.POSITION] = s + 0.5 * (v + v1) * availableS;
        y[MotionIntegrator.SPEED] = v1;
        return availableS;
    }

    /** {@link #integrate}'s last outcome when it took the exact shortcut for a cruise. */
    private int cruiseEvent = MotionPropagator.NO_EVENT;

    /**
     * Holding a speed where the forces balance is exact without integration: the train runs at
     * constant speed to the next change of track, its braking point or the end of the period.
     */
    private double cruise(double s, double v, double availableS) {
        double dt = availableS;
        cruiseEvent = MotionPropagator.NO_EVENT;
        double toNext = (nextPosition - s) / v;
        if (toNext < dt) {
            dt = toNext;
            cruiseEvent = POSITION_EVENT;
        }
        if (Double.isFinite(stopAtM)) {
            double brakingPoint = stopAtM - v * v / (2.0 * availableDeceleration);
            double toBrake = (brakingPoint - s) / v;
            if (toBrake < dt) {
                dt = Math.max(0.0, toBrake);
                cruiseEvent = BRAKE_EVENT;
            }
        }
        y[MotionIntegrator.POSITION] = cruiseEvent == POSITION_EVENT ? nextPosition : s + v * dt;
        return dt;
    }

    /** @return the event that ended the last integration or cruise */
    int lastEvent() {
        return cruiseEvent != Integer.MIN_VALUE ? cruiseEvent : propagator.lastEvent();
    }

    private double integrate(DrivingMode mode, double s, double requiredMps, boolean stopping, double availableS) {
        nextPosition = Math.min(track.nextBreakpointAfter(s), Double.MAX_VALUE);
        double v0 = y[MotionIntegrator.SPEED];
        // chooseMode has just evaluated the cruise at this very state.
        if (mode == DrivingMode.CRUISING && v0 > 0.0 && cruiseAcceleration == 0.0) {
            return cruise(s, v0, availableS);
        }
        cruiseEvent = Integer.MIN_VALUE;
        track.limitTo(nextPosition);
        speedTarget = mode == DrivingMode.ACCELERATING || (mode == DrivingMode.BRAKING && !stopping)
                ? requiredMps : Double.NaN;
        if (Double.isNaN(speedTarget)) {
            speedTarget = Double.POSITIVE_INFINITY;
        }
        brakeWatch = Double.isFinite(stopAtM) && mode != DrivingMode.BRAKING;
        double dt = propagator.advance(eq, mode, y, Math.min(availableS, maxStepS), events);
        int event = propagator.lastEvent();
        if (event == POSITION_EVENT) {
            y[MotionIntegrator.POSITION] = nextPosition;
        } else if (event == SPEED_EVENT) {
            y[MotionIntegrator.SPEED] = requiredMps;
        }
        track.limitTo(Double.POSITIVE_INFINITY);
        return dt;
    }
}
