package org.traindyn.physics.motion;

/**
 * Classical Runge–Kutta 4 on ds/dt = v, dv/dt = f(v) of a {@link MotionLaw}, at a fixed step, with the state
 * accumulated by Kahan's compensated summation so that tens of thousands of steps add no rounding of their own
 * above 1e-12: what it leaves is the method's own truncation error, O(h⁴). For tests.
 */
final class CompensatedRk4 {

    private final MotionLaw law;
    private final double stepS;
    private double s;
    private double sCarry;
    private double v;
    private double vCarry;
    private long steps;

    CompensatedRk4(MotionLaw law, double v0, double stepS) {
        this.law = law;
        this.v = v0;
        this.stepS = stepS;
    }

    /** Advances one step. */
    void step() {
        double h = stepS;
        double k1 = law.accelerationMps2(v);
        double v2 = v + 0.5 * h * k1;
        double k2 = law.accelerationMps2(v2);
        double v3 = v + 0.5 * h * k2;
        double k3 = law.accelerationMps2(v3);
        double v4 = v + h * k3;
        double k4 = law.accelerationMps2(v4);
        double ds = h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
        double dv = h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        double ys = ds - sCarry;
        double ts = s + ys;
        sCarry = (ts - s) - ys;
        s = ts;
        double yv = dv - vCarry;
        double tv = v + yv;
        vCarry = (tv - v) - yv;
        v = tv;
        steps++;
    }

    /** @return time reached, s (steps × step) */
    double timeS() {
        return steps * stepS;
    }

    double distanceM() {
        return s;
    }

    double speedMps() {
        return v;
    }
}
