package org.traindyn.physics.motion;

import static org.traindyn.physics.motion.Remainders.expm1;
import static org.traindyn.physics.motion.Remainders.log1p;
import static org.traindyn.physics.motion.Remainders.log1pOverX;
import static org.traindyn.physics.motion.Remainders.log1pSecond;

/**
 * The motion under a law with real roots, K = −μ² ≤ 0 (two balancing speeds r ± μ/|γ| about the centre, a
 * double root when μ = 0, one root when γ = 0), written about the root r nearest the initial speed.
 *
 * <p>With w = v − r, the law is w' = λw + γw² with λ = f'(r) = 2σμ (σ = the sign of g0 = f'(v0)/2: the nearest
 * root attracts, σ = −1, or repels, σ = +1). Its solution is logistic: w = w0·e^{λt}/(1 − κφ) with
 * {@code φ(t) = (e^{λt} − 1)/λ} (s; t when λ = 0) and κ = γ·w0 = σγf0/n, n = |g0| + μ, w0 = σf0/n. Hence
 * <ul>
 * <li>v(t) = v0 + f0/(ψ − κ), ψ = 1/φ;</li>
 * <li>t(v) = log1p(λΦ)/λ with Φ = Δv/(f0 + κΔv) (the value of φ when v is reached);</li>
 * <li>s = r·t − log1p(−κφ)/γ = r·t + w0·φ·L(−κφ), L(x) = log1p(x)/x (partial fractions of v/f: the term of
 *     each root), used where |r| &lt; v0;</li>
 * <li>otherwise s = v0·t − f0·φ²·(2ρ1·M(λφ) + ρ2·M(−κφ)), M(y) = (log1p(y) − y)/y², ρ1 = μ/n, ρ2 = γf0/n²
 *     (2ρ1 + ρ2 = 1), which has no division by γ, β or μ and so holds through γ = 0 (the exponential:
 *     ρ2 = 0, λ = β), β = γ = 0 (constant acceleration: ρ1 = 0, ρ2 = 1, λ = κ = 0) and the double root;</li>
 * <li>for a repelling nearest root after more than one time constant, where the two terms above would cancel,
 *     the same integral expanded about the far root: s = v0·t + f0·(−t/n − L(z1)/(2μn) + e^{2μt}·L(z2)/n²),
 *     z1 = γf0/(2μn), z2 = −γf0·e^{2μt}/n².</li>
 * </ul>
 */
final class RealRootPiece extends MotionPiece {

    /** A repelling root's growth over more than this many (λ·t) is taken from the far-root form. */
    private static final double GROWTH_BOUND = 1.0;

    /** μ = √(−K), 1/s. */
    private final double mu;
    /** σ = ±1: the nearest root repels (+1) or attracts (−1). */
    private final double sigma;
    /** n = |g0| + μ, 1/s. */
    private final double n;
    /** λ = f'(r) = 2σμ, 1/s. */
    private final double lambda;
    /** κ = γ·(v0 − r), 1/s. */
    private final double kappa;
    /** ρ1 = μ/n and ρ2 = γf0/n², the weights of the two remainders (2ρ1 + ρ2 = 1). */
    private final double rho1;
    private final double rho2;
    /** γ·f0, 1/s². */
    private final double gammaF0;
    /** w0 = v0 − r, m/s. */
    private final double w0;
    /** r, the root nearest v0, m/s. */
    private final double root;
    /** Whether s is taken as r·t + …: where |r| &lt; v0, so that v0·t would cancel more. */
    private final boolean rootForm;

    private final double haltTimeS;
    private final double haltDistanceM;

    RealRootPiece(MotionLaw law, double initialSpeedMps) {
        super(law, initialSpeedMps);
        this.mu = Math.sqrt(-law.invariantPerS2());
        this.sigma = g0 > 0.0 ? 1.0 : -1.0;
        this.n = Math.abs(g0) + mu;
        this.lambda = 2.0 * sigma * mu;
        this.gammaF0 = law.gammaPerM() * f0;
        if (n > 0.0) {
            this.kappa = sigma * gammaF0 / n;
            this.rho1 = mu / n;
            this.rho2 = gammaF0 / (n * n);
            this.w0 = sigma * f0 / n;
            this.root = v0 - w0;
        } else {
            // β = γ = 0 (or standing still at a double root): a constant acceleration.
            this.kappa = 0.0;
            this.rho1 = 0.0;
            this.rho2 = 1.0;
            this.w0 = Double.POSITIVE_INFINITY;
            this.root = Double.NaN;
        }
        this.rootForm = n > 0.0 && Math.abs(root) < v0;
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
        if (haltTimeS() < Double.POSITIVE_INFINITY) {
            return 0.0;
        }
        if (f0 == 0.0) {
            return v0;
        }
        if (sigma < 0.0 && n > 0.0) {
            return root;
        }
        return kappa < 0.0 ? v0 - f0 / kappa : Double.POSITIVE_INFINITY;
    }

    @Override
    double speed(double timeS) {
        double psi = lambda == 0.0 ? 1.0 / timeS : lambda / expm1(lambda * timeS);
        double den = psi - kappa;
        if (!(den > 0.0)) {
            // Past the finite time in which a law with γf0 > 0 runs away.
            return f0 > 0.0 ? Double.POSITIVE_INFINITY : 0.0;
        }
        return v0 + f0 / den;
    }

    @Override
    double distance(double timeS) {
        double x = lambda * timeS;
        if (x > GROWTH_BOUND) {
            return v0 * timeS + f0 * aboutFarRoot(timeS, x);
        }
        return distance(timeS, x, lambda == 0.0 ? timeS : expm1(x) / lambda);
    }

    @Override
    double distanceAndSpeed(double timeS, double[] speed) {
        if (lambda == 0.0) {
            return super.distanceAndSpeed(timeS, speed);
        }
        // One exponential for both: speed(t) and distance(t) each take expm1(λt).
        double x = lambda * timeS;
        double e = expm1(x);
        double den = lambda / e - kappa;
        speed[0] = Math.max(0.0, !(den > 0.0) ? (f0 > 0.0 ? Double.POSITIVE_INFINITY : 0.0) : v0 + f0 / den);
        return x > GROWTH_BOUND ? v0 * timeS + f0 * aboutFarRoot(timeS, x) : distance(timeS, x, e / lambda);
    }

    /** s(t) with x = λt ≤ the growth bound and φ(t). */
    private double distance(double timeS, double x, double phi) {
        if (!(kappa * phi < 1.0)) {
            return f0 > 0.0 ? Double.POSITIVE_INFINITY : 0.0;
        }
        if (rootForm) {
            return root * timeS + w0 * phi * log1pOverX(-kappa * phi);
        }
        return v0 * timeS - f0 * phi * phi * (2.0 * rho1 * log1pSecond(lambda * phi, x)
                + rho2 * log1pSecond(-kappa * phi));
    }

    @Override
    double halleyStepTo(double timeS, double distanceM, double[] speedAndAcceleration) {
        double x = lambda * timeS;
        double phi = lambda == 0.0 ? timeS : expm1(x) / lambda;
        double den = 1.0 / phi - kappa;
        double v = den > 0.0 ? v0 + f0 / den : f0 > 0.0 ? Double.POSITIVE_INFINITY : 0.0;
        double s = x > GROWTH_BOUND ? v0 * timeS + f0 * aboutFarRoot(timeS, x) : distance(timeS, x, phi);
        double speed = Math.max(v, 0.0);
        double a = law.accelerationMps2(v);
        speedAndAcceleration[0] = speed;
        speedAndAcceleration[1] = a;
        return halleyStep(s - distanceM, speed, a);
    }

    /** (s − v0·t)/f0 about the far root, for a repelling nearest root (λ = 2μ &gt; 0) and x = λt &gt; 1. */
    private double aboutFarRoot(double timeS, double x) {
        double first = -timeS / n;
        double second = -log1pOverX(gammaF0 / (2.0 * mu * n)) / (2.0 * mu * n);
        double nn = n * n;
        if (gammaF0 == 0.0) {
            return first + second + Math.exp(x) / nn;
        }
        double third;
        if (x > 700.0) {
            // e^{2μt} overflows: log1p(z2) = log(−γf0/n²) + x + log1p(n²/(−γf0)·e^{−x}).
            if (gammaF0 > 0.0) {
                return Double.POSITIVE_INFINITY;
            }
            third = (Math.log(-gammaF0 / nn) + x + Math.log1p(nn / -gammaF0 * Math.exp(-x))) / -gammaF0;
        } else {
            double e = Math.exp(x);
            double z2 = -gammaF0 * e / nn;
            if (!(z2 > -1.0)) {
                return Double.POSITIVE_INFINITY;
            }
            third = Math.abs(z2) <= 1.0 ? e * log1pOverX(z2) / nn : log1p(z2) / -gammaF0;
        }
        return first + second + third;
    }

    @Override
    double timeToReach(double speedMps) {
        double dv = speedMps - v0;
        if (f0 == 0.0 || (dv > 0.0) != (f0 > 0.0)) {
            return Double.POSITIVE_INFINITY;
        }
        double den = f0 + kappa * dv;
        double phi = dv / den;
        double t = lambda == 0.0 ? phi : log1pOfLambdaPhi(dv, den, lambda * phi) / lambda;
        return t > 0.0 ? t : Double.POSITIVE_INFINITY;
    }

    /** log1p(λΦ), near λΦ = −1 (close to the attracting root) from 1 + λΦ = (f0 + σnΔv)/(f0 + κΔv). */
    private double log1pOfLambdaPhi(double dv, double den, double y) {
        return y < -0.5 ? Math.log((f0 + sigma * n * dv) / den) : log1p(y);
    }

    @Override
    double distanceToReach(double speedMps) {
        return distanceToReach(speedMps, null);
    }

    @Override
    double distanceToReach(double speedMps, double[] timeS) {
        double dv = speedMps - v0;
        if (f0 == 0.0 || (dv > 0.0) != (f0 > 0.0)) {
            if (timeS != null) {
                timeS[0] = Double.POSITIVE_INFINITY;
            }
            return Double.POSITIVE_INFINITY;
        }
        double den = f0 + kappa * dv;
        double phi = dv / den;
        double y = lambda * phi;
        double lp = lambda == 0.0 ? 0.0 : log1pOfLambdaPhi(dv, den, y);
        double t = lambda == 0.0 ? phi : lp / lambda;
        if (timeS != null) {
            // As timeToReach: the same logarithm over the same λ.
            timeS[0] = t > 0.0 ? t : Double.POSITIVE_INFINITY;
        }
        if (!(t > 0.0) || t == Double.POSITIVE_INFINITY) {
            // A root at 0 is approached over a finite distance, every other root over an infinite one.
            return rootForm && root == 0.0 && speedMps == 0.0 && t == Double.POSITIVE_INFINITY
                    ? w0 * phi * log1pOverX(-kappa * phi) : Double.POSITIVE_INFINITY;
        }
        if (y > GROWTH_BOUND) {
            return distance(t);
        }
        if (rootForm) {
            return root * t + w0 * phi * log1pOverX(-kappa * phi);
        }
        return v0 * t - f0 * phi * phi * (2.0 * rho1 * log1pSecond(y, lp) + rho2 * log1pSecond(-kappa * phi));
    }

    @Override
    double closedFormTimeToDistance(double distanceM) {
        if (f0 == 0.0) {
            return v0 > 0.0 ? distanceM / v0 : Double.POSITIVE_INFINITY;
        }
        if (n == 0.0) {
            return 2.0 * distanceM / (v0 + Math.sqrt(v0 * v0 + 2.0 * f0 * distanceM));
        }
        return Double.NaN;
    }
}
