package org.traindyn.physics.integration;

import java.util.Arrays;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TractiveEffort;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.motion.MotionLaw;
import org.traindyn.physics.motion.MotionPiece;
import org.traindyn.physics.motion.TractionWork;
import org.traindyn.physics.motion.TrainMotionLaws;

/**
 * Steps the equation of motion exactly wherever its forces have a closed form ({@link TrainMotionLaws}: a
 * tractive-effort table, a quadratic resistance, a constant or constant-force braking, and a track resistance that
 * stays the same along the step): the step is a chain of closed-form pieces, one per segment of the tractive-effort
 * table it runs through, so that its length costs nothing in accuracy. Elsewhere (an adhesion cap, a power hyperbola,
 * a tabulated resistance, the strip while a change of gradient lies under the train) it takes the classical
 * Runge–Kutta method, in steps no longer than the speed's time constant.
 *
 * <p>The traction work is the integral of F(v)·v over the piece, by five-point Gauss–Legendre quadrature on
 * stretches no longer than the speed's time constant (on which F(v)·v is smooth: a relative error below 1e-12).
 * A piece that halts within the step is continued through zero at its deceleration there, as a numerical method
 * would run on, so that the propagator finds the halt where the speed changes sign. Not thread-safe.
 */
public final class ClosedFormIntegrator implements MotionIntegrator {

    /**
     * The longest step where the forces have a closed form, s: no limit of accuracy, but a bound on the interval the
     * propagator's root finders search (an hour: a train's piece of constant forces is shorter).
     */
    static final double MAX_EXACT_STEP_S = 3600.0;
    /** Relative difference up to which a law's acceleration is the equation's: rounding of the forces. */
    private static final double AGREEMENT = 1e-9;
    /** More pieces than a step through every segment of the longest table in range takes. */
    private static final int MAX_PIECES = 1_000;
    /** Gauss–Legendre nodes on [−1, 1] and their weights, five points (exact for polynomials of degree 9). */
    private static final double[] NODES = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
        0.9061798459386640};
    private static final double[] WEIGHTS = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
        0.2369268850561891, 0.2369268850561891};

    private final RungeKutta4Integrator numerical = new RungeKutta4Integrator();
    /** The train whose laws are kept, and its laws (one train's equation is stepped many times in a row). */
    private TrainModel lawsOf;
    private TrainMotionLaws laws;
    /**
     * The piece last found and the state it starts from: the propagator asks for partial steps of one step, all
     * from its start state, and for the step's cap there first.
     */
    private MotionPiece cached;
    /** Scratch for the time at a position on the cached piece (no allocation per question). */
    private final double[] scratch = new double[2];
    private MotionEquation cachedEquation;
    private DrivingMode cachedMode;
    private double cachedS = Double.NaN;
    private double cachedV = Double.NaN;
    /** The tractive effort of the cached piece as F_r + F_b·(v − v_r), N and N·s/m; F_r NaN if not linear. */
    private double cachedForceN = Double.NaN;
    private double cachedForceSlope;
    /**
     * Full power on each segment of the table at the track resistance last asked about, built when first asked (a law
     * is the same object every time the train is at full power on that segment and gradient).
     */
    private MotionLaw[] fullPowerLaws = new MotionLaw[0];
    private TrainMotionLaws fullPowerLawsOf;
    private double fullPowerPermille = Double.NaN;

    @Override
    public void step(MotionEquation equation, DrivingMode mode, double[] y, double stepS) {
        stepFrom(equation, mode, y, stepS, Double.NaN, Double.NaN);
    }

    @Override
    public void stepFrom(MotionEquation equation, DrivingMode mode, double[] y, double stepS,
                         double startAccelerationMps2, double startTractionN) {
        double remaining = stepS;
        for (int k = 0; k < MAX_PIECES && remaining > 0.0; k++) {
            double s = y[POSITION];
            double v = y[SPEED];
            MotionPiece piece = v >= 0.0 ? pieceAt(equation, mode, s, v) : null;
            if (piece == null) {
                numerically(equation, mode, y, remaining);
                return;
            }
            MotionLaw law = piece.law();
            double halt = piece.haltTimeS();
            double leave = piece.timeToLeaveBandS();
            if (halt <= remaining && halt <= leave) {
                runTo(equation, mode, y, piece, halt);
                // On through zero at the deceleration there, as a numerical method runs on: the propagator
                // finds the halt where the speed changes sign.
                double a = law.accelerationMps2(0.0);
                double over = remaining - halt;
                y[POSITION] += 0.5 * a * over * over;
                y[SPEED] = a * over;
                return;
            }
            if (leave >= remaining) {
                runTo(equation, mode, y, piece, remaining);
                return;
            }
            runTo(equation, mode, y, piece, leave);
            // On the table point itself, not on v(t), which may round to just short of it and start the next
            // piece on the same segment for no time.
            y[SPEED] = piece.accelerationAtMps2(leave) >= 0.0 ? law.highSpeedMps() : law.lowSpeedMps();
            remaining -= leave;
        }
        if (remaining > 0.0) {
            numerically(equation, mode, y, remaining);
        }
    }

    /** Runs a piece for a time: position, speed and traction work. */
    private void runTo(MotionEquation equation, DrivingMode mode, double[] y, MotionPiece piece, double timeS) {
        if (!(timeS > 0.0)) {
            return;
        }
        double s0 = y[POSITION];
        double ds = piece.distanceAtM(timeS);
        double v1 = piece.speedAtMps(timeS);
        y[WORK] += work(equation, mode, s0, piece, timeS, ds, v1);
        y[POSITION] = s0 + ds;
        y[SPEED] = v1;
    }

    /**
     * The traction work over a piece, J. The tractive effort is linear in speed on the piece's band,
     * F(v) = F_r + F_b·(v − v_r) about the law's reference speed, so the work is F_r·Δs + F_b·∫(v − v_r)·v dt, and
     * the law itself gives the integral: integrating dv/dt = a_r + b_r·(v − v_r) + γ·(v − v_r)² over the piece,
     * Δv = a_r·Δt + b_r·(Δs − v_r·Δt) + γ·∫(v − v_r)² dt. Where that is ill-conditioned (γ = 0, or the
     * terms cancel), five-point Gauss–Legendre quadrature of F(v)·v. Zero without traction.
     */
    private double work(MotionEquation equation, DrivingMode mode, double s0, MotionPiece piece, double timeS,
                        double ds, double v1) {
        if (mode != DrivingMode.ACCELERATING && mode != DrivingMode.CRUISING) {
            return 0.0;
        }
        if (piece == cached && !Double.isNaN(cachedForceN)) {
            double w = TractionWork.fromLawJ(piece, timeS, ds, v1, cachedForceN, cachedForceSlope);
            if (!Double.isNaN(w)) {
                return w;
            }
        }
        return quadrature(equation, mode, s0, piece, timeS);
    }

    /** Five-point Gauss–Legendre quadrature of F(v(t))·v(t), on stretches no longer than the time constant. */
    private static double quadrature(MotionEquation equation, DrivingMode mode, double s0, MotionPiece piece,
                                     double timeS) {
        double rate = 2.0 * Math.abs(piece.law().halfSlopePerS(piece.initialSpeedMps()));
        int stretches = rate > 0.0 ? (int) Math.min(64, Math.ceil(timeS * rate)) : 1;
        stretches = Math.max(1, stretches);
        double width = timeS / stretches;
        double sum = 0.0;
        for (int i = 0; i < stretches; i++) {
            double mid = (i + 0.5) * width;
            for (int k = 0; k < NODES.length; k++) {
                double t = mid + 0.5 * width * NODES[k];
                double v = piece.speedAtMps(t);
                equation.acceleration(mode, s0 + piece.distanceAtM(t), v);
                sum += WEIGHTS[k] * equation.lastTractionN() * v;
            }
        }
        return 0.5 * width * sum;
    }

    /** The piece from a state, or null if its forces have no closed form there (the last one kept). */
    private MotionPiece pieceAt(MotionEquation equation, DrivingMode mode, double s, double v) {
        if (equation == cachedEquation && mode == cachedMode && s == cachedS && v == cachedV) {
            return cached;
        }
        MotionLaw law = lawAt(equation, mode, s, v);
        cachedEquation = equation;
        cachedMode = mode;
        cachedS = s;
        cachedV = v;
        cached = law == null ? null : law.from(v);
        cachedForceN = Double.NaN;
        cachedForceSlope = 0.0;
        if (law != null) {
            tractionOf(equation, mode, s, v, law);
        }
        return cached;
    }

    /**
     * The tractive effort of the cached piece as a linear function of speed on its band, where it is one: the table
     * between two points at full power (or cruising at full power), the resistance held at a constant speed.
     */
    private void tractionOf(MotionEquation equation, DrivingMode mode, double s, double v, MotionLaw law) {
        if (mode == DrivingMode.CRUISING && law.accelerationMps2(v) == 0.0) {
            equation.acceleration(mode, s, v);
            cachedForceN = equation.lastTractionN();
            cachedForceSlope = 0.0;
            return;
        }
        boolean fullPower = mode == DrivingMode.ACCELERATING
                || (mode == DrivingMode.CRUISING && equation.resistanceN(s, v) >= 0.0);
        if (!fullPower) {
            return;
        }
        double lo = law.lowSpeedMps();
        double hi = law.highSpeedMps();
        double vr = law.referenceSpeedMps();
        TractiveEffort effort = equation.train().tractiveEffort();
        cachedForceN = effort.maxForceN(vr);
        cachedForceSlope = Double.isInfinite(hi) || !(hi > lo) ? 0.0
                : (effort.maxForceN(hi) - effort.maxForceN(lo)) / (hi - lo);
    }

    /**
     * The law of the motion at a state if it has one along the track ahead: the track's resistance must stay what
     * it is ({@link org.traindyn.physics.TrackResistance#constantUntilM}), and the mode's forces must have a closed
     * form. Cruising holds the speed where traction (or the brakes, downhill) can, and is full power (or full
     * braking) where it cannot.
     */
    private MotionLaw lawAt(MotionEquation equation, DrivingMode mode, double s, double v) {
        if (equation.track().constantUntilM(s) != Double.POSITIVE_INFINITY) {
            return null;
        }
        MotionLaw law = candidateLaw(equation, mode, s, v);
        if (law == null) {
            return null;
        }
        // The law must be the equation's at the state: any force model the laws do not know of (a subclass, a
        // cap) shows here, and is integrated numerically.
        double a = equation.acceleration(mode, s, v);
        double scale = Math.max(1e-3, Math.abs(a));
        return Math.abs(law.accelerationMps2(v) - a) <= AGREEMENT * scale ? law : null;
    }

    /** {@link TrainMotionLaws#fullPower}, each segment's law kept for the track resistance last asked about. */
    private MotionLaw fullPower(TrainMotionLaws l, double permille, double v) {
        if (!l.tractionInClosedForm()) {
            return null;
        }
        if (l != fullPowerLawsOf || !(permille == fullPowerPermille)) {
            int n = l.tablePoints() + 1;
            if (fullPowerLaws.length != n) {
                fullPowerLaws = new MotionLaw[n];
            } else {
                Arrays.fill(fullPowerLaws, null);
            }
            fullPowerLawsOf = l;
            fullPowerPermille = permille;
        }
        int segment = l.fullPowerSegment(permille, v);
        MotionLaw law = fullPowerLaws[segment + 1];
        if (law == null) {
            law = l.fullPowerOnSegment(permille, segment);
            fullPowerLaws[segment + 1] = law;
        }
        return law;
    }

    private MotionLaw candidateLaw(MotionEquation equation, DrivingMode mode, double s, double v) {
        TrainMotionLaws l = lawsOf(equation.train());
        double permille = equation.track().specificResistance(s);
        switch (mode) {
            case ACCELERATING:
                return fullPower(l, permille, v);
            case COASTING:
                return l.coasting(permille);
            case BRAKING:
                return l.braking(permille);
            case CRUISING:
                double a = equation.acceleration(mode, s, v);
                if (a == 0.0) {
                    return MotionLaw.holding();
                }
                return equation.resistanceN(s, v) >= 0.0 ? fullPower(l, permille, v) : l.braking(permille);
            default:
                return null;
        }
    }

    private TrainMotionLaws lawsOf(TrainModel train) {
        if (train != lawsOf) {
            laws = TrainMotionLaws.of(train);
            lawsOf = train;
        }
        return laws;
    }

    /** Runge–Kutta steps no longer than the speed's time constant, where the forces have no closed form. */
    private void numerically(MotionEquation equation, DrivingMode mode, double[] y, double stepS) {
        double left = stepS;
        for (int k = 0; k < MAX_PIECES && left > 0.0; k++) {
            double s = y[POSITION];
            double v = y[SPEED];
            double a = equation.acceleration(mode, s, v);
            double traction = equation.lastTractionN();
            double dv = 1e-6 * Math.max(1.0, Math.abs(v));
            double slope = Math.abs(equation.acceleration(mode, s, v + dv) - a) / dv;
            double cap = Math.min(slope > 0.0 ? 1.0 / slope : Double.POSITIVE_INFINITY,
                    a != 0.0 ? Math.max(0.05, 0.5 * Math.abs(v)) / Math.abs(a) : Double.POSITIVE_INFINITY);
            double h = k == MAX_PIECES - 1 ? left : Math.min(left, cap);
            numerical.stepFrom(equation, mode, y, h, a, traction);
            left -= h;
        }
    }

    /**
     * {@inheritDoc} Where the forces at the state have a closed form, nothing: a step of any length is exact;
     * elsewhere the Runge–Kutta method's cap.
     */
    @Override
    public double stepCapS(MotionEquation equation, DrivingMode mode, double positionM, double speedMps,
                           double timeConstantS, double speedChangeS) {
        return speedMps >= 0.0 && pieceAt(equation, mode, positionM, speedMps) != null ? MAX_EXACT_STEP_S
                : stepCapS(timeConstantS, speedChangeS);
    }

    /** {@inheritDoc} On the first piece of the step: before it leaves its law's speed band or halts. */
    @Override
    public double timeToSpeedS(MotionEquation equation, DrivingMode mode, double[] start, double speedMps) {
        MotionPiece piece = start[SPEED] >= 0.0 ? pieceAt(equation, mode, start[POSITION], start[SPEED]) : null;
        if (piece == null) {
            return Double.NaN;
        }
        double t = piece.timeToSpeedS(speedMps);
        return t <= piece.timeToLeaveBandS() && t <= piece.haltTimeS() ? t : Double.NaN;
    }

    /** {@inheritDoc} On the first piece of the step, as {@link #timeToSpeedS}. */
    @Override
    public double timeToPositionS(MotionEquation equation, DrivingMode mode, double[] start, double positionM) {
        MotionPiece piece = start[SPEED] >= 0.0 ? pieceAt(equation, mode, start[POSITION], start[SPEED]) : null;
        if (piece == null) {
            return Double.NaN;
        }
        double t = piece.timeToDistanceS(positionM - start[POSITION], scratch);
        return t <= piece.timeToLeaveBandS() && t <= piece.haltTimeS() ? t : Double.NaN;
    }

    @Override
    public int order() {
        return Integer.MAX_VALUE;
    }

    @Override
    public String name() {
        return "closed form";
    }
}
