package org.traindyn.runtime;

import java.util.function.Supplier;
import org.traindyn.physics.Checks;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;

/**
 * Computes the fastest run of one train over a route: full traction up to the allowed speed, hold
 * it (at full power on a climb where it cannot be held, braking downhill), and brake at the last
 * moment to meet every lower limit at its start and every stop at its position; after a
 * restriction the train keeps the lower speed until its rear has cleared it.
 *
 * <p>Immutable settings with {@code withX} copies; each {@link #calculate} is independent, so one
 * calculator may serve several threads.
 */
public final class RunningTimeCalculator {

    /** Default integration step, s. */
    public static final double DEFAULT_STEP_S = 2.0;

    private final MassModel massModel;
    private final double stepS;
    private final Supplier<MotionIntegrator> integrator;

    private RunningTimeCalculator(MassModel massModel, double stepS, Supplier<MotionIntegrator> integrator) {
        this.massModel = massModel;
        this.stepS = stepS;
        this.integrator = integrator;
    }

    /** @return point mass, RK4, 2 s steps (with every event located exactly) */
    public static RunningTimeCalculator withDefaults() {
        return new RunningTimeCalculator(MassModel.POINT_MASS, DEFAULT_STEP_S, RungeKutta4Integrator::new);
    }

    /**
     * @param model point mass or homogeneous strip
     * @return a copy with the mass model
     */
    public RunningTimeCalculator withMassModel(MassModel model) {
        return new RunningTimeCalculator(Checks.notNull("mass model", model), stepS, integrator);
    }

    /**
     * @param seconds the longest integration step, s, > 0
     * @return a copy with the step
     */
    public RunningTimeCalculator withStepS(double seconds) {
        return new RunningTimeCalculator(massModel, Checks.positive("step (s)", seconds), integrator);
    }

    /**
     * @param factory makes a fresh integrator for each calculation (integrators are not thread-safe)
     * @return a copy with the integrator
     */
    public RunningTimeCalculator withIntegrator(Supplier<MotionIntegrator> factory) {
        return new RunningTimeCalculator(massModel, stepS, Checks.notNull("integrator", factory));
    }

    /** @return the mass model */
    public MassModel massModel() {
        return massModel;
    }

    /** @return the longest integration step, s */
    public double stepS() {
        return stepS;
    }

    /**
     * The fastest run of a train over a route, from rest at its start to rest at its end.
     *
     * @param train the train
     * @param route the route
     * @return running time, timed points, energy and trajectory
     * @throws IllegalArgumentException if the route is shorter than the train
     * @throws RunningTimeException if the train cannot complete the run (it stalls on a climb)
     */
    public RunningTimeResult calculate(TrainModel train, Route route) {
        Checks.notNull("train", train);
        Checks.notNull("route", route);
        if (route.lengthM() < train.lengthM()) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "route '%s' is %.1f m long, shorter than the train (%.1f m)", route.name(), route.lengthM(),
                    train.lengthM()));
        }
        return new FastestRun(train, route, massModel, stepS, integrator.get()).run();
    }
}
