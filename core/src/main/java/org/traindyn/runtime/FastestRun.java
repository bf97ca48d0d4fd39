package org.traindyn.runtime;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.traindyn.driving.Course;
import org.traindyn.driving.Driver;
import org.traindyn.driving.Piece;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.integration.ClosedFormIntegrator;
import org.traindyn.physics.integration.MotionIntegrator;

/**
 * One fastest-run calculation: the shared {@link Driver} drives the train's {@link Course} leg by
 * leg between stops, and every piece is recorded.
 */
final class FastestRun {

    /**
     * Four times the pieces of the longest leg in range seen so far (a 10 km train creeping at 3.3 cm/s for 168 km,
     * 12 days of running time: 4.9 million steps of its speed's 0.106 s time constant): at 10^8 a leg that never
     * ends took minutes and, keeping its trajectory, gigabytes before it was refused.
     */
    private static final long MAX_PIECES_PER_LEG = 20_000_000L;
    /** Pieces of no time in a row that mean the driver is stuck (a few events can end at one instant). */
    private static final int MAX_IDLE_PIECES = 64;

    private final Route route;
    private final double stepS;
    private final Course course;
    private final Driver driver;
    private final PointOfInterestTimes pois;
    private final Trajectory trajectory;
    private final List<TimedPoint> points = new ArrayList<>();
    private final double[] y = new double[MotionIntegrator.STATE_SIZE];
    /** Whether the driver follows the closed forms (its pieces are not cut at steps). */
    private final boolean closedForm;

    private double time;
    private double maxSpeed;

    FastestRun(TrainModel train, Route route, MassModel massModel, double stepS, MotionIntegrator integrator,
               boolean keepTrajectory) {
        this.route = route;
        this.stepS = stepS;
        TrackProfile profile = route.trackProfile();
        this.pois = new PointOfInterestTimes(route, train.lengthM());
        double[] headPois = pois.headPositions();
        double[] extra = new double[route.stops().size() + headPois.length];
        int k = 0;
        for (Route.Stop s : route.stops()) {
            extra[k++] = s.positionM();
        }
        for (double x : headPois) {
            extra[k++] = x;
        }
        this.course = Course.of(train, profile, massModel, route.speedLimitProfile(train.maxSpeedMps(), train.lengthM()),
                extra);
        // With the closed-form method the driver follows the closed forms itself: pieces to their events, not steps.
        this.closedForm = integrator instanceof ClosedFormIntegrator;
        this.driver = closedForm ? Driver.followingClosedForms(integrator) : new Driver(integrator);
        this.trajectory = new Trajectory(new MotionEquation(train, profile.resistance(massModel, train.lengthM())),
                keepTrajectory ? expectedSamples(route, train, stepS, closedForm) : 0,
                keepTrajectory && closedForm ? expectedParts(route) : 0, stepS, keepTrajectory);
    }

    /**
     * A first guess of the samples a run takes, so that the trajectory rarely has to grow: one a step and a few at
     * each section, stop and point integrated; in closed form the ends of pieces alone (its parts are sampled when
     * the trajectory is read).
     */
    private static int expectedSamples(Route route, TrainModel train, double stepS, boolean closedForm) {
        double events = 4.0 * (route.sections().size() + route.stops().size() + route.pointsOfInterest().size());
        if (closedForm) {
            return (int) Math.min(1 << 22, events / 4.0 + 64.0);
        }
        double typicalSpeed = Math.max(5.0, 0.4 * train.maxSpeedMps());
        double estimate = route.lengthM() / typicalSpeed / stepS + events + 64.0;
        return (int) Math.min(1 << 22, estimate);
    }

    /**
     * A first guess of the closed-form parts of a run: a few on each section (a change of gradient, of limit, of
     * the effort's slope), so that the trajectory rarely has to grow (the reference trains on railtoolkit's
     * realworld path, 346 sections: 433 to 938 parts).
     */
    private static int expectedParts(Route route) {
        return (int) Math.min(1 << 22, 3L * route.sections().size() + 64L);
    }

    RunningTimeResult run() {
        Course.Unreachable lim = course.unreachableLimit(route.startM());
        if (lim != null) {
            throw brakesTooWeak(lim);
        }
        y[MotionIntegrator.POSITION] = route.startM();
        trajectory.add(time, route.startM(), 0.0, DrivingMode.STOPPED);
        pois.passedUpTo(route.startM(), time, 0.0, points);
        for (Route.Stop stop : route.stops()) {
            if (stop.positionM() < route.endM()) {
                runLeg(stop.positionM());
                points.add(new TimedPoint(stop.name(), TimedPoint.Kind.STOP, stop.positionM(), time, 0.0,
                        time + stop.dwellS()));
                time += stop.dwellS();
                // Where the train stands: at the stop, or at the one before if it is within rounding of it.
                trajectory.add(time, y[MotionIntegrator.POSITION], 0.0, DrivingMode.STOPPED);
            }
        }
        runLeg(route.endM());
        String last = route.stops().isEmpty() || route.stops().get(route.stops().size() - 1).positionM() < route.endM()
                ? "end" : route.stops().get(route.stops().size() - 1).name();
        points.add(new TimedPoint(last, TimedPoint.Kind.STOP, route.endM(), time, 0.0, time));
        points.sort((a, b) -> Double.compare(a.timeS(), b.timeS()));
        return new RunningTimeResult(time, route.lengthM(), y[MotionIntegrator.WORK], maxSpeed, points, trajectory);
    }

    private static boolean atLegEnd(double positionM, double legEnd) {
        // As the driver compares positions (Course's rounding): a nanometre, or eight ulps at huge chainages.
        return Math.abs(positionM - legEnd) <= Math.max(1e-9, 8.0 * Math.ulp(legEnd));
    }

    /** The run is impossible: not even a train at rest could keep to a limit or stop at a stop ahead. */
    private RunningTimeException brakesTooWeak(Course.Unreachable u) {
        String what = u.targetSpeedMps() == 0.0
                ? String.format(Locale.ROOT, "stop at the stop at %.1f m", u.targetM())
                : String.format(Locale.ROOT, "keep to %.1f km/h at %.1f m", u.targetSpeedMps() * 3.6, u.targetM());
        return new RunningTimeException(RunningTimeException.Reason.BRAKES_TOO_WEAK, u.positionM(),
                u.targetSpeedMps(), String.format(Locale.ROOT, "the train's brakes are too weak for the fall at %.1f m"
                        + " on route '%s': braking fully it still speeds up there (by %.3f m/s^2 at rest), so that even"
                        + " from a standstill it cannot %s; it needs stronger brakes or a gentler fall",
                        u.positionM(), route.name(), u.accelerationMps2(), what));
    }

    private void runLeg(double legEnd) {
        double legStart = y[MotionIntegrator.POSITION];
        course.setStop(legEnd, Course.StopKind.EXACT, legStart, 0.0);
        Course.Unreachable stop = course.unreachableStop(legStart);
        if (stop != null) {
            throw brakesTooWeak(stop);
        }
        int idle = 0;
        for (long n = 0; n < MAX_PIECES_PER_LEG; n++) {
            Piece p = driver.drive(course, y, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, stepS);
            // A piece of no time is an event at the start of a step; a run of them is a loop.
            idle = p.durationS() > 0.0 ? 0 : idle + 1;
            if (idle > MAX_IDLE_PIECES) {
                throw new IllegalStateException(String.format(Locale.ROOT, "internal error: no progress at %.9f m,"
                        + " %.9f m/s on route '%s' (%s)", p.endPositionM(), p.endSpeedMps(), route.name(), p));
            }
            switch (p.ending()) {
                case STALL:
                    throw new RunningTimeException(RunningTimeException.Reason.STALL, p.endPositionM(),
                            p.endSpeedMps(), String.format(Locale.ROOT, "the train stalls at %.1f m on route '%s':"
                                    + " its full tractive effort cannot move it on%s against the resistance there; it"
                                    + " needs more tractive effort or a gentler climb", p.endPositionM(),
                                    route.name(), p.endSpeedMps() > 0.0 ? String.format(Locale.ROOT,
                                            " faster than %s m/s (it creeps at %.3g m/s)", Driver.CRAWL_MPS,
                                            p.endSpeedMps()) : ""));
                case LIMIT_NOT_HELD:
                    throw new RunningTimeException(RunningTimeException.Reason.BRAKES_TOO_WEAK, p.startPositionM(),
                            p.startSpeedMps(), String.format(Locale.ROOT, "the train's brakes cannot hold %.1f km/h at"
                                    + " %.1f m on route '%s': the fall there is steeper than they can hold",
                                    p.startSpeedMps() * 3.6, p.startPositionM(), route.name()));
                default:
                    break;
            }
            if (p.ending() == Piece.Ending.STANDING) {
                if (!atLegEnd(p.endPositionM(), legEnd)) {
                    throw new IllegalStateException(String.format(Locale.ROOT,
                            "internal error: the train stands at %.9f m, not at the stop at %.9f m on route '%s'",
                            p.endPositionM(), legEnd, route.name()));
                }
                trajectory.relabelLast(DrivingMode.STOPPED);
                return;
            }
            if (p.ending() == Piece.Ending.HALT && atLegEnd(p.endPositionM(), legEnd)) {
                // Come to rest at the stop within rounding (a speed of 1e-13 m/s left at it): the arrival.
                y[MotionIntegrator.POSITION] = legEnd;
                if (p.durationS() > 0.0) {
                    trajectory.relabelLast(p.mode(), p.isConstantAcceleration(), p.isAtBalancingSpeed());
                    trajectory.addParts(p, time);
                    time += p.durationS();
                    trajectory.add(time, legEnd, 0.0, DrivingMode.STOPPED);
                    pois.passedUpTo(legEnd, time, 0.0, points);
                }
                trajectory.relabelLast(DrivingMode.STOPPED);
                return;
            }
            if (p.ending() == Piece.Ending.HALT) {
                throw new IllegalStateException(String.format(Locale.ROOT,
                        "internal error: the train comes to rest at %.9f m, not at the stop at %.9f m on route '%s'",
                        p.endPositionM(), legEnd, route.name()));
            }
            trajectory.relabelLast(p.mode(), p.isConstantAcceleration(), p.isAtBalancingSpeed());
            if (p.durationS() > 0.0) {
                trajectory.addParts(p, time);
                time += p.durationS();
                maxSpeed = Math.max(maxSpeed, p.endSpeedMps());
                // A piece in closed form may rise and fall through its stretches: each part is monotone.
                for (int i = 0; i < p.closedFormParts(); i++) {
                    maxSpeed = Math.max(maxSpeed, p.closedFormPart(i).initialSpeedMps());
                }
                trajectory.add(time, p.endPositionM(), p.endSpeedMps(), p.mode());
                pois.passedUpTo(p.endPositionM(), time, p.endSpeedMps(), points);
            }
            if (p.ending() == Piece.Ending.STOPPED_AT_STOP) {
                trajectory.relabelLast(DrivingMode.STOPPED);
                return;
            }
        }
        throw new RunningTimeException(RunningTimeException.Reason.TOO_MANY_STEPS, y[MotionIntegrator.POSITION],
                y[MotionIntegrator.SPEED], String.format(Locale.ROOT, "the calculation of the leg from %.1f m to %.1f m"
                        + " on route '%s' took more than %d steps of at most %s s (it had got to %.1f m at %.3f m/s);"
                        + " a longer step (--step, up to 60 s) makes it shorter", legStart, legEnd, route.name(),
                        MAX_PIECES_PER_LEG, stepS, y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED]));
    }
}
