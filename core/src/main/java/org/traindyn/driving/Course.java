package org.traindyn.driving;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.Checks;
import org.traindyn.physics.ConstantDecelerationBraking;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.ForceBreakdown;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.TrainModel;

/**
 * One train's way as its driver sees it, in metres along the way: the track resistance (point mass
 * or homogeneous strip), the line limits with the train's maximum and the rear-clearing rule, the
 * places where either changes, the braking curves of every lower limit, and the point where the
 * train must stand. It also remembers what the driver has committed to (braking for a target), so
 * that a drive interrupted by the end of a calculation period goes on as it would have.
 *
 * <p>Made once per train and way; mutable and not thread-safe (it keeps cursors along the way). It serves the
 * engine (the running-time calculation and the dynamics); model authors use {@code TrainDynamics} or
 * {@code RunningTimeCalculator}.
 */
public final class Course {

    /** How the train brakes for its stop point, for the engine. */
    public enum StopKind {
        /**
         * A point that stays where it is (a stop, the end of a movement authority), for a host that
         * can be planned again within a period: full service braking along the exact braking curve
         * of the train's braking model, the last piece at the constant deceleration that stands the
         * train exactly there.
         */
        EXACT,
        /**
         * A point that may move (the rear of the train ahead): a constant deceleration that the
         * brakes give everywhere on the way to it, so that the halt is exact wherever the point has got to.
         */
        MOVING,
        /**
         * Any point, for a host that keeps one acceleration for a whole calculation period (the
         * paper's): as {@link #MOVING}, and once braking has begun it goes on to the halt.
         */
        COARSE
    }

    static final int NO_COMMITMENT = 0;
    static final int BRAKING_FOR_STOP = 1;
    static final int BRAKING_FOR_LIMIT = 2;
    /** The code of {@link #commitment()} while landing (limits have 2 + 4k). */
    private static final int LANDING_CODE = 3;

    /** The last piece to a stop begins when the brakes need this long to halt the train, s. */
    static final double LANDING_S = 1.0;
    /** Speeds above every limit by this factor are of no interest to braking curves. */
    private static final double CURVE_CAP_FACTOR = 1.01;
    private static final double EPS_M = 1e-9;
    /**
     * Specific resistances this close are one, N/kN: the rounding of the strip's sums along the line (its average over
     * a train of 10 m on one gradient, 30 km on, is read a few times 1e-12 apart from place to place), and a force of
     * 1e-12 of the train's weight, which no run feels.
     */
    private static final double PERMILLE_ROUNDING = 1e-9;
    /** Below this (2^19 m) eight ulps of a position are less than {@link #EPS_M}: no need to ask. */
    private static final double PLAIN_ROUNDING_BELOW_M = 524288.0;

    /**
     * Positions this close are one (rounding): a nanometre, or eight units in the last place where
     * chainages of thousands of kilometres make that coarser.
     *
     * @param positionM a position, m
     * @return the tolerance, m
     */
    static double rounding(double positionM) {
        if (Math.abs(positionM) < PLAIN_ROUNDING_BELOW_M) {
            return EPS_M;
        }
        // Infinite positions (no stop) compare with the plain nanometre.
        return Double.isInfinite(positionM) ? EPS_M : Math.max(EPS_M, 8.0 * Math.ulp(positionM));
    }

    /**
     * The first values of an array, sorted, each once (as a stream's {@code sorted().distinct()}: −0 and +0 apart).
     *
     * @param values the values (not changed)
     * @param n how many of them
     * @return a new array
     */
    static double[] sortedDistinct(double[] values, int n) {
        double[] a = Arrays.copyOf(values, n);
        boolean ascending = true;
        for (int i = 1; i < n && ascending; i++) {
            ascending = a[i - 1] < a[i];
        }
        if (ascending) {
            // Strictly ascending by < (so no NaN, and no −0 beside +0): sorted and distinct as they are.
            return a;
        }
        boolean sorted = true;
        for (int i = 1; i < n && sorted; i++) {
            sorted = Double.compare(a[i - 1], a[i]) <= 0;
        }
        if (!sorted) {
            Arrays.sort(a);
        }
        int m = 0;
        for (int i = 0; i < n; i++) {
            if (m == 0 || Double.compare(a[i], a[m - 1]) != 0) {
                a[m++] = a[i];
            }
        }
        return m == n ? a : Arrays.copyOf(a, m);
    }

    /** {@link Double#compare}, with the plain comparisons first (the breakpoints are finite). */
    private static int order(double a, double b) {
        return a < b ? -1 : a > b ? 1 : Double.compare(a, b);
    }

    private final TrainModel train;
    private final TrackProfile profile;
    private final OneSidedTrack track;
    private final MotionEquation equation;
    private final MotionEquation brakingEquation;
    private final SpeedLimitProfile limits;
    private final double[] breakpoints;
    /**
     * For each breakpoint, whether only the track's resistance changes there (no limit, stop or point of interest):
     * a piece in closed form runs through it.
     */
    private final boolean[] trackOnly;
    private final double[] trackBreakpoints;
    private final BrakingEnvelope limitEnvelope;
    private final BrakingCurve[] limitTargets;
    private final double capMps;
    private final double uniformTrackPermille;
    private final boolean uniform;
    private final double constantDecelerationMps2;
    /** The tractive-effort table, whose speeds are where its slope changes (null for a smooth effort). */
    private final TabulatedTractiveEffort effortTable;

    private int breakpointCursor;
    private int limitCursor;

    private double stopM = Double.POSITIVE_INFINITY;
    private BrakingCurve stopCurve;
    private StopKind stopKind = StopKind.EXACT;
    private double movingLeadS = Double.NaN;
    private final BrakingCurve.Analytic movingStop = new BrakingCurve.Analytic(0.0, 0.0, 1.0);
    private BrakingCurve.Numeric fixedStop;
    private BrakingCurve.Shifted uniformStop;

    private int commitment = NO_COMMITMENT;
    private BrakingCurve committedLimit;
    /** Braking for the stop, the last piece at constant deceleration has begun (it may be cut at breakpoints). */
    private boolean landing;
    private boolean forcesChangeAlongPieces;
    /** The train's motion in closed form, made when first asked for; null until then or if it has none. */
    private ClosedFormLaws closedFormLaws;
    private boolean closedFormLawsMade;

    private Course(TrainModel train, TrackProfile profile, TrackResistance resistance, SpeedLimitProfile limits,
                   double[] trackBreakpoints, double[] extraBreakpointsM, double uniformTrackPermille) {
        this.train = Checks.notNull("train", train);
        this.profile = profile;
        this.uniform = profile == null;
        this.uniformTrackPermille = uniformTrackPermille;
        this.track = new OneSidedTrack(resistance);
        this.equation = new MotionEquation(train, track);
        this.brakingEquation = new MotionEquation(train, resistance);
        this.limits = Checks.notNull("speed limits", limits);
        this.trackBreakpoints = trackBreakpoints;
        BrakingModel braking = train.braking();
        this.constantDecelerationMps2 = braking instanceof ConstantDecelerationBraking
                ? ((ConstantDecelerationBraking) braking).decelerationMps2() : Double.NaN;
        this.capMps = CURVE_CAP_FACTOR * limits.maxLimitMps();
        this.effortTable = train.tractiveEffort() instanceof TabulatedTractiveEffort
                ? (TabulatedTractiveEffort) train.tractiveEffort() : null;
        // Every change of the track and every event (a limit's start, the end, a stop, a point of interest), merged
        // in one pass from the two sorted lists, each breakpoint flagged where only the track changes.
        double[] track = sortedDistinct(trackBreakpoints, trackBreakpoints.length);
        double[] events = new double[limits.size() + 1 + extraBreakpointsM.length];
        int k = 0;
        for (int i = 0; i < limits.size(); i++) {
            events[k++] = limits.startM(i);
        }
        events[k++] = limits.endM(limits.size() - 1);
        for (double x : extraBreakpointsM) {
            events[k++] = Checks.finite("breakpoint (m)", x);
        }
        events = sortedDistinct(events, events.length);
        double[] merged = new double[track.length + events.length];
        boolean[] only = new boolean[merged.length];
        int n = 0;
        int i = 0;
        int j = 0;
        while (i < track.length || j < events.length) {
            int c = i == track.length ? 1 : j == events.length ? -1 : order(track[i], events[j]);
            only[n] = c < 0;
            merged[n++] = c <= 0 ? track[i] : events[j];
            i += c <= 0 ? 1 : 0;
            j += c >= 0 ? 1 : 0;
        }
        this.breakpoints = n == merged.length ? merged : Arrays.copyOf(merged, n);
        this.trackOnly = n == only.length ? only : Arrays.copyOf(only, n);
        this.limitTargets = lowerLimitCurves();
        this.limitEnvelope = new BrakingEnvelope(limitTargets);
        // The envelope changes curve at every target (the end of a stretch whose limit the brakes cannot hold is one):
        // a piece in closed form ends there too.
        for (BrakingCurve c : limitTargets) {
            int at = Arrays.binarySearch(breakpoints, c.targetM());
            if (at >= 0) {
                trackOnly[at] = false;
            }
        }
    }

    /**
     * The course of a train over a line described by its track profile and speed limits, for the engine.
     *
     * @param train the train
     * @param profile gradients, curves and tunnels along the way
     * @param massModel point mass at the head or homogeneous strip
     * @param limits the line limits for this train (see {@link SpeedLimitProfile#of})
     * @param extraBreakpointsM further positions where every step must end (stops, points of interest), m
     * @return the course
     */
    public static Course of(TrainModel train, TrackProfile profile, MassModel massModel, SpeedLimitProfile limits,
                            double[] extraBreakpointsM) {
        Checks.notNull("track profile", profile);
        Checks.notNull("mass model", massModel);
        TrackResistance resistance = profile.resistance(massModel, train.lengthM());
        Course c = new Course(train, profile, resistance, limits, trackBreakpoints(profile, massModel, train.lengthM()),
                extraBreakpointsM.clone(), 0.0);
        c.forcesChangeAlongPieces = massModel != MassModel.POINT_MASS;
        return c;
    }

    /**
     * The course of a train on a line that is the same everywhere, for the engine, e.g. a host train whose way
     * ahead is unknown and which feels only the track it is on. Positions may then be relative to
     * anything: every braking curve keeps its shape wherever its target is.
     *
     * @param train the train
     * @param gradientPermille gradient felt, ‰ (positive uphill)
     * @param curvePermille curve resistance, N/kN
     * @param tunnelPermille tunnel resistance, N/kN
     * @param lineLimitMps the line's limit, m/s (+∞ for none)
     * @return the course
     */
    public static Course uniform(TrainModel train, double gradientPermille, double curvePermille,
                                 double tunnelPermille, double lineLimitMps) {
        double total = gradientPermille + curvePermille + tunnelPermille;
        TrackResistance resistance = new TrackResistance() {
            @Override
            public double specificResistance(double headPositionM) {
                return total;
            }

            @Override
            public void components(double headPositionM, double[] permille) {
                permille[0] = gradientPermille;
                permille[1] = curvePermille;
                permille[2] = tunnelPermille;
            }

            @Override
            public double constantUntilM(double headPositionM) {
                return Double.POSITIVE_INFINITY;
            }
        };
        double far = 1e15;
        SpeedLimitProfile limits = SpeedLimitProfile.of(new double[] {-far}, new double[] {far},
                new double[] {lineLimitMps}, train.maxSpeedMps(), train.lengthM());
        return new Course(train, null, resistance, limits, new double[0], new double[0], total);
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
        return sortedDistinct(both, both.length);
    }

    /**
     * The braking curves the train must keep below, those that matter: one for each lower limit at its
     * start, and, where the brakes cannot hold the limit (full braking at the limit still speeds the train
     * up on a fall), one at the end of each such stretch, at its limit: a train that enters the stretch on
     * that curve leaves it at the limit, and one that entered faster would exceed it. Built from the last
     * target back: a target below the curve of a later one is covered by that curve and dropped, and each
     * numeric curve is integrated only back to the previous target (extended past the targets it covers),
     * so that the work over a line grows with its length.
     */
    private BrakingCurve[] lowerLimitCurves() {
        List<double[]> specs = new ArrayList<>();
        for (int i = 1; i < limits.size(); i++) {
            if (limits.limitMps(i) < limits.limitMps(i - 1)) {
                specs.add(new double[] {limits.startM(i), limits.limitMps(i)});
            }
        }
        if (Double.isNaN(constantDecelerationMps2)) {
            addUnholdableStretches(specs);
        }
        // By position, and at one position the lower speed last, so that it governs and the other is dropped.
        specs.sort((a, b) -> a[0] != b[0] ? Double.compare(a[0], b[0]) : Double.compare(b[1], a[1]));
        double start = limits.startM(0);
        List<BrakingCurve> relevant = new ArrayList<>();
        BrakingCurve governing = null;
        for (int i = specs.size() - 1; i >= 0; i--) {
            double x = specs.get(i)[0];
            double w = specs.get(i)[1];
            if (governing != null) {
                extend(governing, x);
                if (governing.speedAt(x) <= w) {
                    continue;
                }
            }
            governing = curve(x, w, i > 0 ? specs.get(i - 1)[0] : start);
            relevant.add(governing);
        }
        if (governing != null) {
            extend(governing, start);
        }
        java.util.Collections.reverse(relevant);
        return relevant.toArray(new BrakingCurve[0]);
    }

    private static void extend(BrakingCurve curve, double fromM) {
        if (curve instanceof BrakingCurve.Numeric) {
            ((BrakingCurve.Numeric) curve).extendTo(fromM);
        }
    }

    /**
     * Adds a target at the end of each stretch where full braking at the limit still accelerates the train
     * (a braking force weaker than the fall). The stretches between changes of limit and of track
     * resistance have one limit and a resistance linear in position (constant for the point mass), so the
     * braking acceleration at the limit is linear there: the part where it is positive is an interval, and
     * the target lies where it ends, at the limit.
     */
    private void addUnholdableStretches(List<double[]> specs) {
        double[] x = breakpoints;
        double end = limits.endM(limits.size() - 1);
        int k = 0;
        for (int i = 0; i + 1 < x.length && x[i] < end; i++) {
            double a = x[i];
            double b = Math.min(x[i + 1], end);
            if (!(b > a)) {
                continue;
            }
            k = limits.indexAt(0.5 * (a + b), k);
            double lim = limits.limitMps(k);
            double eps = rounding(b);
            double fa = brakingEquation.acceleration(DrivingMode.BRAKING, Math.min(a + eps, 0.5 * (a + b)), lim);
            double fb = brakingEquation.acceleration(DrivingMode.BRAKING, Math.max(b - eps, 0.5 * (a + b)), lim);
            if (fb > 0.0) {
                specs.add(new double[] {b, lim});
            } else if (fa > 0.0) {
                specs.add(new double[] {a + (b - a) * fa / (fa - fb), lim});
            }
        }
    }

    private BrakingCurve curve(double targetM, double targetSpeedMps, double fromM) {
        if (!Double.isNaN(constantDecelerationMps2)) {
            return new BrakingCurve.Analytic(targetM, targetSpeedMps, constantDecelerationMps2);
        }
        return new BrakingCurve.Numeric(brakingEquation, targetM, targetSpeedMps, fromM, capMps, trackBreakpoints);
    }

    // ---------------------------------------------------------------- what the user sets

    /**
     * Where the train must stand, and how it brakes for it (see {@link StopKind}), for the engine.
     *
     * @param positionM where the head must stand, m (+∞: nowhere)
     * @param kind how to brake for it
     * @param headM where the head is now, m (for a constant deceleration)
     * @param speedMps the speed now, m/s (for a constant deceleration)
     */
    public void setStop(double positionM, StopKind kind, double headM, double speedMps) {
        if (Double.isNaN(positionM)) {
            throw new IllegalArgumentException("stop position must be a number of metres or +inf, was NaN");
        }
        if (landing && Math.abs(positionM - stopM) > rounding(positionM)) {
            // The last piece was for a stop point that has moved (the rear of the train ahead): it ends, and
            // the driver decides again whether to brake for the new one.
            landing = false;
        }
        stopM = positionM;
        stopKind = Checks.notNull("stop kind", kind);
        if (positionM == Double.POSITIVE_INFINITY) {
            stopCurve = null;
            return;
        }
        if (!Double.isNaN(constantDecelerationMps2)) {
            movingStop.set(positionM, 0.0, constantDecelerationMps2);
            stopCurve = movingStop;
            return;
        }
        if (kind != StopKind.EXACT) {
            movingStop.set(positionM, 0.0, guaranteedDecelerationMps2(headM, positionM, speedMps));
            stopCurve = movingStop;
            return;
        }
        if (uniform) {
            if (uniformStop == null) {
                uniformStop = new BrakingCurve.Shifted(new BrakingCurve.Numeric(brakingEquation, 0.0, 0.0,
                        Double.NEGATIVE_INFINITY, capMps, trackBreakpoints, LANDING_S));
            }
            uniformStop.moveTargetTo(positionM);
            stopCurve = uniformStop;
            return;
        }
        // The curve is needed only from where the train is (trains run forwards); a curve kept for the same
        // stop is extended if the train is further back than it reaches.
        double fromM = Math.max(limits.startM(0), Math.min(headM, positionM) - 1.0);
        if (fixedStop == null || Math.abs(fixedStop.targetM() - positionM) > rounding(positionM)) {
            fixedStop = new BrakingCurve.Numeric(brakingEquation, positionM, 0.0, fromM, capMps, trackBreakpoints,
                    LANDING_S);
        } else if (fixedStop.coveredFromM() > fromM) {
            fixedStop.extendTo(fromM);
        }
        stopCurve = fixedStop;
    }

    /**
     * The lowest deceleration full service braking gives anywhere between the train and a point
     * ahead, at any speed up to the present one (resistance grows with speed), m/s².
     */
    private double guaranteedDecelerationMps2(double headM, double toM, double speedMps) {
        double permille = uniform ? uniformTrackPermille
                : profile.minSpecificResistance(headM - train.lengthM(), Math.max(headM, toM));
        double trackN = permille * train.massKg() * PhysicalConstants.STANDARD_GRAVITY / PhysicalConstants.PERMILLE;
        double r0 = train.vehicleResistance().forceN(0.0);
        double r1 = train.vehicleResistance().forceN(Math.max(0.0, speedMps));
        double decel = -train.braking().brakingAcceleration(-(Math.min(r0, r1) + trackN), train.equivalentMassKg());
        return Math.max(1e-3, decel);
    }

    /**
     * A target that no train can meet from a position on, its brakes being weaker than a fall before it:
     * full braking speeds the train up even from a standstill. The engine refuses such a run with it.
     */
    public static final class Unreachable {
        private final double positionM;
        private final double targetM;
        private final double targetSpeedMps;
        private final double accelerationMps2;

        Unreachable(double positionM, double targetM, double targetSpeedMps, double accelerationMps2) {
            this.positionM = positionM;
            this.targetM = targetM;
            this.targetSpeedMps = targetSpeedMps;
            this.accelerationMps2 = accelerationMps2;
        }

        /**
         * Where the target becomes unreachable.
         *
         * @return where even a train at rest, braking fully, would arrive at the target too fast, m
         */
        public double positionM() {
            return positionM;
        }

        /**
         * The target's position.
         *
         * @return where the speed must be met: a lower limit's start, the end of a fall, the stop, m
         */
        public double targetM() {
            return targetM;
        }

        /**
         * The target's speed.
         *
         * @return the speed to have there at most, m/s (0 for a stop)
         */
        public double targetSpeedMps() {
            return targetSpeedMps;
        }

        /**
         * How hard the fall beats the brakes there.
         *
         * @return the acceleration under full braking at rest just after {@link #positionM()}, m/s², positive
         */
        public double accelerationMps2() {
            return accelerationMps2;
        }
    }

    /**
     * The first braking curve of a lower limit, or of a stretch whose limit the brakes cannot hold, that no
     * train starting at a position can keep to, for the engine's refusal of a run.
     *
     * @param fromM where the train starts, m
     * @return the target, or null if every one can be met
     */
    public Unreachable unreachableLimit(double fromM) {
        for (BrakingCurve c : limitTargets) {
            Unreachable u = unreachable(c, fromM);
            if (u != null) {
                return u;
            }
        }
        return null;
    }

    /**
     * Whether the stop point set last can be met by a train starting at a position, for the engine's refusal.
     *
     * @param fromM where the train starts, m
     * @return the stop as a target that cannot be met, or null if it can
     */
    public Unreachable unreachableStop(double fromM) {
        return stopCurve == null ? null : unreachable(stopCurve, fromM);
    }

    private Unreachable unreachable(BrakingCurve c, double fromM) {
        if (!(c instanceof BrakingCurve.Numeric)) {
            return null;
        }
        double u = ((BrakingCurve.Numeric) c).unbrakeableBeforeM();
        if (!(u > fromM)) {
            return null;
        }
        double probe = Math.min(c.targetM(), u + 1e-6 * Math.max(1.0, Math.abs(u)));
        return new Unreachable(u, c.targetM(), c.targetSpeedMps(),
                brakingEquation.acceleration(DrivingMode.BRAKING, probe, 0.0));
    }

    /**
     * The stop point set last.
     *
     * @return where the train must stand, m (+∞ if nowhere)
     */
    public double stopM() {
        return stopM;
    }

    /** @return the train */
    TrainModel train() {
        return train;
    }

    /**
     * The highest speed the line and the train allow at a position: the lowest limit under the
     * whole train, capped by its maximum.
     *
     * @param positionM head position, m
     * @return the limit, m/s
     */
    double limitAt(double positionM) {
        limitCursor = limits.indexAt(positionM + rounding(positionM), limitCursor);
        return limits.limitMps(limitCursor);
    }

    /** @return the line limits this course was made with */
    SpeedLimitProfile limits() {
        return limits;
    }

    /**
     * Every force on the train at a state, as the driver sees it, for the engine's output.
     *
     * @param mode what the driver does
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @return the breakdown
     */
    public ForceBreakdown breakdown(DrivingMode mode, double positionM, double speedMps) {
        return brakingEquation.breakdown(mode, positionM, speedMps);
    }

    /**
     * The first place ahead where full service braking at a speed still speeds the train up (the fall there is
     * steeper than its brakes hold), up to the stop point: a train told to keep a speed
     * it cannot keep is reported where the fall begins, not where it found out.
     *
     * @param fromM head position to look from, m
     * @param speedMps speed, m/s
     * @return the start of that stretch, m, or NaN if there is none before the stop
     */
    public double fallSteeperThanTheBrakesAfter(double fromM, double speedMps) {
        double at = fromM;
        // One evaluation per stretch of constant track, up to the stop: bounded by the breakpoints of the profile.
        while (at < stopM) {
            double next = Math.min(trackChangeAfter(at), stopM);
            double probe = Double.isInfinite(next) ? at : 0.5 * (at + next);
            if (brakingEquation.acceleration(DrivingMode.BRAKING, probe, speedMps) > 0.0) {
                return at;
            }
            if (Double.isInfinite(next) || !(next > at)) {
                break;
            }
            at = next;
        }
        return Double.NaN;
    }

    /**
     * The acceleration under full service braking at a state: what the brakes can give there.
     *
     * @param positionM head position, m
     * @param speedMps speed, m/s
     * @return acceleration, m/s², negative
     */
    double brakingAccelerationMps2(double positionM, double speedMps) {
        return brakingEquation.acceleration(DrivingMode.BRAKING, positionM, speedMps);
    }

    /**
     * What the driver has committed to, to be restored with {@link #restoreCommitment} when the engine rewinds a
     * plan to an earlier point.
     *
     * @return an opaque code
     */
    public int commitment() {
        if (commitment == BRAKING_FOR_STOP && landing) {
            return LANDING_CODE;
        }
        if (commitment != BRAKING_FOR_LIMIT) {
            return commitment;
        }
        return BRAKING_FOR_LIMIT + 4 * Arrays.asList(limitTargets).indexOf(committedLimit);
    }

    /**
     * Restores what the driver had committed to, for the engine rewinding a plan.
     *
     * @param code a value returned by {@link #commitment()} on this course
     */
    public void restoreCommitment(int code) {
        landing = code == LANDING_CODE;
        if (landing) {
            commitment = BRAKING_FOR_STOP;
            committedLimit = null;
            return;
        }
        commitment = code >= BRAKING_FOR_LIMIT ? BRAKING_FOR_LIMIT : code;
        committedLimit = code >= BRAKING_FOR_LIMIT ? limitTargets[(code - BRAKING_FOR_LIMIT) / 4] : null;
    }

    // ---------------------------------------------------------------- for the driver

    MotionEquation equation() {
        return equation;
    }

    /** @return the train's motion in closed form on this course, or null if neither full power nor braking has one */
    /**
     * Shares the closed forms of the train's motion found on another course of the same train (the laws of each
     * segment of its tractive-effort table on each track resistance, and its runs through them): they depend on the
     * train and the track resistance alone, so that a course built anew (another route, the next train of the same
     * kind) need not find them again. Neither course may be driven on another thread.
     *
     * @param other a course of the same train object, or null (nothing shared)
     */
    public void shareClosedFormsOf(Course other) {
        if (other != null && other != this && other.train == train) {
            closedFormLaws = other.closedFormLaws();
            closedFormLawsMade = true;
        }
    }

    ClosedFormLaws closedFormLaws() {
        if (!closedFormLawsMade) {
            closedFormLaws = ClosedFormLaws.of(train);
            closedFormLawsMade = true;
        }
        return closedFormLaws;
    }

    /**
     * The braking envelope ahead (after {@link #locate}) as one reach, where every curve of it is one of the constant
     * deceleration b: the least of x_t + v_t²/(2·b) over the governing lower limit's curve and the stop's. A train at
     * s with speed v is on or above the envelope exactly where s + v²/(2·b) reaches it (up to the targets).
     *
     * @return the reach, m (+∞ with no target ahead); NaN where a curve is of another shape
     */
    double brakingReachM() {
        if (Double.isNaN(constantDecelerationMps2)) {
            return Double.NaN;
        }
        double b = constantDecelerationMps2;
        double reach = Double.POSITIVE_INFINITY;
        BrakingCurve limit = limitEnvelope.current();
        if (limit != null) {
            if (!(limit instanceof BrakingCurve.Analytic)) {
                return Double.NaN;
            }
            reach = limit.targetM() + limit.targetSpeedMps() * limit.targetSpeedMps() / (2.0 * b);
        }
        if (stopCurve != null) {
            if (stopCurve != movingStop || movingStop.decelerationMps2() != b) {
                return Double.NaN;
            }
            reach = Math.min(reach, stopCurve.targetM());
        }
        return reach;
    }

    /** @return the deceleration of every braking curve, m/s², where the brakes give a constant one; NaN otherwise */
    double constantDecelerationMps2() {
        return constantDecelerationMps2;
    }

    /**
     * @return whether the track's resistance changes between breakpoints (the strip, whose averaged
     *         gradient changes as it runs onto another); for the point mass it is constant between them
     */
    boolean forcesChangeAlongPieces() {
        return forcesChangeAlongPieces;
    }

    /**
     * The track's specific resistance over a stretch up to a breakpoint, where it is the same all along (for the
     * point mass always; for the strip where no change lies under the train), for a piece in closed form. The strip's
     * resistance is linear in position between breakpoints, so equal ends mean the same all along; they are compared
     * to rounding (a strip wholly on one gradient reads its average from sums along the line, slightly apart from
     * place to place: {@link #PERMILLE_ROUNDING}).
     *
     * @param fromM where the stretch starts, m
     * @param toM the breakpoint it ends at, m
     * @return the resistance, N/kN; NaN where it changes along the stretch
     */
    double constantPermilleOver(double fromM, double toM) {
        track.limitTo(toM);
        try {
            double here = track.specificResistance(fromM);
            if (!forcesChangeAlongPieces) {
                // The point mass's resistance changes only at its breakpoints, which are all the course's.
                return here;
            }
            double there = track.specificResistance(toM);
            return Math.abs(here - there) <= PERMILLE_ROUNDING ? here : Double.NaN;
        } finally {
            track.limitTo(Double.POSITIVE_INFINITY);
        }
    }

    /** Positions at or beyond the breakpoint read the value just before it, until cleared with +∞. */
    void limitTrackTo(double breakpointM) {
        track.limitTo(breakpointM);
    }

    /**
     * A position within rounding (a nanometre) of a breakpoint is taken to be at it, so that the
     * track is read on the side it will be driven on.
     *
     * @param positionM head position, m
     * @return the breakpoint, or the position itself
     */
    double snapToBreakpoint(double positionM) {
        double eps = rounding(positionM);
        nextBreakpointAfter(positionM - 2 * eps);
        int i = breakpointCursor;
        if (i < breakpoints.length && Math.abs(breakpoints[i] - positionM) <= eps) {
            return breakpoints[i];
        }
        return Math.abs(stopM - positionM) <= eps ? stopM : positionM;
    }

    /**
     * The first change of the track's resistance after a position, one within rounding of it included (where the
     * train still reads the track before it), or +∞.
     */
    double trackChangeAfter(double positionM) {
        int i = Arrays.binarySearch(trackBreakpoints, positionM);
        i = i >= 0 ? i + 1 : -i - 1;
        return i < trackBreakpoints.length ? trackBreakpoints[i] : Double.POSITIVE_INFINITY;
    }

    /** The first place after a position where a step must end: a change of resistance or limit, or the stop. */
    double nextBreakpointAfter(double positionM) {
        int i = breakpointCursor;
        double eps = rounding(positionM);
        while (i > 0 && breakpoints[i - 1] > positionM + eps) {
            i--;
        }
        while (i < breakpoints.length && breakpoints[i] <= positionM + eps) {
            i++;
        }
        breakpointCursor = i;
        double next = i < breakpoints.length ? breakpoints[i] : Double.POSITIVE_INFINITY;
        if (!(stopM > positionM + eps)) {
            return next;
        }
        // A breakpoint within rounding before the stop (a rear point of interest one train length before it,
        // say) is the stop: a step must not end an ulp short of it with a speed of 1e-13 m/s left.
        return next < stopM - rounding(stopM) ? next : stopM;
    }

    /**
     * Whether a piece in closed form runs through a breakpoint (the next one, as {@link #nextBreakpointAfter} found
     * it last): only the track's resistance changes there, and neither the stop point nor a braking curve's target is
     * there.
     *
     * @param breakpointM the breakpoint, m
     * @return true if no limit, stop, point of interest, braking target or stop point is at it
     */
    boolean passesThrough(double breakpointM) {
        int i = breakpointCursor;
        if (i >= breakpoints.length || breakpoints[i] != breakpointM) {
            i = Arrays.binarySearch(breakpoints, breakpointM);
            if (i < 0) {
                return false;
            }
        }
        return trackOnly[i] && Math.abs(stopM - breakpointM) > rounding(breakpointM);
    }

    /**
     * The first breakpoint after a position that a piece in closed form does not run through (see
     * {@link #passesThrough}): a change of limit, a stop or point of interest, or the stop point. The cursor of
     * {@link #nextBreakpointAfter} is left where it is.
     *
     * @param positionM head position, m
     * @return the breakpoint, m (+∞ if none)
     */
    double nextEventAfter(double positionM) {
        double next = nextBreakpointAfter(positionM);
        boolean stopAhead = stopM > positionM + rounding(positionM);
        int i = breakpointCursor;
        while (i < breakpoints.length && breakpoints[i] == next && trackOnly[i]
                && !(stopAhead && Math.abs(stopM - next) <= rounding(next))) {
            i++;
            next = i < breakpoints.length ? breakpoints[i] : Double.POSITIVE_INFINITY;
            if (stopAhead && !(next < stopM - rounding(stopM))) {
                return stopM;
            }
        }
        return next;
    }

    /** The highest speed of the tractive-effort table below a speed, m/s (−∞ if none). */
    double effortCornerBelow(double speedMps) {
        return effortTable == null ? Double.NEGATIVE_INFINITY : effortTable.tableSpeedBelowMps(speedMps);
    }

    /** The lowest speed of the tractive-effort table above a speed, m/s (+∞ if none). */
    double effortCornerAbove(double speedMps) {
        return effortTable == null ? Double.POSITIVE_INFINITY : effortTable.tableSpeedAboveMps(speedMps);
    }

    /** Moves the envelope of the lower limits to a position; call before {@link #envelopeAt} in a step. */
    void locate(double positionM) {
        limitEnvelope.advanceTo(positionM + rounding(positionM));
    }

    /**
     * The lowest braking curve ahead (lower limits and the stop) at a position, m/s. At and beyond the stop
     * point it is the stop's speed, 0: a step that would carry the train past the stop point crosses the
     * stop's braking curve, whether it ends beyond it or at it (a breakpoint). Beyond its
     * target a limit's curve keeps its target speed, so that the switching function stays continuous.
     */
    double envelopeAt(double positionM) {
        double limit = limitEnvelope.speedAt(positionM);
        return stopCurve == null ? limit : Math.min(limit, stopCurve.speedAt(positionM));
    }

    /** The curve that governs {@link #envelopeAt} there: the stop's or a lower limit's. */
    boolean stopGoverns(double positionM) {
        return stopCurve != null && stopCurve.speedAt(positionM) <= limitEnvelope.speedAt(positionM);
    }

    /** See {@link BrakingEnvelope#crossedBy}: the lower limit ahead that landing from here would exceed, or null. */
    BrakingCurve limitCrossedByLanding(double positionM, double speedMps, double decelerationMps2) {
        limitEnvelope.advanceTo(positionM + rounding(positionM));
        return limitEnvelope.crossedBy(positionM, speedMps, decelerationMps2, stopM);
    }

    BrakingCurve governingLimitCurve(double positionM) {
        return limitEnvelope.advanceTo(positionM + rounding(positionM));
    }

    BrakingCurve stopCurve() {
        return stopCurve;
    }

    StopKind stopKind() {
        return stopKind;
    }

    /**
     * How long the train runs on its present plan before it is planned again against the stop point as it will
     * then be, for a {@link StopKind#MOVING} stop (the rear of the train ahead): the driver keeps that long's
     * run at its speed clear of the braking point, so that the plan needs no new stop point within it. Set by the
     * engine once the period is known.
     *
     * @param seconds the lead, s, &gt; 0; NaN for the driver's own (half a second)
     */
    public void setMovingLeadS(double seconds) {
        movingLeadS = seconds;
    }

    /**
     * The lead of a follower on moving block.
     *
     * @return the lead set with {@link #setMovingLeadS}, s, or NaN
     */
    public double movingLeadS() {
        return movingLeadS;
    }

    /**
     * Whether a follower behind a stop point that moves ({@link StopKind#MOVING}) is clear of the curve of a lead at a
     * state: running on at its speed for the lead keeps it short of the braking point by more than the
     * band within which it holds on that curve. Accelerating or cruising, a follower clear of it at the end of a
     * piece was clear all along (its speed and place only grow), and no plan of a period within that piece would
     * have been cut by the rear ahead.
     *
     * @param positionM head position on the course, m
     * @param speedMps speed, m/s
     * @param leadS the lead, s, &gt; 0
     * @return true if clear of the curve; false without such a stop
     */
    public boolean clearOfLeadCurve(double positionM, double speedMps, double leadS) {
        BrakingCurve curve = stopCurve;
        if (curve == null || stopKind != StopKind.MOVING || !(leadS > 0.0) || !(speedMps >= 0.0)) {
            return false;
        }
        double at = positionM + speedMps * leadS;
        return at < stopM() && speedMps < curve.speedAt(at) * (1.0 - 2.0 * DrivingTolerances.LEAD_CURVE_BAND)
                - DrivingTolerances.SPEED_EPS_MPS;
    }

    /**
     * The deceleration of the stop's curve when it is one of constant deceleration (a
     * {@link StopKind#MOVING} or {@link StopKind#COARSE} stop, or any stop under constant-deceleration
     * braking): what the engine gives a host that brakes to its target by itself.
     *
     * @return deceleration, m/s² (NaN for a curve of the braking model's own shape)
     */
    public double stopDecelerationMps2() {
        return stopCurve == movingStop ? movingStop.decelerationMps2() : Double.NaN;
    }

    int committedTo() {
        return commitment;
    }

    BrakingCurve committedLimit() {
        return committedLimit;
    }

    /**
     * Whether the driver brakes for the stop point.
     *
     * @return true if the driver has begun braking for the stop point and goes on doing so
     */
    public boolean isBrakingForStop() {
        return commitment == BRAKING_FOR_STOP;
    }

    /**
     * Brakes for the stop point from now on, for the engine, e.g. for a host that cannot change its deceleration
     * within a period.
     */
    public void commitToStop() {
        commitment = BRAKING_FOR_STOP;
        committedLimit = null;
        landing = false;
    }

    void commitToLimit(BrakingCurve curve) {
        commitment = BRAKING_FOR_LIMIT;
        committedLimit = curve;
        landing = false;
    }

    /** The last piece to the stop has begun: it goes on at its constant deceleration until the halt. */
    void startLanding() {
        commitment = BRAKING_FOR_STOP;
        committedLimit = null;
        landing = true;
    }

    boolean isLanding() {
        return landing && commitment == BRAKING_FOR_STOP;
    }

    void release() {
        commitment = NO_COMMITMENT;
        committedLimit = null;
        landing = false;
    }
}
