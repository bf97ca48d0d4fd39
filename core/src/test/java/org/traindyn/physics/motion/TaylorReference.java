package org.traindyn.physics.motion;

/**
 * An independent reference for the closed forms: the Taylor series of dv/dt = α + βv + γv², ds/dt = v (as u = v − v_r about the law's reference speed), summed in
 * double-double arithmetic (about 32 significant digits) over steps short enough that forty terms converge to far
 * below a double's rounding. The coefficients follow from the law alone: c0 = u, c1 = f(u),
 * c(k+1) = (β·c(k) + γ·Σ c(j)·c(k−j))/(k + 1). Slow, for tests only.
 */
final class TaylorReference {

    private static final int TERMS = 40;
    /** A step is this share of the time in which the speed's deviations grow or turn by one radian. */
    private static final double STEP_SHARE = 0.05;

    private final double referenceMps;
    private final double alpha;
    private final double beta;
    private final double gamma;
    private final double rate;

    /**
     * The law du/dt = α + βu + γu² of u = v − v_r, as a {@link MotionLaw} holds it about its reference speed
     * (so that the reference integrates the very coefficients the closed forms use).
     *
     * @param law the law
     */
    TaylorReference(MotionLaw law) {
        this.referenceMps = law.referenceSpeedMps();
        this.alpha = law.accelerationMps2(referenceMps);
        this.beta = 2.0 * law.halfSlopePerS(referenceMps);
        this.gamma = law.gammaPerM();
        this.rate = Math.sqrt(Math.abs(alpha * gamma - 0.25 * beta * beta));
    }

    /**
     * Integrates from a speed over a time.
     *
     * @param v0 initial speed, m/s
     * @param timeS time, s, not negative
     * @return {distance (m), speed (m/s)}, each the double nearest the double-double result
     */
    double[] at(double v0, double timeS) {
        double[] state = new double[4];
        double[] u0 = DoubleDouble.sub(v0, 0.0, referenceMps, 0.0);
        state[2] = u0[0];
        state[3] = u0[1];
        double remaining = timeS;
        double[] time = {0.0, 0.0};
        while (remaining > 0.0) {
            double g = Math.abs(0.5 * beta + gamma * state[2]) + rate + Math.sqrt(Math.abs(gamma * alpha));
            double h = g > 0.0 ? Math.min(remaining, STEP_SHARE / g) : remaining;
            // The last step is the exact rest of the time, in double-double.
            double[] hd = h == remaining ? DoubleDouble.sub(timeS, 0.0, time[0], time[1]) : new double[] {h, 0.0};
            step(state, hd);
            double[] t = DoubleDouble.add(time[0], time[1], hd[0], hd[1]);
            time = t;
            remaining = h == remaining ? 0.0 : DoubleDouble.sub(timeS, 0.0, time[0], time[1])[0];
        }
        double[] v = DoubleDouble.add(state[2], state[3], referenceMps, 0.0);
        return new double[] {state[0] + state[1], v[0]};
    }

    /** Advances {s, sLow, v, vLow} by h = {hHigh, hLow}. */
    private void step(double[] state, double[] h) {
        double[] ch = new double[TERMS + 1];
        double[] cl = new double[TERMS + 1];
        ch[0] = state[2];
        cl[0] = state[3];
        // c1 = α + βv + γv².
        double[] vv = DoubleDouble.mul(ch[0], cl[0], ch[0], cl[0]);
        double[] gvv = DoubleDouble.mulD(vv[0], vv[1], gamma);
        double[] bv = DoubleDouble.mulD(ch[0], cl[0], beta);
        double[] bvg = DoubleDouble.add(bv[0], bv[1], gvv[0], gvv[1]);
        double[] c1 = DoubleDouble.add(bvg[0], bvg[1], alpha, 0.0);
        ch[1] = c1[0];
        cl[1] = c1[1];
        for (int k = 1; k < TERMS; k++) {
            double[] conv = {0.0, 0.0};
            for (int j = 0; j <= k; j++) {
                double[] p = DoubleDouble.mul(ch[j], cl[j], ch[k - j], cl[k - j]);
                conv = DoubleDouble.add(conv[0], conv[1], p[0], p[1]);
            }
            double[] a = DoubleDouble.mulD(conv[0], conv[1], gamma);
            double[] b = DoubleDouble.mulD(ch[k], cl[k], beta);
            double[] sum = DoubleDouble.add(a[0], a[1], b[0], b[1]);
            double[] c = DoubleDouble.divD(sum[0], sum[1], k + 1);
            ch[k + 1] = c[0];
            cl[k + 1] = c[1];
        }
        // Horner: v(h) = Σ c_k h^k, s(h) − s = Σ c_k h^(k+1)/(k+1).
        double[] v = {ch[TERMS], cl[TERMS]};
        double[] s = DoubleDouble.divD(ch[TERMS], cl[TERMS], TERMS + 1);
        for (int k = TERMS - 1; k >= 0; k--) {
            double[] vh = DoubleDouble.mul(v[0], v[1], h[0], h[1]);
            v = DoubleDouble.add(vh[0], vh[1], ch[k], cl[k]);
            double[] sh = DoubleDouble.mul(s[0], s[1], h[0], h[1]);
            double[] term = DoubleDouble.divD(ch[k], cl[k], k + 1);
            s = DoubleDouble.add(sh[0], sh[1], term[0], term[1]);
        }
        s = DoubleDouble.mul(s[0], s[1], h[0], h[1]);
        double[] drift = DoubleDouble.mulD(h[0], h[1], referenceMps);
        s = DoubleDouble.add(s[0], s[1], drift[0], drift[1]);
        double[] newS = DoubleDouble.add(state[0], state[1], s[0], s[1]);
        state[0] = newS[0];
        state[1] = newS[1];
        state[2] = v[0];
        state[3] = v[1];
    }
}
