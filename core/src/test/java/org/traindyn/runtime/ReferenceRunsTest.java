package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.REFERENCE_TIME_SHARE;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.io.DataFiles;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.integration.PaperEulerIntegrator;

/** Runs on the reference data in ../shared/reference (skipped where it is absent). */
class ReferenceRunsTest {

    private static Path reference(String sub) {
        Path p = Paths.get("").toAbsolutePath().getParent().resolve("shared/reference").resolve(sub);
        assumeTrue(Files.exists(p), "reference data absent: " + p);
        return p;
    }

    private static List<Path> files(String sub) throws IOException {
        try (Stream<Path> s = Files.list(reference(sub))) {
            return s.filter(Files::isRegularFile).sorted().collect(Collectors.toList());
        }
    }

    @Test
    void localTrainOnConstPathIsWithinPointZeroFivePercentOfTheExactSolution() {
        // DESIGN.md §8: the exact solution of railtoolkit local.yaml on const.yaml is 393.874 s
        // (TrainRuns.jl's default 20 m steps give 391.615 s).
        TrainCharacteristics train = DataFiles.readTrain(reference("railtoolkit/trains/local.yaml"));
        Route route = DataFiles.readRoute(reference("railtoolkit/paths/const.yaml"));
        double t = RunningTimeCalculator.withDefaults().calculate(train, route).runningTimeS();
        assertEquals(393.874, t, 393.874 * REFERENCE_TIME_SHARE);
        // Much tighter in fact: RK4 steps with exact events and one-sided track resistance at breakpoints.
        assertEquals(393.874, t, 0.02);
    }

    @Test
    void thePapersEulerSchemeConvergesToTheSameRunningTime() {
        TrainCharacteristics train = DataFiles.readTrain(reference("railtoolkit/trains/local.yaml"));
        Route route = DataFiles.readRoute(reference("railtoolkit/paths/const.yaml"));
        RunningTimeCalculator euler = RunningTimeCalculator.withDefaults().withIntegrator(PaperEulerIntegrator::new);
        double coarse = Math.abs(euler.withStepS(1.0).calculate(train, route).runningTimeS() - 393.874);
        double fine = Math.abs(euler.withStepS(0.1).calculate(train, route).runningTimeS() - 393.874);
        // First order: ten times smaller steps, about ten times smaller error.
        assertTrue(fine < coarse / 5, coarse + " -> " + fine);
    }

    @Test
    void osrdStandardTrainFileGivesOsrdsRunningTime() {
        TrainCharacteristics train = DataFiles.readTrain(reference("osrd/standard_train.json"));
        Route route = Route.builder("osrd 10 km").section(0, 10_000, org.traindyn.units.Speed.ofMps(44.4), 0)
                .stop("6 km", 6000, 0).build();
        double t = RunningTimeCalculator.withDefaults().calculate(train, route).runningTimeS();
        assertEquals(416.7, t, 416.7 * REFERENCE_TIME_SHARE);
    }

    @Test
    void everyTrainRunsOnEveryPathWithBothMassModels() throws IOException {
        List<Path> trains = files("railtoolkit/trains");
        trains.addAll(files("osrd"));
        StringBuilder table = new StringBuilder(String.format(Locale.ROOT, "%-28s %-15s %12s %12s%n", "train",
                "path", "point s", "strip s"));
        for (Path tf : trains) {
            TrainCharacteristics train = DataFiles.readTrain(tf);
            for (Path pf : files("railtoolkit/paths")) {
                Route route = DataFiles.readRoute(pf);
                RunningTimeResult point;
                RunningTimeResult strip;
                try {
                    point = RunningTimeCalculator.withDefaults().calculate(train, route);
                    strip = RunningTimeCalculator.withDefaults().withMassModel(MassModel.HOMOGENEOUS_STRIP)
                            .calculate(train, route);
                } catch (RunningTimeException e) {
                    assertStallIsReal(train, route, e);
                    table.append(String.format(Locale.ROOT, "%-28s %-15s %25s%n", tf.getFileName(),
                            pf.getFileName(), "stalls at " + Math.round(e.positionM()) + " m"));
                    continue;
                }
                for (RunningTimeResult r : new RunningTimeResult[] {point, strip}) {
                    assertTrue(r.runningTimeS() > 0 && Double.isFinite(r.runningTimeS()));
                    assertTrue(r.maxSpeedMps() <= train.maxSpeedMps() + SPEED_ROUNDING_MPS);
                    Trajectory tr = r.trajectory();
                    assertEquals(route.endM(), tr.positionM(tr.size() - 1), POSITION_ROUNDING_M);
                    assertEquals(0.0, tr.speedMps(tr.size() - 1));
                }
                table.append(String.format(Locale.ROOT, "%-28s %-15s %12.3f %12.3f%n", tf.getFileName(),
                        pf.getFileName(), point.runningTimeS(), strip.runningTimeS()));
            }
        }
        System.out.print(table);
    }

    /**
     * A refusal as a stall is right only where the train cannot start: at the place named, its tractive effort at
     * rest is below its resistance at rest plus the climb's (independent of the calculator: the train's own
     * effort and resistance models and the route's gradient there). OSRD's dual-mode stock on its default thermal
     * mode (126 kN, 900 t) meets 18.1 ‰ on realworld.yaml: 159.8 kN of climb alone.
     */
    private static void assertStallIsReal(TrainCharacteristics train, Route route, RunningTimeException e) {
        assertEquals(RunningTimeException.Reason.STALL, e.reason(), e.getMessage());
        double gradient = route.sections().stream()
                .filter(sec -> sec.startM() <= e.positionM() && e.positionM() < sec.endM())
                .mapToDouble(Route.Section::gradientPermille).findFirst().orElseThrow();
        double climbN = train.massKg() * 9.81 * gradient / 1000.0;
        double effortN = train.tractiveEffort().maxForceN(0.0);
        assertTrue(effortN < train.vehicleResistance().forceN(0.0) + climbN,
                String.format(Locale.ROOT, "%s refused as stalled at %.1f m on %.1f permille, but its %.0f N at rest"
                        + " exceed %.0f N of resistance and climb", train.name(), e.positionM(), gradient, effortN,
                        train.vehicleResistance().forceN(0.0) + climbN));
    }
}
