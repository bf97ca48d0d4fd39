package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.LIMIT_MPS;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.testing.Tolerances;

/**
 * The invariants every running-time result must meet, whatever the input in range, checked against
 * the route and the train independently of the calculator's own bookkeeping (the limits are
 * recomputed from the sections, each step is taken again from its first sample):
 * <ul>
 * <li>no NaN, no negative speed; time and position never go back;</li>
 * <li>each step's distance matches its speeds: pieces at constant speed or constant deceleration move by the
 *     mean speed exactly; an integrated step ends where one step of the case's own method from its first
 *     sample ends (the paper's Euler scheme: exactly the mean speed), to rounding and the root finder's
 *     tolerance, or, braking along a braking curve, within the method's own error (measured against eight
 *     RK4 sub-steps);</li>
 * <li>the reported maximum speed is the largest sample;</li>
 * <li>no limit is exceeded, at samples nor inside a step (eight RK4 sub-steps, in closed form none longer than RK4's
 *     cap either), under the head nor before the rear has cleared a restriction, by more than
 *     {@link Tolerances#LIMIT_MPS};</li>
 * <li>every stop and the end are reached at exactly 0 m/s at exactly their position, and the train is at rest
 *     nowhere else; every point of interest is timed at the sample where the head is at it (rear points: one
 *     train length beyond);</li>
 * <li>the work is bounded: every step is as long as the step and its caps allow, but for a number of events
 *     bounded by the breakpoints and the corners of the tractive effort.</li>
 * </ul>
 * Determinism is checked by {@link #sameResult}.
 */
public final class RunInvariants {

    private static final int SUBSTEPS = 8;

    private final TrainModel train;
    private final Route route;
    private final MassModel massModel;
    private final String integrator;
    private final double stepS;
    private final double[] sectionStart;
    private final double[] sectionEnd;
    private final double[] sectionLimit;
    private final double[] breakpoints;
    private final ClampedTrack track;
    private final MotionEquation equation;
    private final MotionIntegrator rk4 = new RungeKutta4Integrator();
    private final MotionIntegrator own;
    private final List<String> violations = new ArrayList<>();
    /** Steps shorter than the step and its caps allow: ended by an event. */
    private long shortSteps;
    /** Speeds of the tractive-effort table (its corners). */
    private final int corners;
    /**
     * The largest share of its tolerance by which a step differs from one step of the case's own method from its
     * first sample: what {@link #checkStep} asserts (at most 1), for the reports.
     */
    double worstShareOfTolerance;
    /**
     * The largest integration error of a step of a fourth- or fifth-order method (RK4, Dormand-Prince) against
     * eight RK4 sub-steps, for the reports: the methods' own error at the steps they are allowed. The paper's Euler
     * scheme is first order: at a 60 s step its error is the scheme's (108 m from 5.6 to 34.5 m/s in one step,
     * seed 1505) and says nothing about the calculation; it is not measured.
     */
    double worstPositionM;
    double worstSpeedMps;

    RunInvariants(TrainModel train, Route route, MassModel massModel, String integrator, double stepS) {
        this.train = train;
        this.route = route;
        this.massModel = massModel;
        this.integrator = integrator;
        this.stepS = stepS;
        this.own = RandomScenario.integratorFactory(integrator).get();
        this.corners = train.tractiveEffort() instanceof org.traindyn.physics.TabulatedTractiveEffort
                ? ((org.traindyn.physics.TabulatedTractiveEffort) train.tractiveEffort()).speedsMps().length : 0;
        int n = route.sections().size();
        sectionStart = new double[n];
        sectionEnd = new double[n];
        sectionLimit = new double[n];
        for (int i = 0; i < n; i++) {
            Route.Section s = route.sections().get(i);
            sectionStart[i] = s.startM();
            sectionEnd[i] = s.endM();
            sectionLimit[i] = Math.min(s.speedLimit().toMps(), train.maxSpeedMps());
        }
        double[] x = route.trackProfile().breakpointsM();
        if (massModel == MassModel.HOMOGENEOUS_STRIP) {
            double[] both = Arrays.copyOf(x, 2 * x.length);
            for (int i = 0; i < x.length; i++) {
                both[x.length + i] = x[i] + train.lengthM();
            }
            x = both;
        }
        // Every place where the calculation ends a step: changes of track resistance and of the limit, stops,
        // points of interest (rear points one train length on), the end.
        double[] extra = new double[route.stops().size() + route.pointsOfInterest().size() + 1];
        int k = 0;
        for (Route.Stop st : route.stops()) {
            extra[k++] = st.positionM();
        }
        for (Route.PointOfInterest p : route.pointsOfInterest()) {
            extra[k++] = p.measuredAt() == Route.Measure.REAR ? p.positionM() + train.lengthM() : p.positionM();
        }
        extra[k] = route.endM();
        org.traindyn.driving.SpeedLimitProfile lp = route.speedLimitProfile(train.maxSpeedMps(), train.lengthM());
        double[] starts = new double[lp.size()];
        for (int j = 0; j < lp.size(); j++) {
            starts[j] = lp.startM(j);
        }
        breakpoints = java.util.stream.DoubleStream.concat(java.util.stream.DoubleStream.concat(
                Arrays.stream(x), Arrays.stream(extra)), Arrays.stream(starts)).sorted().distinct().toArray();
        track = new ClampedTrack(route.trackProfile().resistance(massModel, train.lengthM()));
        equation = new MotionEquation(train, track);
    }

    /**
     * Asserts that a run keeps every invariant.
     *
     * @param train the train
     * @param route the route
     * @param calc the calculator that ran it (its mass model and step)
     * @param integrator its integrator's name ("exact" for the closed form, the default; "rk4", "euler", "dp")
     * @param r the run
     */
    public static void assertHolds(TrainModel train, Route route, RunningTimeCalculator calc, String integrator,
                                   RunningTimeResult r) {
        RunInvariants inv = new RunInvariants(train, route, calc.massModel(), integrator, calc.stepS());
        inv.check(r);
        assertTrue(inv.violations().isEmpty(), String.join("\n", inv.violations()));
    }

    /** @return the violations found so far, each one line */
    List<String> violations() {
        return violations;
    }

    private void fail(String format, Object... args) {
        if (violations.size() < 20) {
            violations.add(String.format(Locale.ROOT, format, args));
        }
    }

    /**
     * The lowest limit for the head anywhere in [fromM, toM] (closed: a sample at a change must obey both
     * sides), the rear-clearing rule included: every section overlapping [fromM − L, toM].
     */
    private double limit(double fromM, double toM, boolean open) {
        // Positions are compared within rounding (a restriction's end plus the train's length, less it again,
        // is not always the end): an open interval shrinks by a nanometre per metre, a closed one grows.
        double eps = (open ? 1.0 : -1.0) * rounding(fromM);
        double lo = fromM - train.lengthM() + eps;
        double hi = toM - eps;
        int i = Arrays.binarySearch(sectionEnd, lo);
        i = i >= 0 ? (open ? i + 1 : i) : -i - 1;
        double lim = train.maxSpeedMps();
        for (; i < sectionStart.length && (open ? sectionStart[i] < hi : sectionStart[i] <= hi); i++) {
            lim = Math.min(lim, sectionLimit[i]);
        }
        return lim;
    }

    /**
     * Checks that a refusal is physically justified: a stall where full traction at rest cannot move the train
     * on, brakes too weak where full braking at rest still speeds it up. No input in range may need more steps
     * than the cap.
     *
     * @param e the refusal
     */
    void checkRefusal(RunningTimeException e) {
        double x = e.positionM();
        // Just beyond the position (a micrometre, or a few ulps at huge chainages): the side the train runs on.
        double eps = Math.max(1e-6, 16 * Math.ulp(x));
        switch (e.reason()) {
            case STALL: {
                track.clampAt(Double.POSITIVE_INFINITY);
                // Stalled: full traction at rest there does not start it, or it creeps below the crawl speed: at
                // that speed it slows, or it could not reach it within the crawl time (Driver.CRAWL_MPS).
                boolean justified = false;
                for (double at : new double[] {x, x + eps}) {
                    double a0 = equation.acceleration(DrivingMode.ACCELERATING, at, 0.0);
                    double ac = equation.acceleration(DrivingMode.ACCELERATING, at, org.traindyn.driving.Driver.CRAWL_MPS);
                    justified |= a0 <= 1e-9 || ac <= 0.0 || Math.max(a0, ac) * org.traindyn.driving.Driver.CRAWL_TIME_S
                            < org.traindyn.driving.Driver.CRAWL_MPS;
                    if (e.speedMps() > 0.0 && e.speedMps() < org.traindyn.driving.Driver.CRAWL_MPS) {
                        double av = equation.acceleration(DrivingMode.ACCELERATING, at, e.speedMps());
                        justified |= org.traindyn.driving.Driver.crawls(equation, at, e.speedMps(), av);
                    }
                    // ... or full traction does not accelerate it at every speed on the way up to the crawl speed
                    // (a balance below it: seed 393553), sampled at 64 speeds.
                    for (int k = 1; k < 64 && e.speedMps() < org.traindyn.driving.Driver.CRAWL_MPS; k++) {
                        double u = e.speedMps() + (org.traindyn.driving.Driver.CRAWL_MPS - e.speedMps()) * k / 64;
                        justified |= !(equation.acceleration(DrivingMode.ACCELERATING, at, u) > 0.0);
                    }
                }
                // A stop (or the start) within a centimetre before a change of the track beyond which full traction
                // starts the train, before the next stop: the driver starts over the change (issue 26). A train that
                // came to rest there from a run up the climb is a stall still.
                double change = nextTrackChange(x);
                boolean standing = x == route.startM();
                double nextStop = route.endM();
                for (Route.Stop st : route.stops()) {
                    standing |= st.positionM() == x;
                    if (st.positionM() > x && st.positionM() < nextStop) {
                        nextStop = st.positionM();
                    }
                }
                if (justified && standing && change - x <= org.traindyn.driving.Driver.START_OVER_CHANGE_M
                        && change < nextStop - rounding(nextStop)) {
                    double beyond = equation.acceleration(DrivingMode.ACCELERATING, change, e.speedMps());
                    if (beyond > 0.0 && !org.traindyn.driving.Driver.crawls(equation, change, e.speedMps(), beyond)) {
                        fail("refused as a stall at the stop at %s m, %s m before a change of the track beyond which full"
                                + " traction gives %s m/s^2: %s", x, change - x, beyond, e.getMessage());
                    }
                }
                if (!justified) {
                    fail("refused as a stall at %s m, %s m/s, but full traction there gives %s m/s^2 at rest and %s at"
                            + " %s m/s: %s", x, e.speedMps(), equation.acceleration(DrivingMode.ACCELERATING, x, 0.0),
                            equation.acceleration(DrivingMode.ACCELERATING, x, org.traindyn.driving.Driver.CRAWL_MPS),
                            org.traindyn.driving.Driver.CRAWL_MPS, e.getMessage());
                }
                break;
            }
            case BRAKES_TOO_WEAK: {
                double a = Math.max(equation.acceleration(DrivingMode.BRAKING, x, 0.0),
                        equation.acceleration(DrivingMode.BRAKING, x + eps, 0.0));
                double atSpeed = equation.acceleration(DrivingMode.BRAKING, x + eps, e.speedMps());
                if (!(a > 0.0) && !(atSpeed > 0.0)) {
                    fail("refused for weak brakes at %s m, but full braking there gives %s m/s^2 at rest: %s", x, a,
                            e.getMessage());
                }
                break;
            }
            default:
                fail("refused: %s", e.getMessage());
        }
    }

    /** The first change of the track's resistance after a position (the strip's: where the rear passes one too). */
    private double nextTrackChange(double x) {
        double next = Double.POSITIVE_INFINITY;
        for (double b : route.trackProfile().breakpointsM()) {
            if (b > x) {
                next = Math.min(next, b);
            }
            if (massModel == MassModel.HOMOGENEOUS_STRIP && b + train.lengthM() > x) {
                next = Math.min(next, b + train.lengthM());
            }
        }
        return next;
    }

    /**
     * Checks one result.
     *
     * @param r the result, computed with its trajectory
     */
    void check(RunningTimeResult r) {
        Trajectory tr = r.trajectory();
        int n = tr.size();
        if (n < 2) {
            fail("trajectory of %d samples", n);
            return;
        }
        double lengthM = train.lengthM();
        double maxSample = 0.0;
        for (int i = 0; i < n; i++) {
            double t = tr.timeS(i);
            double s = tr.positionM(i);
            double v = tr.speedMps(i);
            if (!Double.isFinite(t) || !Double.isFinite(s) || !Double.isFinite(v)) {
                fail("sample %d not finite: t %s s %s v %s", i, t, s, v);
                return;
            }
            if (v < 0.0) {
                fail("negative speed %s at %s m", v, s);
            }
            maxSample = Math.max(maxSample, v);
            double lim = limit(s, s, false);
            if (v > lim + LIMIT_MPS) {
                fail("speed %.9f m/s above the limit %.9f m/s at %.6f m (sample %d, %s)", v, lim, s, i, tr.mode(i));
            }
            if (i > 0) {
                double t0 = tr.timeS(i - 1);
                double s0 = tr.positionM(i - 1);
                if (t < t0) {
                    fail("time goes back at sample %d: %s s after %s s", i, t, t0);
                }
                if (s < s0) {
                    fail("position goes back at sample %d: %s m after %s m", i, s, s0);
                }
                checkStep(tr, i);
            }
        }
        if (r.maxSpeedMps() != maxSample) {
            fail("reported maximum speed %s m/s, largest sample %s m/s", r.maxSpeedMps(), maxSample);
        }
        if (maxSample > train.maxSpeedMps() + LIMIT_MPS) {
            fail("speed %s m/s above the train's maximum %s m/s", maxSample, train.maxSpeedMps());
        }
        if (tr.positionM(n - 1) != route.endM() || tr.speedMps(n - 1) != 0.0) {
            fail("run ends at %s m, %s m/s instead of at rest at %s m", tr.positionM(n - 1), tr.speedMps(n - 1),
                    route.endM());
        }
        if (r.runningTimeS() != tr.timeS(n - 1)) {
            fail("running time %s s, last sample at %s s", r.runningTimeS(), tr.timeS(n - 1));
        }
        if (r.distanceM() != route.lengthM()) {
            fail("distance %s m, route %s m", r.distanceM(), route.lengthM());
        }
        if (!(r.tractionEnergyJ() >= 0.0) || Double.isInfinite(r.tractionEnergyJ())) {
            fail("traction energy %s J", r.tractionEnergyJ());
        }
        checkStops(r, tr);
        checkPoints(r, tr, lengthM);
        // Bounded work: every step is as long as the step allows (the longest step, shortened to the speed's
        // time constant and to a change of speed of max(1 m/s, v/2)), unless an event ended it: a breakpoint,
        // a corner of the tractive effort, the limit or a braking curve met, a halt. Events are bounded by
        // the breakpoints and the corners crossed in each phase between them.
        long bound = 8L * breakpoints.length + 2L * corners * (breakpoints.length + 1) + 64;
        if (shortSteps > bound) {
            fail("%d steps shorter than the step allows, more than events can explain (%d breakpoints, %d corners)",
                    shortSteps, breakpoints.length, corners);
        }
    }

    private static boolean near(double a, double b) {
        // As the calculation compares, and a few ulps more for the rounding of that comparison's own sum (seed 28850:
        // a point timed at 1.002e-9 m short of it, which headM + 1e-9 rounds onto).
        return Math.abs(a - b) <= rounding(b) + 4 * Math.ulp(b);
    }

    private void checkStops(RunningTimeResult r, Trajectory tr) {
        List<double[]> stops = new ArrayList<>();
        for (Route.Stop s : route.stops()) {
            if (s.positionM() < route.endM()) {
                stops.add(new double[] {s.positionM(), s.dwellS()});
            }
        }
        stops.add(new double[] {route.endM(), 0.0});
        List<TimedPoint> timed = new ArrayList<>();
        for (TimedPoint p : r.points()) {
            if (p.kind() == TimedPoint.Kind.STOP) {
                timed.add(p);
            }
        }
        if (timed.size() != stops.size()) {
            fail("%d stops timed, %d on the route (the end included)", timed.size(), stops.size());
            return;
        }
        int k = 1;
        for (int j = 0; j < stops.size(); j++) {
            double x = stops.get(j)[0];
            TimedPoint p = timed.get(j);
            if (p.positionM() != x || p.speedMps() != 0.0 || p.departureS() != p.timeS() + stops.get(j)[1]) {
                fail("stop at %s m timed at %s m, %s m/s, departure %s s after %s s", x, p.positionM(), p.speedMps(),
                        p.departureS(), p.timeS());
            }
            // The first sample at rest after the last one: the arrival.
            while (k < tr.size() && tr.speedMps(k) != 0.0) {
                k++;
            }
            if (k >= tr.size()) {
                fail("no halt for the stop at %s m", x);
                return;
            }
            if (!near(tr.positionM(k), x) || tr.timeS(k) != p.timeS()) {
                fail("the train comes to rest at %.9f m at %s s, the stop is at %.9f m (timed %s s)", tr.positionM(k),
                        tr.timeS(k), x, p.timeS());
            }
            // Departure: the sample after the dwell, still at rest at the stop.
            k++;
            if (j < stops.size() - 1) {
                if (k >= tr.size() || tr.speedMps(k) != 0.0 || !near(tr.positionM(k), x)
                        || tr.timeS(k) != p.departureS()) {
                    fail("no departure sample at %s m at %s s", x, p.departureS());
                }
                // A next stop within rounding of this one is reached without moving: this sample is its arrival.
                if (timed.get(j + 1).timeS() != p.departureS()) {
                    k++;
                }
            }
        }
    }

    private void checkPoints(RunningTimeResult r, Trajectory tr, double lengthM) {
        int count = 0;
        for (TimedPoint p : r.points()) {
            if (p.kind() != TimedPoint.Kind.POINT_OF_INTEREST) {
                continue;
            }
            count++;
            Route.PointOfInterest poi = null;
            for (Route.PointOfInterest q : route.pointsOfInterest()) {
                if (q.name().equals(p.name()) && q.positionM() == p.positionM()) {
                    poi = q;
                }
            }
            if (poi == null) {
                fail("timed point %s at %s m is on no route point", p.name(), p.positionM());
                continue;
            }
            double head = poi.measuredAt() == Route.Measure.REAR ? poi.positionM() + lengthM : poi.positionM();
            int i = firstAtOrBeyond(tr, head);
            if (i < 0 || !near(tr.positionM(i), head) || tr.timeS(i) != p.timeS() || tr.speedMps(i) != p.speedMps()) {
                fail("point %s (head at %.9f m) timed at %s s, %s m/s; the first sample there: %s", p.name(), head,
                        p.timeS(), p.speedMps(), i < 0 ? "none" : tr.positionM(i) + " m at " + tr.timeS(i) + " s");
            }
        }
        if (count != route.pointsOfInterest().size()) {
            fail("%d points of interest timed, %d on the route", count, route.pointsOfInterest().size());
        }
    }

    private static int firstAtOrBeyond(Trajectory tr, double x) {
        for (int i = 0; i < tr.size(); i++) {
            // The calculation's own test (PointOfInterestTimes), rounding of its sum included.
            if (x <= tr.positionM(i) + rounding(tr.positionM(i))) {
                return i;
            }
        }
        return -1;
    }

    /** The step from sample i − 1 to sample i. */
    private void checkStep(Trajectory tr, int i) {
        double t0 = tr.timeS(i - 1);
        double s0 = tr.positionM(i - 1);
        double v0 = tr.speedMps(i - 1);
        double dt = tr.timeS(i) - t0;
        double s1 = tr.positionM(i);
        double v1 = tr.speedMps(i);
        DrivingMode mode = tr.mode(i - 1);
        double ds = s1 - s0;
        double trapezoid = 0.5 * (v0 + v1) * dt;
        if (dt == 0.0 && mode != DrivingMode.STOPPED) {
            // A piece shorter than the clock's resolution at this time (an event a femtosecond after another).
            if (Math.abs(ds) > rounding(s1) || Math.abs(v1 - v0) > 1e-9 * Math.max(1.0, v0)) {
                fail("no time passes from %s s but the train moves %s m, %s -> %s m/s", t0, ds, v0, v1);
            }
            return;
        }
        if (mode == DrivingMode.STOPPED) {
            if (ds != 0.0 || v0 != 0.0 || v1 != 0.0) {
                fail("at rest from %s s but moved %s m (%s -> %s m/s)", t0, ds, v0, v1);
            }
            return;
        }
        double roundM = 1e-9 * Math.max(1.0, Math.abs(s1));
        // Pieces at constant speed (a cruise, a crawl at full power at the balancing speed) and the last piece
        // to a stop, at constant deceleration, move by the mean speed exactly.
        boolean constant = tr.isConstantAcceleration(i - 1);
        if (constant) {
            if (Math.abs(ds - trapezoid) > roundM + 1e-9 * ds) {
                fail("step at %.6f m (%s, %.6f s): %.9f m run, the mean speed gives %.9f m", s0, mode, dt, ds, trapezoid);
            }
            if (mode == DrivingMode.BRAKING && Math.abs(v1 - v0) <= 2e-9 * v0) {
                checkSettledBraking(s0, v0, s1, v1, dt);
            }
            return;
        }
        if (tr.isAtBalancingSpeed(i - 1)) {
            checkBalancedCreep(s0, v0, s1, v1, dt);
            return;
        }
        // The same step again from the sample, with the case's own method: the calculation must have done what
        // its integrator does (events only snap a speed or a position to its exact value, within the root
        // finder's 1e-10 s). The track is read on the step's side of the next breakpoint, as the calculation
        // reads it.
        double next = nextBreakpoint(s0);
        track.clampAt(next);
        double allowed = Math.min(stepS, org.traindyn.driving.Driver.stepCapS(own, equation, mode, s0, v0, next));
        // dt is a difference of two times: at a week of running time it is rounded by 1e-10 s (seed 8609: steps of
        // exactly the 0.106 s time constant seemed shorter).
        if (dt < allowed * (1.0 - 1e-9) - 4 * Math.ulp(tr.timeS(i))) {
            shortSteps++;
        }
        double[] one = {s0, v0, 0.0};
        own.step(equation, mode, one, dt);
        double[] y = {s0, v0, 0.0};
        // Eight sub-steps; in closed form as many as keep RK4 within its own cap at the sample too: a piece sampled
        // every 60 s spans many of the speed's time constants, where eight RK4 steps would be unstable.
        int substeps = SUBSTEPS;
        if (integrator.equals("exact")) {
            double rk4Cap = org.traindyn.driving.Driver.stepCapS(rk4, equation, mode, s0, v0, next);
            substeps = (int) Math.min(1 << 16, Math.max(SUBSTEPS, Math.ceil(dt / rk4Cap)));
        }
        double h = dt / substeps;
        double lim = limit(s0, s1, true);
        double top = v0;
        for (int k = 0; k < substeps; k++) {
            rk4.step(equation, mode, y, h);
            if (k < substeps - 1) {
                top = Math.max(top, y[MotionIntegrator.SPEED]);
            }
        }
        track.clampAt(Double.POSITIVE_INFINITY);
        double accuracyS = Math.abs(y[MotionIntegrator.POSITION] - s1);
        double accuracyV = Math.abs(y[MotionIntegrator.SPEED] - v1);
        if (!integrator.equals("euler") && !(v1 == 0.0 && y[MotionIntegrator.SPEED] < 0.0)) {
            worstPositionM = Math.max(worstPositionM, accuracyS);
            worstSpeedMps = Math.max(worstSpeedMps, accuracyV);
        }
        double dS = Math.abs(one[MotionIntegrator.POSITION] - s1);
        double dV = Math.abs(one[MotionIntegrator.SPEED] - v1);
        // A halt ends the step at 0 m/s where the method may run on to a small negative speed.
        boolean halt = v1 == 0.0 && one[MotionIntegrator.SPEED] <= 0.0;
        double tolS = roundM + 1e-9 * Math.abs(v0 + v1);
        double tolV = 1e-9 * Math.max(1.0, v1) + 1e-9 * Math.abs(v1 - v0);
        // An event that snaps the speed (a tractive-effort corner, the limit) ends the step at a time located to
        // the root finder's 1e-10 s: the step again for that time differs from the snapped speed by the
        // acceleration times that much (seed 83941: a light vehicle decelerating at 1,800 m/s² at full power,
        // 3.4e-8 m/s), and in position by the speed times it.
        // The driver also takes a speed within 1e-9 m/s of the limit to be at it (seed 389615: a train 1e-9 m/s
        // below its limit at full power, its acceleration nearly zero, ended its step snapped to the limit).
        double locatedS = 2e-10;
        tolV += Math.abs(equation.acceleration(mode, s1, v1)) * locatedS + 1e-9;
        tolS += Math.abs(v1) * locatedS;
        if (integrator.equals("dp")) {
            // Dormand-Prince controls its own sub-steps: its result is not continuous in the length of the step,
            // it jumps by up to its tolerances (1e-9 absolute, 1e-10 relative) where the sub-steps change, and an
            // event located on it is then off by that much (seed 102464: 2e-9 m/s at a tractive-effort corner).
            // Seed 83396 (strip, 10 s): 6e-9 m/s at a corner.
            tolS += 8 * (1e-9 + 1e-10 * Math.abs(s1));
            tolV += 8 * (1e-9 + 1e-10 * Math.abs(v1));
        }
        if (mode == DrivingMode.BRAKING) {
            // A train braking along a braking curve is put back on it where integration has drifted above it:
            // by at most the integration's own error, which the sub-steps measure.
            tolS += 2 * Math.abs(one[MotionIntegrator.POSITION] - y[MotionIntegrator.POSITION]) + 0.5 * dt * dV;
            // The curve is v(s): an error in position moves along it by the slope a/v. The curve itself is
            // integrated in distance (RK4, Hermite interpolation between its samples): within a few parts in
            // 10^8, and a few in 10^6 in the last metre before a halt, where E(s) has a √d term from the
            // linear term of the resistance.
            double slope = Math.abs(equation.acceleration(mode, s1, v1)) / Math.max(v1, 1e-3);
            tolV += 2 * (Math.abs(one[MotionIntegrator.SPEED] - y[MotionIntegrator.SPEED])
                    + slope * Math.abs(one[MotionIntegrator.POSITION] - y[MotionIntegrator.POSITION])) + 1e-5 * v1;
            if (integrator.equals("exact")) {
                // In closed form the train brakes exactly and is put back on the curve by the curve's own error alone
                // (no integration error to measure): the speed by that, the position by it over the interval.
                tolS += (1e-5 * v1 + dV) * dt;
            }
        }
        if (!halt) {
            worstShareOfTolerance = Math.max(worstShareOfTolerance, Math.max(dS / tolS, dV / tolV));
        }
        if (!halt && (dS > tolS || dV > tolV)) {
            fail("step at %.6f m %.6f m/s (%s, %.6f s) ends at %.9f m %.9f m/s; the method gives %.9f m %.9f m/s"
                    + " (%d RK4 sub-steps: %.9f m %.9f m/s)", s0, v0, mode, dt, s1, v1, one[MotionIntegrator.POSITION],
                    one[MotionIntegrator.SPEED], substeps, y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED]);
        }
        if (!integrator.equals("euler") && top > lim + LIMIT_MPS) {
            // Euler's speed is linear in time within a step: it reaches its extremes at the samples.
            fail("inside the step at %.6f m (%s, %.6f s) the speed reaches %.9f m/s, above the limit %.9f m/s", s0,
                    mode, dt, top, lim);
        }
    }

    /**
     * Full braking at constant speed (along a settled braking curve): the brakes balance the fall at both ends,
     * the speed within two billionths of the balance by the acceleration's rate (a central difference here), or
     * changing by less than that over the piece.
     */
    private void checkSettledBraking(double s0, double v0, double s1, double v1, double dt) {
        double next = nextBreakpoint(s0);
        track.clampAt(next);
        try {
            double[] xs = {s0 + rounding(s0), s1 - rounding(s1)};
            double[] vs = {v0, v1};
            for (int k = 0; k < 2; k++) {
                double a = equation.acceleration(DrivingMode.BRAKING, xs[k], vs[k]);
                double dv = 1e-6 * Math.max(1.0, vs[k]);
                double rate = (equation.acceleration(DrivingMode.BRAKING, xs[k], vs[k] + dv)
                        - equation.acceleration(DrivingMode.BRAKING, xs[k], Math.max(0.0, vs[k] - dv))) / (2 * dv);
                if (Math.abs(a) > 2e-9 * vs[k] * Math.max(Math.abs(rate), 1.0 / dt)) {
                    fail("braking at constant speed from %.6f m to %.6f m (%.6f s): at %.6f m %.9f m/s the brakes"
                            + " leave %.3e m/s²", s0, s1, dt, xs[k], vs[k], a);
                }
            }
        } finally {
            track.clampAt(Double.POSITIVE_INFINITY);
        }
    }

    /**
     * A creep at full traction at the balancing speed (the strip): the end balances, the speeds stay within the
     * limit, and the time is the integral of 1/v over the distance, here by Simpson's rule on 16 intervals with
     * balancing speeds found by Brent's method (the calculation takes 2 with Newton's).
     */
    private void checkBalancedCreep(double s0, double v0, double s1, double v1, double dt) {
        double next = nextBreakpoint(s0);
        track.clampAt(next);
        try {
            int n = 16;
            double h = (s1 - s0) / n;
            double sum = 0.0;
            for (int k = 0; k <= n; k++) {
                // The ends read just inside the piece: a piece that begins at a breakpoint is on its far side.
                double x = k == n ? s1 - rounding(s1) : k == 0 ? s0 + rounding(s0) : s0 + k * h;
                double vb = balancingSpeed(x, Math.min(v0, v1), Math.max(v0, v1));
                if (Double.isNaN(vb)) {
                    fail("creep at %.6f m (%.6f s): no balancing speed at %.6f m near %s m/s", s0, dt, x, v0);
                    return;
                }
                if (vb > limit(s0, s1, true) + LIMIT_MPS) {
                    fail("creep at %.6f m: its balancing speed %.9f m/s at %.6f m is above the limit", s0, vb, x);
                }
                if (k == n && Math.abs(vb - v1) > 1e-6 * v1) {
                    fail("creep at %.6f m ends at %.9f m/s where the forces balance at %.9f m/s", s0, v1, vb);
                }
                sum += (k == 0 || k == n ? 1 : k % 2 == 1 ? 4 : 2) / vb;
            }
            double own = sum * h / 3.0;
            if (Math.abs(own - dt) > 1e-6 * dt + 1e-9) {
                fail("creep at %.6f m to %.6f m takes %.9f s; the integral of 1/v gives %.9f s", s0, s1, dt, own);
            }
        } finally {
            track.clampAt(Double.POSITIVE_INFINITY);
        }
    }

    /**
     * The speed near [lo, hi] at which full traction balances the resistance at a position, where the
     * acceleration falls through zero: the crossing nearest the middle on a grid of 17 speeds, in the narrowest of
     * a few widening ranges (a tractive effort of many points may balance at several speeds, and at a corner
     * rise again just above, seeds 682134 and 860945 a few 1e-7 m/s from the balance), refined by Brent's method;
     * NaN if none is found up to a factor 2.
     */
    private double balancingSpeed(double x, double lo, double hi) {
        org.apache.commons.math3.analysis.UnivariateFunction a = v -> equation.acceleration(DrivingMode.ACCELERATING,
                x, v);
        double middle = 0.5 * (lo + hi);
        for (double f : new double[] {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.5}) {
            double l = lo * (1.0 - f);
            double h = hi * (1.0 + f);
            int n = 16;
            double best = Double.NaN;
            double prevV = l;
            double prevA = a.value(l);
            for (int k = 1; k <= n; k++) {
                double v = l + (h - l) * k / n;
                double av = a.value(v);
                if (prevA > 0.0 && av <= 0.0) {
                    double root = av == 0.0 ? v
                            : new org.apache.commons.math3.analysis.solvers.BrentSolver(1e-15, 1e-14).solve(200, a,
                                    prevV, v);
                    if (Double.isNaN(best) || Math.abs(root - middle) < Math.abs(best - middle)) {
                        best = root;
                    }
                }
                prevV = v;
                prevA = av;
            }
            if (!Double.isNaN(best)) {
                return best;
            }
        }
        return Double.NaN;
    }

    /** Positions this close are one, as the calculation compares them: a nanometre, or 8 ulps at huge chainages. */
    static double rounding(double positionM) {
        return Double.isInfinite(positionM) ? 1e-9 : Math.max(1e-9, 8.0 * Math.ulp(positionM));
    }

    /** The first place after a position where the calculation ends its steps (as Course does). */
    private double nextBreakpoint(double positionM) {
        int i = Arrays.binarySearch(breakpoints, positionM + rounding(positionM));
        i = i >= 0 ? i + 1 : -i - 1;
        return i < breakpoints.length ? breakpoints[i] : Double.POSITIVE_INFINITY;
    }

    /**
     * Whether two calculations of one case gave the same result, to the last bit.
     *
     * @param a one result
     * @param b the other
     * @param trajectories whether both kept their trajectory
     * @return the first difference, or null
     */
    static String sameResult(RunningTimeResult a, RunningTimeResult b, boolean trajectories) {
        if (Double.compare(a.runningTimeS(), b.runningTimeS()) != 0 || Double.compare(a.tractionEnergyJ(),
                b.tractionEnergyJ()) != 0 || Double.compare(a.maxSpeedMps(), b.maxSpeedMps()) != 0
                || Double.compare(a.distanceM(), b.distanceM()) != 0) {
            return String.format(Locale.ROOT, "not deterministic: %s s %s J %s m/s against %s s %s J %s m/s",
                    a.runningTimeS(), a.tractionEnergyJ(), a.maxSpeedMps(), b.runningTimeS(), b.tractionEnergyJ(),
                    b.maxSpeedMps());
        }
        if (a.points().size() != b.points().size()) {
            return "not deterministic: " + a.points().size() + " timed points against " + b.points().size();
        }
        for (int i = 0; i < a.points().size(); i++) {
            TimedPoint p = a.points().get(i);
            TimedPoint q = b.points().get(i);
            if (!p.name().equals(q.name()) || Double.compare(p.timeS(), q.timeS()) != 0
                    || Double.compare(p.speedMps(), q.speedMps()) != 0) {
                return "not deterministic: point " + p.name() + " at " + p.timeS() + " s against " + q.name() + " at "
                        + q.timeS() + " s";
            }
        }
        if (trajectories) {
            Trajectory x = a.trajectory();
            Trajectory y = b.trajectory();
            if (x.size() != y.size()) {
                return "not deterministic: " + x.size() + " samples against " + y.size();
            }
            for (int i = 0; i < x.size(); i++) {
                if (Double.compare(x.timeS(i), y.timeS(i)) != 0 || Double.compare(x.positionM(i), y.positionM(i)) != 0
                        || Double.compare(x.speedMps(i), y.speedMps(i)) != 0 || x.mode(i) != y.mode(i)) {
                    return "not deterministic: sample " + i + " differs";
                }
            }
        }
        return null;
    }

    /** The track resistance read at most up to a position, as the calculation reads it within a step. */
    private static final class ClampedTrack implements TrackResistance {
        private final TrackResistance track;
        private double limitM = Double.POSITIVE_INFINITY;

        ClampedTrack(TrackResistance track) {
            this.track = track;
        }

        void clampAt(double breakpointM) {
            limitM = Double.isInfinite(breakpointM) ? breakpointM : breakpointM - rounding(breakpointM);
        }

        @Override
        public double specificResistance(double headPositionM) {
            return track.specificResistance(Math.min(headPositionM, limitM));
        }

        @Override
        public void components(double headPositionM, double[] permille) {
            track.components(Math.min(headPositionM, limitM), permille);
        }

        /**
         * As the driver takes the track for a piece in closed form: up to the clamp the track is linear in position
         * (constant for the point mass), so the same value there as here, to the rounding of the strip's sums (1e-9
         * N/kN, as the driver takes it), is the same all the way, and a closed-form step is exact over it.
         */
        @Override
        public double constantUntilM(double headPositionM) {
            if (Double.isInfinite(limitM)) {
                return track.constantUntilM(headPositionM);
            }
            double here = track.specificResistance(Math.min(headPositionM, limitM));
            double there = track.specificResistance(limitM);
            return Math.abs(here - there) <= 1e-9 ? Double.POSITIVE_INFINITY : headPositionM;
        }
    }
}
