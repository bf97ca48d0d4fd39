package org.traindyn.spark;

import java.io.Serializable;
import org.traindyn.cli.Arguments;
import org.traindyn.cli.IntegratorNames;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.runtime.RunningTimeCalculator;

/**
 * The options of {@code traindyn runtime} that set the calculation ({@code --mass-model}, {@code --step},
 * {@code --integrator}), as plain values: the calculator holds the integrator as a function, which does not ship;
 * each task builds its own from these. Immutable.
 */
final class CalculatorSettings implements Serializable {

    private static final long serialVersionUID = 1L;

    private final String massModel;
    private final double stepS;
    private final String integrator;

    private CalculatorSettings(String massModel, double stepS, String integrator) {
        this.massModel = massModel;
        this.stepS = stepS;
        this.integrator = integrator;
    }

    /**
     * Reads the options, with the values and messages of {@code traindyn runtime}.
     *
     * @param args the arguments
     * @return the settings (the library's defaults where an option is not given)
     * @throws BadUsageException for a value that is not one of the choices or out of range
     */
    static CalculatorSettings of(Arguments args) {
        String model = args.optional("--mass-model");
        if (model != null && !model.equals("point") && !model.equals("strip")) {
            throw new BadUsageException("--mass-model must be point or strip, was '" + Arguments.abbreviated(model) + "'");
        }
        String step = args.optional("--step");
        double h = Double.NaN;
        if (step != null) {
            try {
                h = Double.parseDouble(step);
            } catch (NumberFormatException e) {
                throw new BadUsageException("--step must be a number of seconds, was '" + Arguments.abbreviated(step)
                        + "'");
            }
            if (!PhysicalRange.STEP_S.contains(h)) {
                throw new BadUsageException("--step " + PhysicalRange.STEP_S.refusal(h, 1.0, "s"));
            }
        }
        String integrator = args.optional("--integrator");
        if (integrator != null && IntegratorNames.named(integrator) == null) {
            throw new BadUsageException(IntegratorNames.refusal(integrator));
        }
        return new CalculatorSettings(model, h, integrator);
    }

    /** @return a calculator with these settings, keeping no trajectory (only the figures are written) */
    RunningTimeCalculator calculator() {
        RunningTimeCalculator calc = RunningTimeCalculator.withDefaults().withTrajectory(false);
        if (massModel != null) {
            calc = calc.withMassModel(massModel.equals("strip") ? MassModel.HOMOGENEOUS_STRIP : MassModel.POINT_MASS);
        }
        if (!Double.isNaN(stepS)) {
            calc = calc.withStepS(stepS);
        }
        if (integrator != null) {
            calc = calc.withIntegrator(IntegratorNames.named(integrator));
        }
        return calc;
    }
}
