package org.traindyn.physics.motion;

import static org.traindyn.physics.motion.Remainders.log1pSecond;
import static org.traindyn.physics.motion.Remainders.sinRemainder;

/**
 * The motion under a law without real roots, K = ω² &gt; 0: the acceleration never changes sign (a train
 * braking, or climbing a gradient its effort cannot hold, with γ &lt; 0 and α &lt; 0), written about the
 * centre p = −β/(2γ), where w = v − p obeys w' = K/γ + γw².
 *
 * <p>With θ = ωt, S = sin θ/ω and C = cos θ:
 * <ul>
 * <li>v(t) = v0 + f0·S/(C − g0·S) (the tangent addition theorem applied to tan(θ0 + θ));</li>
 * <li>t(v) = atan2(ω·|Δv|, |f0 + g0Δv|·sign)/ω, in (0, π/ω);</li>
 * <li>s = v0·t − f0·N/(ω² + g0²), N = ln(C − g0S) + g0·t (the integral of w = −(ln u)'/γ with u = C − g0S,
 *     and γf0 = ω² + g0²), N summed as y²·M(y) + (C − 1) + g0·t·θ²·(θ − sin θ)/θ³ with y = C − 1 − g0S,
 *     M(y) = (log1p(y) − y)/y², every part free of cancellation for small θ.</li>
 * </ul>
 */
final class ComplexRootPiece extends MotionPiece {

    /** ω = √K, 1/s. */
    private final double omega;
    /** ω² + g0² = γ·f0, 1/s². */
    private final double h;

    private final double haltTimeS;
    private final double haltDistanceM;

    ComplexRootPiece(MotionLaw law, double initialSpeedMps) {
        super(law, initialSpeedMps);
        this.omega = Math.sqrt(law.invariantPerS2());
        this.h = law.invariantPerS2() + g0 * g0;
        this.haltTimeS = findHaltTime();
        this.haltDistanceM = findHaltDistance(haltTimeS);
    }

    @Override
    public double haltTimeS() {
        return haltTimeS;
    }

    @Override
    public double haltDistanceM() {
        return haltDistanceM;
    }

    @Override
    public double limitSpeedMps() {
        return f0 < 0.0 ? 0.0 : Double.POSITIVE_INFINITY;
    }

    @Override
    double speed(double timeS) {
        double theta = omega * timeS;
        double s = Math.sin(theta) / omega;
        double den = Math.cos(theta) - g0 * s;
        if (!(den > 0.0)) {
            return f0 > 0.0 ? Double.POSITIVE_INFINITY : 0.0;
        }
        return v0 + f0 * s / den;
    }

    @Override
    double distance(double timeS) {
        double theta = omega * timeS;
        double sin = Math.sin(theta);
        double cos = Math.cos(theta);
        double cosMinusOne = cos > 0.0 ? -sin * sin / (1.0 + cos) : cos - 1.0;
        return along(timeS, theta, sin / omega, sin, cosMinusOne);
    }

    @Override
    double halleyStepTo(double timeS, double distanceM, double[] speedAndAcceleration) {
        double theta = omega * timeS;
        double sin = Math.sin(theta);
        double cos = Math.cos(theta);
        double s = sin / omega;
        double den = cos - g0 * s;
        double v = den > 0.0 ? Math.max(0.0, v0 + f0 * s / den) : f0 > 0.0 ? Double.POSITIVE_INFINITY : 0.0;
        double cosMinusOne = cos > 0.0 ? -sin * sin / (1.0 + cos) : cos - 1.0;
        double a = law.accelerationMps2(v);
        speedAndAcceleration[0] = v;
        speedAndAcceleration[1] = a;
        return halleyStep(along(timeS, theta, s, sin, cosMinusOne) - distanceM, v, a);
    }

    /** s from θ = ωt, S = sin θ/ω and C − 1. */
    private double along(double timeS, double theta, double s, double sin, double cosMinusOne) {
        double y = cosMinusOne - g0 * s;
        if (!(y > -1.0)) {
            return f0 > 0.0 ? Double.POSITIVE_INFINITY : Double.NaN;
        }
        double n = y * y * log1pSecond(y) + cosMinusOne + g0 * timeS * theta * theta * sinRemainder(theta, sin);
        return v0 * timeS - f0 * n / h;
    }

    @Override
    double timeToReach(double speedMps) {
        double dv = speedMps - v0;
        if ((dv > 0.0) != (f0 > 0.0)) {
            return Double.POSITIVE_INFINITY;
        }
        return angle(dv) / omega;
    }

    /** θ at which Δv is reached: cot θ = (f0 + g0Δv)/(ωΔv), θ in (0, π). */
    private double angle(double dv) {
        double x = f0 > 0.0 ? f0 + g0 * dv : -(f0 + g0 * dv);
        return Math.atan2(omega * Math.abs(dv), x);
    }

    @Override
    double distanceToReach(double speedMps) {
        return distanceToReach(speedMps, null);
    }

    @Override
    double distanceToReach(double speedMps, double[] timeS) {
        double dv = speedMps - v0;
        if ((dv > 0.0) != (f0 > 0.0)) {
            if (timeS != null) {
                timeS[0] = Double.POSITIVE_INFINITY;
            }
            return Double.POSITIVE_INFINITY;
        }
        // sin θ, cos θ and S from the right triangle of legs ω|Δv| and x, with no trigonometric call.
        double x = f0 > 0.0 ? f0 + g0 * dv : -(f0 + g0 * dv);
        double opposite = omega * Math.abs(dv);
        double theta = Math.atan2(opposite, x);
        if (timeS != null) {
            // As timeToReach: the same angle.
            timeS[0] = theta / omega;
        }
        double r = Math.sqrt(opposite * opposite + x * x);
        double sin = opposite / r;
        double cosMinusOne = x > 0.0 ? -opposite * opposite / (r * (r + x)) : (x - r) / r;
        return along(theta / omega, theta, Math.abs(dv) / r, sin, cosMinusOne);
    }

    @Override
    double closedFormTimeToDistance(double distanceM) {
        return Double.NaN;
    }
}
