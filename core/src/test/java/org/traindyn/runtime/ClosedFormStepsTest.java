package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Locale;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.traindyn.TrainCharacteristics;
import org.traindyn.io.DataFiles;
import org.traindyn.physics.integration.ClosedFormIntegrator;

/**
 * With closed-form steps ({@link ClosedFormIntegrator}) a running time is the converged one whatever the step: the
 * same to a microsecond at 1 s as at 0.1 s, and the same as the classical Runge–Kutta method converges to at
 * 0.01 s. On the railtoolkit reference trains and paths (../shared/reference, skipped where absent), where
 * TrainRuns.jl's exact value for local.yaml on const.yaml is 393.874 s (DESIGN.md §8).
 */
class ClosedFormStepsTest {

    private static Path reference(String sub) {
        Path p = Paths.get("").toAbsolutePath().getParent().resolve("shared/reference").resolve(sub);
        assumeTrue(Files.exists(p), "reference data absent: " + p);
        return p;
    }

    @ParameterizedTest(name = "{0} on {1}")
    @CsvSource({"local.yaml, const.yaml", "local.yaml, slope.yaml", "freight.yaml, slope.yaml",
        "longdistance.yaml, speed.yaml", "local.yaml, realworld.yaml"})
    void theRunningTimeIsTheConvergedOneWhateverTheStep(String trainFile, String pathFile) {
        TrainCharacteristics train = DataFiles.readTrain(reference("railtoolkit/trains/" + trainFile));
        Route route = DataFiles.readRoute(reference("railtoolkit/paths/" + pathFile));
        RunningTimeCalculator exact = RunningTimeCalculator.withDefaults().withIntegrator(ClosedFormIntegrator::new);
        RunningTimeResult coarse = exact.withStepS(1.0).calculate(train, route);
        RunningTimeResult fine = exact.withStepS(0.1).calculate(train, route);
        RunningTimeResult converged = RunningTimeCalculator.withDefaults().withStepS(0.01).calculate(train, route);
        System.out.printf(Locale.ROOT, "closed form %s on %s: %.6f s (step 1 s), %.6f s (0.1 s); RK4 at 0.01 s"
                + " %.6f s (%.1e s apart); energy %.4f / %.4f kWh%n", trainFile, pathFile, coarse.runningTimeS(),
                fine.runningTimeS(), converged.runningTimeS(), Math.abs(coarse.runningTimeS() - converged.runningTimeS()),
                coarse.tractionEnergyKWh(), converged.tractionEnergyKWh());
        // Events are located to 1e-10 s each; over a few hundred pieces up to 1.2e-9 s (freight on slope).
        assertEquals(fine.runningTimeS(), coarse.runningTimeS(), 5e-9, "step-independent");
        // RK4 at 0.01 s is itself within its step-halving difference of its limit: up to 8e-9 s here.
        assertEquals(converged.runningTimeS(), coarse.runningTimeS(), 2e-8, "the converged running time");
        assertEquals(converged.tractionEnergyJ(), coarse.tractionEnergyJ(), 1e-9 * converged.tractionEnergyJ(),
                "the converged traction energy");
    }
}
