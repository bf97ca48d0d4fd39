package org.traindyn.physics.integration;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;

/**
 * The paper's explicit Euler scheme, exactly as its eqs. 21–22:
 * {@code V_i = V_{i−1} + h·φ(V_{i−1})/k} and {@code L_i = L_{i−1} + (V_{i−1} + V_i)/2·h}, where
 * φ/k is the acceleration from the specific forces at the start of the step. First order.
 */
public final class PaperEulerIntegrator implements MotionIntegrator {

    @Override
    public void step(MotionEquation equation, DrivingMode mode, double[] y, double stepS) {
        double s0 = y[POSITION];
        double v0 = y[SPEED];
        double v1 = v0 + stepS * equation.acceleration(mode, s0, v0);
        double traction = equation.lastTractionN();
        double s1 = s0 + (v0 + v1) / 2.0 * stepS;
        y[WORK] += traction * (s1 - s0);
        y[SPEED] = v1;
        y[POSITION] = s1;
    }

    /** {@inheritDoc} Euler's only evaluation is the one given. */
    @Override
    public void stepFrom(MotionEquation equation, DrivingMode mode, double[] y, double stepS,
                         double startAccelerationMps2, double startTractionN) {
        double s0 = y[POSITION];
        double v0 = y[SPEED];
        double v1 = v0 + stepS * startAccelerationMps2;
        double s1 = s0 + (v0 + v1) / 2.0 * stepS;
        y[WORK] += startTractionN * (s1 - s0);
        y[SPEED] = v1;
        y[POSITION] = s1;
    }

    /**
     * Only the time constant: the scheme evaluates the forces at the start of the step alone, and beyond
     * the time constant it overshoots (unstable beyond twice it). Below it, the steps are the paper's.
     */
    @Override
    public double stepCapS(double timeConstantS, double speedChangeS) {
        return timeConstantS;
    }

    @Override
    public int order() {
        return 1;
    }

    @Override
    public String name() {
        return "Euler (paper eqs. 21-22)";
    }
}
