package org.traindyn.runtime;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.integration.MotionEvent;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;

/**
 * One fastest-run calculation: integrates forward in time, leg by leg between stops, and switches
 * driving mode at events located exactly (reaching the limit, a braking curve, a breakpoint).
 */
final class FastestRun {

    private static final double EPS_SPEED = 1e-9;
    private static final double EPS_POSITION = 1e-9;
    /** A braked train halting this close before its stop is taken to stand at it, m. */
    private static final double STOP_TOLERANCE_M = 0.01;
    private static final int POSITION_EVENT = 0;
    private static final int SPEED_EVENT = 1;
    private static final int BRAKE_EVENT = 2;

    private final TrainModel train;
    private final Route route;
    private final double stepS;
    private final MotionEquation eq;
    private final OneSidedTrack track;
    /** Braking curves are integrated backwards, across breakpoints, so they read the track as it is. */
    private final MotionEquation brakingEq;
    private final MotionPropagator propagator;
    private final SpeedLimitProfile limits;
    private final double[] breakpoints;
    private final double[] trackBreakpoints;
    private final PointOfInterestTimes pois;
    private final Trajectory trajectory;
    private final List<TimedPoint> points = new ArrayList<>();
    private final double[] y = new double[MotionIntegrator.STATE_SIZE];
    private final MotionEvent[] events;
    private final boolean pointMass;

    private double time;
    private double maxSpeed;
    private DrivingMode mode = DrivingMode.STOPPED;
    private int limitIndex;
    private int breakpointIndex;
    private BrakingEnvelope envelope;
    private double nextPosition;
    private double speedTarget;
    private boolean brakeWatch;

    FastestRun(TrainModel train, Route route, MassModel massModel, double stepS, MotionIntegrator integrator) {
        this.train = train;
        this.route = route;
        this.stepS = stepS;
        TrackProfile profile = route.trackProfile();
        this.track = new OneSidedTrack(profile.resistance(massModel, train.lengthM()));
        this.eq = new MotionEquation(train, track);
        this.brakingEq = new MotionEquation(train, profile.resistance(massModel, train.lengthM()));
        this.propagator = new MotionPropagator(integrator);
        this.trajectory = new Trajectory(new MotionEquation(train, profile.resistance(massModel, train.lengthM())),
                expectedSamples(route, train, stepS));
        this.pointMass = massModel == MassModel.POINT_MASS;
        this.limits = SpeedLimitProfile.of(route, train.maxSpeedMps(), train.lengthM());
        this.pois = new PointOfInterestTimes(route, train.lengthM());
        this.trackBreakpoints = trackBreakpoints(profile, massModel, train.lengthM());
        this.breakpoints = allBreakpoints();
        this.events = new MotionEvent[] {
            MotionEvent.when("breakpoint", (s, v) -> s - nextPosition, (s, v, a) -> v),
            MotionEvent.when("limit reached", (s, v) -> v - speedTarget, (s, v, a) -> a),
            MotionEvent.when("braking point", (s, v) -> brakeWatch ? v - envelope.speedAt(s) : -1.0),
        };
    }

    /** A first guess of the samples a run takes, so that the trajectory rarely has to grow. */
    private static int expectedSamples(Route route, TrainModel train, double stepS) {
        double typicalSpeed = Math.max(5.0, 0.4 * train.maxSpeedMps());
        double estimate = route.lengthM() / typicalSpeed / stepS + 4.0 * route.sections().size()
                + 4.0 * route.stops().size() + 64.0;
        return (int) Math.min(1 << 22, estimate);
    }

    private static double[] trackBreakpoints(TrackProfile profile, MassModel massModel, double lengthM) {
        double[] x = profile.breakpointsM();
        if (massModel == MassModel.POINT_MASS) {
            return x;
        }
        // The strip's resistance changes slope when the rear passes a change too.
        double[] both = Arrays.copyOf(x, 2 * x.length);
        for (int i = 0; i < x.length; i++) {
            both[x.length + i] = x[i] + lengthM;
        }
        Arrays.sort(both);
        return both;
    }

    private double[] allBreakpoints() {
        double start = route.startM();
        double end = route.endM();
        double[] headPois = pois.headPositions();
        double[] all = new double[limits.size() + trackBreakpoints.length + route.stops().size() + headPois.length + 1];
        int k = 0;
        for (int i = 0; i < limits.size(); i++) {
            all[k++] = limits.startM(i);
        }
        for (double x : trackBreakpoints) {
            all[k++] = x;
        }
        for (Route.Stop s : route.stops()) {
            all[k++] = s.positionM();
        }
        for (double x : headPois) {
            all[k++] = x;
        }
        all[k] = end;
        double[] sorted = Arrays.stream(all).sorted().distinct().toArray();
        int from = 0;
        while (from < sorted.length && sorted[from] <= start) {
            from++;
        }
        int to = sorted.length;
        while (to > from && sorted[to - 1] > end) {
            to--;
        }
        return Arrays.copyOfRange(sorted, from, to);
    }

    RunningTimeResult run() {
        y[MotionIntegrator.POSITION] = route.startM();
        record();
        pois.passedUpTo(route.startM(), time, 0.0, points);
        for (Route.Stop stop : route.stops()) {
            if (stop.positionM() < route.endM()) {
                runLeg(stop.positionM());
                points.add(new TimedPoint(stop.name(), TimedPoint.Kind.STOP, stop.positionM(), time, 0.0,
                        time + stop.dwellS()));
                time += stop.dwellS();
                record();
            }
        }
        runLeg(route.endM());
        String last = route.stops().isEmpty() || route.stops().get(route.stops().size() - 1).positionM() < route.endM()
                ? "end" : route.stops().get(route.stops().size() - 1).name();
        points.add(new TimedPoint(last, TimedPoint.Kind.STOP, route.endM(), time, 0.0, time));
        points.sort((a, b) -> Double.compare(a.timeS(), b.timeS()));
        return new RunningTimeResult(time, route.lengthM(), y[MotionIntegrator.WORK], maxSpeed, points, trajectory);
    }

    private void runLeg(double legEnd) {
        envelope = BrakingEnvelope.of(brakingTargets(y[MotionIntegrator.POSITION], legEnd));
        mode = DrivingMode.ACCELERATING;
        double brakingTarget = Double.NaN;
        while (true) {
            double s = y[MotionIntegrator.POSITION];
            while (breakpointIndex < breakpoints.length && breakpoints[breakpointIndex] <= s + EPS_POSITION) {
                breakpointIndex++;
            }
            nextPosition = breakpoints[Math.min(breakpointIndex, breakpoints.length - 1)];
            track.limitTo(nextPosition);
            limitIndex = limits.indexAt(s + EPS_POSITION, limitIndex);
            double limit = limits.limitMps(limitIndex);
            BrakingCurve curve = envelope.advanceTo(s + EPS_POSITION);
            if (mode != DrivingMode.BRAKING) {
                chooseMode(s, limit);
                if (mode == DrivingMode.BRAKING) {
                    brakingTarget = curve.targetM;
                }
            }
            trajectory.relabelLast(mode);
            speedTarget = mode == DrivingMode.ACCELERATING ? limit : Double.POSITIVE_INFINITY;
            brakeWatch = mode != DrivingMode.BRAKING;
            time += propagator.advance(eq, mode, y, stepLength(s), events);
            int event = propagator.lastEvent();
            if (event == POSITION_EVENT) {
                y[MotionIntegrator.POSITION] = nextPosition;
            } else if (event == SPEED_EVENT) {
                y[MotionIntegrator.SPEED] = limit;
            }
            maxSpeed = Math.max(maxSpeed, y[MotionIntegrator.SPEED]);
            pois.passedUpTo(y[MotionIntegrator.POSITION], time, y[MotionIntegrator.SPEED], points);
            if (event == MotionPropagator.HALT) {
                if (legEnd - y[MotionIntegrator.POSITION] <= STOP_TOLERANCE_M) {
                    finishLeg(legEnd);
                    return;
                }
                if (mode != DrivingMode.BRAKING) {
                    throw stall();
                }
                mode = DrivingMode.ACCELERATING;
            } else if (mode == DrivingMode.BRAKING && event == POSITION_EVENT && nextPosition >= brakingTarget) {
                if (brakingTarget >= legEnd) {
                    finishLeg(legEnd);
                    return;
                }
                if (Math.abs(y[MotionIntegrator.SPEED] - curve.targetSpeedMps) < 1e-6) {
                    y[MotionIntegrator.SPEED] = curve.targetSpeedMps;
                }
                mode = DrivingMode.CRUISING;
            } else if (event == SPEED_EVENT) {
                mode = DrivingMode.CRUISING;
            } else if (event == BRAKE_EVENT) {
                mode = DrivingMode.BRAKING;
                brakingTarget = curve.targetM;
            }
            record();
        }
    }

    /**
     * Holding a speed on a point mass is exact for any step (the acceleration stays zero until the
     * next breakpoint), so a cruise is crossed in one step; the braking point inside it is still
     * located exactly.
     */
    private double stepLength(double s) {
        double v = y[MotionIntegrator.SPEED];
        if (pointMass && mode == DrivingMode.CRUISING && v > 0.0
                && eq.acceleration(DrivingMode.CRUISING, s, v) == 0.0) {
            return Math.max(stepS, (nextPosition - s) / v * (1.0 + 1e-9) + 1e-9);
        }
        return stepS;
    }

    /** Decides between braking, holding the limit and full traction at the start of a step. */
    private void chooseMode(double s, double limit) {
        double v = y[MotionIntegrator.SPEED];
        if (v > 0.0 && v >= envelope.speedAt(s) - EPS_SPEED) {
            mode = DrivingMode.BRAKING;
            return;
        }
        if (v >= limit - EPS_SPEED) {
            y[MotionIntegrator.SPEED] = Math.min(v, limit);
            mode = eq.acceleration(DrivingMode.CRUISING, s, limit) < 0.0 ? DrivingMode.ACCELERATING : DrivingMode.CRUISING;
            return;
        }
        mode = DrivingMode.ACCELERATING;
    }

    private void finishLeg(double legEnd) {
        y[MotionIntegrator.POSITION] = legEnd;
        y[MotionIntegrator.SPEED] = 0.0;
        mode = DrivingMode.STOPPED;
        pois.passedUpTo(legEnd, time, 0.0, points);
        record();
    }

    private RunningTimeException stall() {
        return new RunningTimeException(String.format(Locale.ROOT,
                "train stalls at %.1f m on route '%s': its tractive effort cannot overcome the resistance there",
                y[MotionIntegrator.POSITION], route.name()));
    }

    /** Lower limits ahead within the leg, and the leg's stop, as braking curves. */
    private List<BrakingCurve> brakingTargets(double from, double legEnd) {
        List<BrakingCurve> targets = new ArrayList<>();
        double cap = 0.0;
        for (int i = 0; i < limits.size(); i++) {
            cap = Math.max(cap, limits.limitMps(i));
        }
        cap *= 1.01;
        for (int i = 1; i < limits.size(); i++) {
            double x = limits.startM(i);
            if (x > from && x < legEnd && limits.limitMps(i) < limits.limitMps(i - 1)) {
                targets.add(BrakingCurve.of(brakingEq, x, limits.limitMps(i), from, cap, trackBreakpoints));
            }
        }
        targets.add(BrakingCurve.of(brakingEq, legEnd, 0.0, from, cap, trackBreakpoints));
        return targets;
    }

    private void record() {
        trajectory.add(time, y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED], mode);
    }
}
