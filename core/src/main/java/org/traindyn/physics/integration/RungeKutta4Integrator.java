package org.traindyn.physics.integration;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;

/**
 * The classical fourth-order Runge–Kutta method on {ds/dt = v, dv/dt = a(s, v), dW/dt = F·v}.
 * Four force evaluations a step, no allocation.
 */
public final class RungeKutta4Integrator implements MotionIntegrator {

    @Override
    public void step(MotionEquation eq, DrivingMode mode, double[] y, double h) {
        double a1 = eq.acceleration(mode, y[POSITION], y[SPEED]);
        stepFrom(eq, mode, y, h, a1, eq.lastTractionN());
    }

    /** {@inheritDoc} The first of the four evaluations is the one given. */
    @Override
    public void stepFrom(MotionEquation eq, DrivingMode mode, double[] y, double h, double a1, double traction1) {
        double s = y[POSITION];
        double v = y[SPEED];
        double p1 = traction1 * v;

        double s2 = s + 0.5 * h * v;
        double v2 = v + 0.5 * h * a1;
        double a2 = eq.acceleration(mode, s2, v2);
        double p2 = eq.lastTractionN() * v2;

        double s3 = s + 0.5 * h * v2;
        double v3 = v + 0.5 * h * a2;
        double a3 = eq.acceleration(mode, s3, v3);
        double p3 = eq.lastTractionN() * v3;

        double s4 = s + h * v3;
        double v4 = v + h * a3;
        double a4 = eq.acceleration(mode, s4, v4);
        double p4 = eq.lastTractionN() * v4;

        y[POSITION] = s + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
        y[SPEED] = v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        y[WORK] += h / 6.0 * (p1 + 2.0 * p2 + 2.0 * p3 + p4);
    }

    @Override
    public int order() {
        return 4;
    }

    @Override
    public String name() {
        return "RK4";
    }
}
