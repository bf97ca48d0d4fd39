package org.traindyn.physics.integration;

import org.apache.commons.math3.ode.FirstOrderDifferentialEquations;
import org.apache.commons.math3.ode.nonstiff.DormandPrince54Integrator;
import org.traindyn.physics.Checks;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;

/**
 * Adaptive Dormand–Prince 5(4) from Apache Commons Math: each call integrates over the requested
 * interval with its own step-size control to the given tolerances. Unlike the fixed-step methods it
 * allocates a little per call (Commons Math's step interpolator).
 */
public final class DormandPrinceIntegrator implements MotionIntegrator {

    private final DormandPrince54Integrator integrator;
    private final Problem problem = new Problem();
    private final double[] work = new double[STATE_SIZE];

    /**
     * @param absoluteTolerance absolute error allowed per step on s (m) and v (m/s), &gt; 0
     * @param relativeTolerance relative error allowed per step on s and v, &gt; 0
     */
    public DormandPrinceIntegrator(double absoluteTolerance, double relativeTolerance) {
        Checks.positive("absolute tolerance", absoluteTolerance);
        Checks.positive("relative tolerance", relativeTolerance);
        // The work W rides along but does not steer the step size: its tolerance is absolute only (1 kJ, in
        // MJ), so that a step from a state does not depend on the work done before it.
        this.integrator = new DormandPrince54Integrator(1e-9, 1e6,
                new double[] {absoluteTolerance, absoluteTolerance, 1e-3},
                new double[] {relativeTolerance, relativeTolerance, 0.0});
    }

    /** With tolerances of 1e-9 absolute and 1e-10 relative. */
    public DormandPrinceIntegrator() {
        this(1e-9, 1e-10);
    }

    @Override
    public void step(MotionEquation equation, DrivingMode mode, double[] y, double stepS) {
        problem.equation = equation;
        problem.mode = mode;
        System.arraycopy(y, 0, work, 0, STATE_SIZE);
        // Work is integrated in MJ (its own absolute tolerance, see the constructor).
        work[WORK] = y[WORK] * 1e-6;
        integrator.integrate(problem, 0.0, work, stepS, work);
        y[POSITION] = work[POSITION];
        y[SPEED] = work[SPEED];
        y[WORK] = work[WORK] * 1e6;
    }

    @Override
    public int order() {
        return 5;
    }

    @Override
    public String name() {
        return "Dormand-Prince 5(4)";
    }

    private static final class Problem implements FirstOrderDifferentialEquations {
        MotionEquation equation;
        DrivingMode mode;

        @Override
        public int getDimension() {
            return STATE_SIZE;
        }

        @Override
        public void computeDerivatives(double t, double[] y, double[] yDot) {
            double s = y[POSITION];
            double v = y[SPEED];
            yDot[POSITION] = v;
            yDot[SPEED] = equation.acceleration(mode, s, v);
            yDot[WORK] = equation.lastTractionN() * v * 1e-6;
        }
    }
}
