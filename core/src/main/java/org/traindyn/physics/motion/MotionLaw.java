package org.traindyn.physics.motion;

import java.util.Locale;

/**
 * An equation of motion whose acceleration is a quadratic in speed, {@code dv/dt = α + βv + γv²} (m/s², with
 * v in m/s, β in 1/s, γ in 1/m), valid on a band of speeds. A train's equation has this form wherever its
 * tractive effort is linear in speed (between two points of its table, or constant), its resistance quadratic
 * (Davis and every standard formula) and the track under it of constant gradient, curve and tunnel; braking
 * with a constant force or a constant deceleration has it too. Immutable.
 *
 * <p>The law is held centred on a reference speed v_r (a table point, where it was built):
 * {@code f(v) = a + b·(v − v_r) + γ·(v − v_r)²}, so that the acceleration near the reference keeps the
 * precision of the forces it came from. Its invariant {@code K = γ·f(v) − (f'(v)/2)² = αγ − β²/4} (1/s²,
 * minus a quarter of the discriminant, the same at every speed) decides the kind of motion: K ≤ 0, two real
 * roots (balancing speeds) or a double one, solved with exponentials and logarithms; K &gt; 0, no real root,
 * solved with tangents and arctangents. {@link #from} gives the motion from a speed.
 */
public final class MotionLaw {

    private static final MotionLaw AT_REST = constantAcceleration(0.0);

    private final double referenceSpeedMps;
    private final double accelerationAtReferenceMps2;
    private final double slopeAtReferencePerS;
    private final double quadraticPerM;
    private final double invariantPerS2;
    private final double lowSpeedMps;
    private final double highSpeedMps;

    private MotionLaw(double referenceSpeedMps, double accelerationMps2, double slopePerS, double quadraticPerM,
            double lowSpeedMps, double highSpeedMps) {
        this.referenceSpeedMps = finite("reference speed (m/s)", referenceSpeedMps);
        this.accelerationAtReferenceMps2 = finite("acceleration (m/s^2)", accelerationMps2);
        this.slopeAtReferencePerS = finite("acceleration slope (1/s)", slopePerS);
        this.quadraticPerM = finite("quadratic coefficient (1/m)", quadraticPerM);
        if (!(lowSpeedMps >= 0.0 && highSpeedMps >= lowSpeedMps) || Double.isInfinite(lowSpeedMps)) {
            throw new IllegalArgumentException("speed band must be 0 <= low <= high, was " + lowSpeedMps + " to "
                    + highSpeedMps + " m/s");
        }
        this.lowSpeedMps = lowSpeedMps;
        this.highSpeedMps = highSpeedMps;
        // K = γa − b²/4 with b² split exactly into its rounded value and its rounding error, so that K keeps
        // its precision near 0, where the kind of motion changes.
        double bb = slopePerS * slopePerS;
        double bbError = Math.fma(slopePerS, slopePerS, -bb);
        this.invariantPerS2 = Math.fma(quadraticPerM, accelerationMps2, -0.25 * bb) - 0.25 * bbError;
    }

    private static double finite(String field, double value) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException(field + " must be a finite number, was " + value);
        }
        return value;
    }

    /**
     * The law {@code dv/dt = α + βv + γv²} at every speed.
     *
     * @param alphaMps2 α, m/s²
     * @param betaPerS β, 1/s
     * @param gammaPerM γ, 1/m
     * @return the law
     */
    public static MotionLaw of(double alphaMps2, double betaPerS, double gammaPerM) {
        return new MotionLaw(0.0, alphaMps2, betaPerS, gammaPerM, 0.0, Double.POSITIVE_INFINITY);
    }

    /**
     * The law written about a reference speed: {@code dv/dt = a + b·(v − v_r) + γ·(v − v_r)²}, at every speed.
     *
     * @param referenceSpeedMps v_r, m/s
     * @param accelerationMps2 a, the acceleration at v_r, m/s²
     * @param slopePerS b, d(dv/dt)/dv at v_r, 1/s
     * @param gammaPerM γ, 1/m
     * @return the law
     */
    public static MotionLaw centred(double referenceSpeedMps, double accelerationMps2, double slopePerS,
            double gammaPerM) {
        return new MotionLaw(referenceSpeedMps, accelerationMps2, slopePerS, gammaPerM, 0.0, Double.POSITIVE_INFINITY);
    }

    /**
     * A constant acceleration (a constant deceleration when negative).
     *
     * @param accelerationMps2 dv/dt, m/s²
     * @return the law
     */
    public static MotionLaw constantAcceleration(double accelerationMps2) {
        return of(accelerationMps2, 0.0, 0.0);
    }

    /** @return dv/dt = 0: a train holding its speed, or standing */
    public static MotionLaw holding() {
        return AT_REST;
    }

    /**
     * The same law, said to be valid only between two speeds (the points of a tractive-effort table around it).
     *
     * @param lowMps lowest speed, m/s, not negative
     * @param highMps highest speed, m/s, not below the lowest (+∞ for no bound)
     * @return the law with that band
     */
    public MotionLaw withSpeedBand(double lowMps, double highMps) {
        return new MotionLaw(referenceSpeedMps, accelerationAtReferenceMps2, slopeAtReferencePerS, quadraticPerM,
                lowMps, highMps);
    }

    /** @return the law of the same motion run backwards in time, dv/dτ = −f(v), on the same band */
    MotionLaw reversed() {
        return new MotionLaw(referenceSpeedMps, -accelerationAtReferenceMps2, -slopeAtReferencePerS, -quadraticPerM,
                lowSpeedMps, highSpeedMps);
    }

    /**
     * The acceleration at a speed.
     *
     * @param speedMps speed, m/s
     * @return dv/dt, m/s²
     */
    public double accelerationMps2(double speedMps) {
        double d = speedMps - referenceSpeedMps;
        return accelerationAtReferenceMps2 + d * (slopeAtReferencePerS + quadraticPerM * d);
    }

    /**
     * Half the derivative of the acceleration with respect to speed, {@code (β + 2γv)/2}: the rate at which
     * a small difference of speed grows (positive) or dies away (negative) is twice this.
     *
     * @param speedMps speed, m/s
     * @return (d(dv/dt)/dv)/2, 1/s
     */
    public double halfSlopePerS(double speedMps) {
        return 0.5 * slopeAtReferencePerS + quadraticPerM * (speedMps - referenceSpeedMps);
    }

    /** @return the speed the law is written about, m/s: {@code accelerationMps2} there and {@code halfSlopePerS} there are its own coefficients, unrounded */
    public double referenceSpeedMps() {
        return referenceSpeedMps;
    }

    /** @return α, the acceleration at rest, m/s² */
    public double alphaMps2() {
        return accelerationMps2(0.0);
    }

    /** @return β, the slope of the acceleration at rest, 1/s */
    public double betaPerS() {
        return slopeAtReferencePerS - 2.0 * quadraticPerM * referenceSpeedMps;
    }

    /** @return γ, 1/m */
    public double gammaPerM() {
        return quadraticPerM;
    }

    /** @return K = αγ − β²/4, 1/s²: ≤ 0 with real roots (balancing speeds), &gt; 0 without */
    public double invariantPerS2() {
        return invariantPerS2;
    }

    /** @return the lowest speed the law is valid at, m/s */
    public double lowSpeedMps() {
        return lowSpeedMps;
    }

    /** @return the highest speed the law is valid at, m/s (+∞ for no bound) */
    public double highSpeedMps() {
        return highSpeedMps;
    }

    /**
     * The motion under this law from a speed, at time 0 and distance 0.
     *
     * @param initialSpeedMps speed at the start, m/s, not negative
     * @return the piece of motion
     */
    public MotionPiece from(double initialSpeedMps) {
        if (!(initialSpeedMps >= 0.0) || Double.isInfinite(initialSpeedMps)) {
            throw new IllegalArgumentException("initial speed must be a finite number >= 0 m/s, was "
                    + initialSpeedMps);
        }
        return invariantPerS2 > 0.0 ? new ComplexRootPiece(this, initialSpeedMps)
                : new RealRootPiece(this, initialSpeedMps);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "dv/dt = %.9g %+.9g*v %+.9g*v^2 m/s^2 on [%.4g, %.4g] m/s", alphaMps2(),
                betaPerS(), quadraticPerM, lowSpeedMps, highSpeedMps);
    }
}
