package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.REFERENCE_TIME_SHARE;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_KMH;
import static org.traindyn.testing.Tolerances.TIME_ROUNDING_S;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.Trajectory;
import org.traindyn.units.Speed;

/**
 * The train catalogue: its names, a file winning over a name, and its SUMO types against SUMO's own tables
 * (time to 100 km/h on level track, our running-time calculator against an exact integration of the
 * tables done here), its railtoolkit train against the reference file.
 */
class TrainCatalogueTest {

    private static final double KMH_100 = 100.0 / PhysicalConstants.KMH_PER_MPS;

    @TempDir
    Path tmp;

    @Test
    void theCatalogueHoldsSumosEightTypesRailtoolkitsAndOsrdsStock() {
        List<String> names = new ArrayList<>();
        for (TrainCatalogue.Entry e : TrainCatalogue.entries()) {
            names.add(e.name());
            assertTrue(!e.source().isEmpty() && !e.licence().isEmpty(), e.name());
        }
        assertEquals(List.of("ICE1", "ICE3", "RB425", "RB628", "REDosto7", "NGT400", "NGT400_16", "Freight",
                "railtoolkit-freight", "railtoolkit-local", "railtoolkit-longdistance", "DB_V90",
                "Bombardier_Traxx_2_P160", "siemens_desiro_classic", "fast_rolling_stock", "fast_rolling_stock_high_gamma",
                "slow_rolling_stock", "short_fast_rolling_stock", "short_slow_rolling_stock", "electric_rolling_stock",
                "dual-mode_rolling_stock_test_e2e", "standard_train"), names);
        // SUMO's ICE1 (MSCFModel_Rail.h): 876 t, 358 m, 250 km/h, mass factor 1.1, 0.5 m/s^2
        TrainCharacteristics ice1 = TrainCatalogue.find("ICE1").orElseThrow();
        assertEquals(876_000.0, ice1.massKg());
        assertEquals(358.0, ice1.lengthM());
        assertEquals(250.0, ice1.maxSpeed().toKmh(), SPEED_ROUNDING_KMH);
        assertEquals(1.1, ice1.rotatingMassFactor());
        assertEquals("ICE1", TrainCatalogue.find("ice1").orElseThrow().name(), "a name differing in case alone");
    }

    @Test
    void aFileThatExistsWinsOverANameAndAnUnknownNameSaysWhichExist() throws IOException {
        Path cwdFile = Path.of("ICE1");
        assertTrue(!Files.exists(cwdFile), "no file ICE1 where the tests run");
        assertEquals("ICE1", TrainCatalogue.resolve("ICE1").name());
        Path file = Files.copy(Path.of("examples/data/train.json"), tmp.resolve("ICE1"));
        assertEquals(DataFiles.readTrain(file).name(), TrainCatalogue.resolve(file.toString()).name());
        DataFormatException e = assertThrows(DataFormatException.class, () -> TrainCatalogue.resolve("ICE2"));
        assertTrue(e.getMessage().startsWith("ICE2: cannot read the file: it does not exist, and no train of the catalogue"
                + " has this name; the catalogue has ICE1, ICE3, RB425"), e.getMessage());
        e = assertThrows(DataFormatException.class, () -> TrainCatalogue.resolve("trains/ICE1.json"));
        assertEquals("cannot read the file: it does not exist", e.reason(), "a path is a file, not a name");
    }

    @Test
    void railtoolkitsLocalTrainRunsAsItsReferenceFileDoes() {
        // DESIGN.md 8: local.yaml on const.yaml, solved exactly: 393.874 s; the catalogue restates the file
        Route route = DataFiles.readRoute(Reference.file("railtoolkit/paths/const.yaml"));
        RunningTimeCalculator calc = RunningTimeCalculator.withDefaults();
        double fromFile = calc.calculate(DataFiles.readTrain(Reference.file("railtoolkit/trains/local.yaml")), route)
                .runningTimeS();
        double fromCatalogue = calc.calculate(TrainCatalogue.find("railtoolkit-local").orElseThrow(), route).runningTimeS();
        assertEquals(fromFile, fromCatalogue, TIME_ROUNDING_S);
        assertEquals(393.874, fromCatalogue, 393.874 * REFERENCE_TIME_SHARE);
    }

    /**
     * SUMO's eight types, time from rest to 100 km/h on level track: our running-time calculator with the
     * catalogue's train against the exact integral of SUMO's tables read here from {@code traintypes.txt}
     * (independent of the catalogue and the calculator); SUMO's own 1 s Euler steps for comparison.
     */
    @Test
    void sumoTypesReach100KmhAsTheirTablesSay() throws IOException {
        Map<String, Map<String, String>> types = SumoTrainTypes.read(Reference.file("sumo/traintypes.txt"));
        StringBuilder report = new StringBuilder("time to 100 km/h, level track (ours | exact | SUMO 1 s steps):\n");
        for (String type : List.of("ICE1", "ICE3", "RB425", "RB628", "REDosto7", "NGT400", "NGT400_16", "Freight")) {
            Map<String, String> p = types.get(type);
            double[][] table = SumoTrainTypes.table(p);
            double rotKg = Double.parseDouble(p.get("weight_t")) * 1000.0 * Double.parseDouble(p.get("mf"));
            double exact = exactTimeTo(KMH_100, table, rotKg);
            double sumo = sumoSteps(KMH_100, table, rotKg);
            double ours = ourTimeTo100(TrainCatalogue.find(type).orElseThrow());
            report.append(String.format(Locale.ROOT, "  %-10s %9.3f s | %9.3f s | %4.0f s   (ours - exact %.1e s)%n", type,
                    ours, exact, sumo, ours - exact));
            assertEquals(exact, ours, 1e-7 * exact, type);
            // SUMO's speed, known at whole seconds, passes 100 km/h in the second of the exact time or the one after
            assertTrue(sumo <= Math.ceil(exact) + 1 && sumo >= Math.floor(exact), type + ": " + sumo + " vs " + exact);
        }
        System.out.print(report);
    }

    /** The exact t(v): the net force is linear in v between table points, so each piece is m·ln(F2/F1)/q. */
    static double exactTimeTo(double target, double[][] table, double rotKg) {
        double t = 0.0;
        for (int i = 0; i + 1 < table[0].length; i++) {
            double v1 = table[0][i] / PhysicalConstants.KMH_PER_MPS;
            double v2 = table[0][i + 1] / PhysicalConstants.KMH_PER_MPS;
            if (v1 >= target) {
                break;
            }
            double f1 = 1000.0 * (table[1][i] - table[2][i]);
            double f2 = 1000.0 * (table[1][i + 1] - table[2][i + 1]);
            double q = (f2 - f1) / (v2 - v1);
            double end = Math.min(v2, target);
            double fEnd = f1 + q * (end - v1);
            t += q == 0.0 ? rotKg * (end - v1) / f1 : rotKg * Math.log(fEnd / f1) / q;
        }
        return t;
    }

    /** SUMO 1.15's own update at its default 1 s step: v += (T(v) − R(v)) / rotWeight · 1 s, until 100 km/h. */
    private static double sumoSteps(double target, double[][] table, double rotKg) {
        double v = 0.0;
        int steps = 0;
        while (v < target) {
            double kmh = v * PhysicalConstants.KMH_PER_MPS;
            double net = 1000.0 * (lookUp(kmh, table[0], table[1]) - lookUp(kmh, table[0], table[2]));
            v += net / rotKg;
            steps++;
        }
        return steps;
    }

    /** SUMO's getInterpolatedValueFromLookUpMap: linear between points, the last value above the table. */
    private static double lookUp(double kmh, double[] speeds, double[] values) {
        for (int i = 0; i + 1 < speeds.length; i++) {
            if (kmh <= speeds[i + 1]) {
                double w = (kmh - speeds[i]) / (speeds[i + 1] - speeds[i]);
                return (1 - w) * values[i] + w * values[i + 1];
            }
        }
        return values[values.length - 1];
    }

    /** Our calculator: 20 km level at 100 km/h; the limit is reached at a sample of its own. */
    private static double ourTimeTo100(TrainCharacteristics train) {
        Route route = Route.builder("level").section(0, 20_000, Speed.ofKmh(100), 0).build();
        RunningTimeResult r = RunningTimeCalculator.withDefaults().withTrajectory(true).calculate(train, route);
        Trajectory tr = r.trajectory();
        for (int i = 0; i < tr.size(); i++) {
            if (tr.speedMps(i) >= KMH_100 * (1 - 1e-12)) {
                return tr.timeS(i);
            }
        }
        throw new AssertionError(train.name() + " never reaches 100 km/h");
    }
}
