package org.traindyn.runtime;

import java.util.function.Supplier;
import org.traindyn.physics.Checks;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.integration.ClosedFormIntegrator;
import org.traindyn.physics.integration.MotionIntegrator;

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

    /**
     * Default step, s: the trajectory's sampling step, and the longest integration step where the motion has no
     * closed form.
     */
    public static final double DEFAULT_STEP_S = 2.0;

    private final MassModel massModel;
    private final double stepS;
    private final Supplier<MotionIntegrator> integrator;
    private final boolean keepTrajectory;

    private RunningTimeCalculator(MassModel massModel, double stepS, Supplier<MotionIntegrator> integrator,
                                  boolean keepTrajectory) {
        this.massModel = massModel;
        this.stepS = stepS;
        this.integrator = integrator;
        this.keepTrajectory = keepTrajectory;
    }

    /**
     * The default calculation: point mass; the motion in closed form wherever the forces have one
     * ({@link ClosedFormIntegrator}: a tabulated tractive effort, a quadratic resistance, a constant deceleration or
     * braking force, and the track the same along each stretch), each piece running to its next event at once,
     * every event at its exact time; the classical Runge–Kutta method in steps of at most 2 s elsewhere (an adhesion
     * cap, a tabulated resistance, the strip while a change of gradient lies under the train); the trajectory kept,
     * sampled every 2 s.
     *
     * @return the calculator
     */
    public static RunningTimeCalculator withDefaults() {
        return new RunningTimeCalculator(MassModel.POINT_MASS, DEFAULT_STEP_S, ClosedFormIntegrator::new, true);
    }

    /**
     * @param model point mass or homogeneous strip
     * @return a copy with the mass model
     */
    public RunningTimeCalculator withMassModel(MassModel model) {
        return new RunningTimeCalculator(Checks.notNull("mass model", model), stepS, integrator, keepTrajectory);
    }

    /**
     * @param seconds the longest integration step, s, within {@link PhysicalRange#STEP_S} (0.01 – 60 s); with the
     *                closed form (the default) the step at which the trajectory samples a piece, and the longest
     *                integration step where the motion has no closed form
     * @return a copy with the step
     * @throws IllegalArgumentException outside that range (the work grows as 1/step)
     */
    public RunningTimeCalculator withStepS(double seconds) {
        return new RunningTimeCalculator(massModel, PhysicalRange.STEP_S.check("step (s)", seconds), integrator,
                keepTrajectory);
    }

    /**
     * @param factory makes a fresh integrator for each calculation (integrators are not thread-safe)
     * @return a copy with the integrator
     */
    public RunningTimeCalculator withIntegrator(Supplier<MotionIntegrator> factory) {
        return new RunningTimeCalculator(massModel, stepS, Checks.notNull("integrator", factory), keepTrajectory);
    }

    /**
     * Whether results keep their trajectory (every sample of the run). Without it the memory of a calculation
     * is bounded by the route (its points and stops), not by the number of steps, which grows as 1/step:
     * for the totals and the timed points alone.
     *
     * @param keep true (the default) to keep it, false not to
     * @return a copy with the choice
     */
    public RunningTimeCalculator withTrajectory(boolean keep) {
        return new RunningTimeCalculator(massModel, stepS, integrator, keep);
    }

    /** @return whether results keep their trajectory */
    public boolean keepsTrajectory() {
        return keepTrajectory;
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
     * @throws IllegalArgumentException if the route is shorter than the train, or a point of interest measured
     *         at the rear lies where this train's rear never gets (within its length of the route's end)
     * @throws RunningTimeException if the run is physically impossible (the train stalls on a climb, or its
     *         brakes are too weak for a fall), with the position, the speed and the cause
     */
    public RunningTimeResult calculate(TrainModel train, Route route) {
        Checks.notNull("train", train);
        Checks.notNull("route", route);
        if (route.lengthM() < train.lengthM()) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "route '%s' is %.1f m long, shorter than the train (%.1f m)", route.name(), route.lengthM(),
                    train.lengthM()));
        }
        for (Route.PointOfInterest p : route.pointsOfInterest()) {
            if (p.measuredAt() == Route.Measure.REAR && p.positionM() + train.lengthM() > route.endM()) {
                throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                        "route '%s': point of interest '%s' at %s m is measured at the rear, which this train"
                                + " (%.1f m long) never gets past: the run ends with its rear at %.3f m",
                        route.name(), p.name(), p.positionM(), train.lengthM(), route.endM() - train.lengthM()));
            }
        }
        return new FastestRun(train, route, massModel, stepS, integrator.get(), keepTrajectory).run();
    }
}
