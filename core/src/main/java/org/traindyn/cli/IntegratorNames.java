package org.traindyn.cli;

import java.util.function.Supplier;
import org.traindyn.physics.integration.ClosedFormIntegrator;
import org.traindyn.physics.integration.DormandPrinceIntegrator;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.PaperEulerIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;

/**
 * The integrators as the commands name them ({@code --integrator}): {@code exact} (the motion in closed form where
 * the forces have one, RK4 where not), {@code rk4}, {@code euler} (the paper's eqs. 21–22), {@code dp}
 * (Dormand–Prince).
 */
public final class IntegratorNames {

    private IntegratorNames() {
    }

    /**
     * @param name a name as on the command line
     * @return a factory of that integrator, or null if no integrator has that name
     */
    public static Supplier<MotionIntegrator> named(String name) {
        switch (name) {
            case "exact":
                return ClosedFormIntegrator::new;
            case "rk4":
                return RungeKutta4Integrator::new;
            case "euler":
                return PaperEulerIntegrator::new;
            case "dp":
                return DormandPrinceIntegrator::new;
            default:
                return null;
        }
    }

    /**
     * @param name a name that {@link #named} does not know
     * @return the one-line refusal of the option, naming the names it takes
     */
    public static String refusal(String name) {
        return "--integrator must be exact, rk4, euler or dp, was '" + Arguments.abbreviated(name) + "'";
    }
}
