package org.traindyn.physics.integration;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.DoubleUnaryOperator;
import java.util.function.Supplier;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.testing.TestTrains;

/**
 * Each integrator against closed-form solutions of the equation of motion {@code m·ρ·dv/dt = F − R(v)},
 * for steps of 4, 2, 1 and 0.5 s: the error at a fixed horizon, and the order of convergence fitted
 * to it (slope of log error against log step). The table of errors and orders is printed at the end.
 */
class ClosedFormConvergenceTest {

    /** The steps the error is measured at, s; halving each time so that the slope is well defined. */
    private static final double[] STEPS_S = {4.0, 2.0, 1.0, 0.5};
    /** The time at which the error is measured, s; a multiple of every step. */
    private static final double HORIZON_S = 60.0;
    private static final double M_EQ = TestTrains.EQUIVALENT_MASS_KG;
    private static final double EFFORT_N = 300_000.0;

    /** Rows of the error table, sorted by case then method so that the printout reads like a table. */
    private static final Map<String, List<String>> ERRORS = new TreeMap<>();
    /** Rows of the order table, keyed as {@link #ERRORS}. */
    private static final Map<String, String> ORDERS = new TreeMap<>();

    /** The integrators under test. */
    enum Method {
        EULER(PaperEulerIntegrator::new, 0.8, 1.3),
        RK4(RungeKutta4Integrator::new, 3.5, 4.6),
        // Adaptive: its error is set by its tolerances, not by the outer step, so no order is fitted.
        DORMAND_PRINCE(DormandPrinceIntegrator::new, Double.NaN, Double.NaN),
        // Exact where the forces have a closed form (all four cases here): no order, only rounding.
        CLOSED_FORM(ClosedFormIntegrator::new, Double.NaN, Double.NaN);

        final Supplier<MotionIntegrator> factory;
        final double minOrder;
        final double maxOrder;

        Method(Supplier<MotionIntegrator> factory, double minOrder, double maxOrder) {
            this.factory = factory;
            this.minOrder = minOrder;
            this.maxOrder = maxOrder;
        }

        boolean fixedStep() {
            return !Double.isNaN(minOrder);
        }
    }

    @ParameterizedTest
    @EnumSource(Method.class)
    void constantNetForceIsIntegratedExactly(Method method) {
        double effort = 200_000.0;
        double resistance = 20_000.0;
        MotionEquation eq = TestTrains.onLevelTrack(
                TestTrains.constantEffort(effort, new DavisResistance(resistance, 0.0, 0.0), 0.5));
        // Closed form under a constant force: a = (F − A)/(m·ρ), v = a·t, s = a·t²/2 and work W = F·s.
        double a = (effort - resistance) / M_EQ;
        DoubleUnaryOperator s = t -> a * t * t / 2.0;
        DoubleUnaryOperator v = t -> a * t;
        double[][] err = measure("1 constant net force", method, eq, s, v);
        for (int k = 0; k < STEPS_S.length; k++) {
            // v is linear and s quadratic in t: Euler's v and trapezoidal s are exact, and so are RK4 and
            // Dormand–Prince; what is left is rounding, far below 1e-12 of the values.
            assertTrue(err[0][k] <= 1e-12 * s.applyAsDouble(HORIZON_S), () -> method + ": s errors " + Arrays.toString(err[0]));
            assertTrue(err[1][k] <= 1e-12 * v.applyAsDouble(HORIZON_S), () -> method + ": v errors " + Arrays.toString(err[1]));
        }
        double[] y = run(method.factory.get(), eq, 1.0);
        assertEquals(effort * y[MotionIntegrator.POSITION], y[MotionIntegrator.WORK],
                1e-12 * effort * s.applyAsDouble(HORIZON_S), "traction work F·s");
    }

    @ParameterizedTest
    @EnumSource(Method.class)
    void tractionMinusLinearResistanceConvergesAtTheMethodsOrder(Method method) {
        double b = 10_000.0;
        MotionEquation eq = TestTrains.onLevelTrack(
                TestTrains.constantEffort(EFFORT_N, new DavisResistance(0.0, b, 0.0), 0.5));
        // Closed form of m·ρ·dv/dt = F − B·v from rest: v = (F/B)(1 − e^{−t/τ}), τ = m·ρ/B,
        // s = (F/B)(t − τ(1 − e^{−t/τ})).
        double tau = M_EQ / b;
        DoubleUnaryOperator v = t -> -EFFORT_N / b * Math.expm1(-t / tau);
        DoubleUnaryOperator s = t -> EFFORT_N / b * (t + tau * Math.expm1(-t / tau));
        checkOrder(method, measure("2 linear resistance", method, eq, s, v));
    }

    @ParameterizedTest
    @EnumSource(Method.class)
    void tractionMinusQuadraticResistanceConvergesAtTheMethodsOrder(Method method) {
        double c = 300.0;
        MotionEquation eq = TestTrains.onLevelTrack(
                TestTrains.constantEffort(EFFORT_N, new DavisResistance(0.0, 0.0, c), 0.5));
        // Closed form of m·ρ·dv/dt = F − C·v² from rest: v = v∞·tanh(k·t), s = (m·ρ/C)·ln cosh(k·t),
        // with v∞ = √(F/C) and k = √(F·C)/(m·ρ).
        double vInf = Math.sqrt(EFFORT_N / c);
        double k = Math.sqrt(EFFORT_N * c) / M_EQ;
        DoubleUnaryOperator v = t -> vInf * Math.tanh(k * t);
        DoubleUnaryOperator s = t -> M_EQ / c * Math.log(Math.cosh(k * t));
        checkOrder(method, measure("3 quadratic resistance", method, eq, s, v));
    }

    @ParameterizedTest
    @EnumSource(Method.class)
    void brakingStopsAtTheClosedFormDistanceAndTime(Method method) {
        double b = 0.5;
        double v0 = 100.0 / 3.6;
        // Constant deceleration ignores the resistances: give the train some to show that it does.
        MotionEquation eq = TestTrains.onLevelTrack(
                TestTrains.constantEffort(EFFORT_N, new DavisResistance(5_000.0, 100.0, 5.0), b));
        // Closed form under constant deceleration b: braking distance v0²/(2b), stopping time v0/b.
        double distance = v0 * v0 / (2.0 * b);
        double time = v0 / b;
        double[][] err = new double[2][STEPS_S.length];
        for (int k = 0; k < STEPS_S.length; k++) {
            MotionPropagator propagator = new MotionPropagator(method.factory.get());
            double[] y = {0.0, v0, 0.0};
            double t = 0.0;
            for (int i = 0; i < 1000 && propagator.lastEvent() != MotionEvent.HALT; i++) {
                t += propagator.advance(eq, DrivingMode.BRAKING, y, STEPS_S[k]);
            }
            assertEquals(MotionEvent.HALT, propagator.lastEvent(), "the train halts");
            assertEquals(0.0, y[MotionIntegrator.SPEED], 0.0, "halted means exactly 0 m/s");
            err[0][k] = Math.abs(y[MotionIntegrator.POSITION] - distance);
            err[1][k] = Math.abs(t - time);
            // The speed is linear in t, so every method is exact up to the root finder's 1e-10 s;
            // at the halt the speed is 0, so a time error barely moves the position.
            assertTrue(err[0][k] < 1e-9, method + " h=" + STEPS_S[k] + ": stop position error " + err[0][k] + " m");
            assertTrue(err[1][k] < 1e-8, method + " h=" + STEPS_S[k] + ": stop time error " + err[1][k] + " s");
        }
        record("4 braking to halt", method, err, false);
    }

    private static void checkOrder(Method method, double[][] err) {
        if (method.fixedStep()) {
            for (int q = 0; q < 2; q++) {
                double order = fittedOrder(err[q]);
                String what = q == 0 ? "position" : "speed";
                assertTrue(order >= method.minOrder && order <= method.maxOrder,
                        method + ": fitted order on " + what + " " + order + " outside [" + method.minOrder + ", "
                                + method.maxOrder + "]; errors " + Arrays.toString(err[q]));
            }
        } else if (method == Method.CLOSED_FORM) {
            for (int k = 0; k < STEPS_S.length; k++) {
                // The closed forms of the laws (physics.motion) are good to a few ulps; 60 s of steps of the
                // chained pieces keep the error at rounding of values of order 1e3 m and 10 m/s.
                assertTrue(err[0][k] < 1e-10, method + ": s error " + err[0][k] + " m");
                assertTrue(err[1][k] < 1e-12, method + ": v error " + err[1][k] + " m/s");
            }
        } else {
            for (int k = 0; k < STEPS_S.length; k++) {
                // Tolerances 1e-9 abs / 1e-10 rel per internal step: the global error stays near that.
                assertTrue(err[0][k] < 1e-6, method + ": s error " + err[0][k] + " m");
                assertTrue(err[1][k] < 1e-7, method + ": v error " + err[1][k] + " m/s");
            }
        }
    }

    /** Errors {position (m), speed (m/s)} at the horizon for each step, recorded for the report. */
    private static double[][] measure(String problem, Method method, MotionEquation eq, DoubleUnaryOperator s,
            DoubleUnaryOperator v) {
        double[][] err = new double[2][STEPS_S.length];
        for (int k = 0; k < STEPS_S.length; k++) {
            double[] y = run(method.factory.get(), eq, STEPS_S[k]);
            err[0][k] = Math.abs(y[MotionIntegrator.POSITION] - s.applyAsDouble(HORIZON_S));
            err[1][k] = Math.abs(y[MotionIntegrator.SPEED] - v.applyAsDouble(HORIZON_S));
        }
        record(problem, method, err, method.fixedStep() && !problem.startsWith("1"));
        return err;
    }

    /** Full traction from rest up to the horizon with a fixed step, straight through the integrator. */
    private static double[] run(MotionIntegrator integrator, MotionEquation eq, double stepS) {
        double[] y = {0.0, 0.0, 0.0};
        long n = Math.round(HORIZON_S / stepS);
        for (long i = 0; i < n; i++) {
            integrator.step(eq, DrivingMode.ACCELERATING, y, stepS);
        }
        return y;
    }

    /** Least-squares slope of ln(error) against ln(step). */
    static double fittedOrder(double[] err) {
        int n = STEPS_S.length;
        double mx = 0.0;
        double my = 0.0;
        for (int k = 0; k < n; k++) {
            mx += Math.log(STEPS_S[k]) / n;
            my += Math.log(err[k]) / n;
        }
        double sxy = 0.0;
        double sxx = 0.0;
        for (int k = 0; k < n; k++) {
            double dx = Math.log(STEPS_S[k]) - mx;
            sxy += dx * (Math.log(err[k]) - my);
            sxx += dx * dx;
        }
        return sxy / sxx;
    }

    private static synchronized void record(String problem, Method method, double[][] err, boolean fitOrder) {
        String key = problem + "/" + method.ordinal();
        List<String> rows = new ArrayList<>();
        for (int k = 0; k < STEPS_S.length; k++) {
            rows.add(String.format(Locale.ROOT, "| %-22s | %-14s | %4.1f | %10.3e | %10.3e |", problem.substring(2),
                    method, STEPS_S[k], err[0][k], err[1][k]));
        }
        ERRORS.put(key, rows);
        if (fitOrder) {
            ORDERS.put(key, String.format(Locale.ROOT, "| %-22s | %-14s | %5.2f | %5.2f |", problem.substring(2),
                    method, fittedOrder(err[0]), fittedOrder(err[1])));
        }
    }

    @AfterAll
    static void printReport() {
        StringBuilder out = new StringBuilder();
        out.append(String.format(Locale.ROOT,
                "%nErrors against closed forms at t = %.0f s (braking: at the halt, second column is the stop time)%n",
                HORIZON_S));
        out.append(String.format(Locale.ROOT, "| %-22s | %-14s | %4s | %10s | %10s |%n", "case", "integrator", "h s",
                "err s (m)", "err v (m/s)"));
        out.append("|---|---|---|---|---|\n");
        ERRORS.values().forEach(rows -> rows.forEach(row -> out.append(row).append('\n')));
        out.append(String.format(Locale.ROOT, "%nFitted order of convergence (log-log slope over h = 4, 2, 1, 0.5 s)%n"));
        out.append(String.format(Locale.ROOT, "| %-22s | %-14s | %5s | %5s |%n", "case", "integrator", "on s", "on v"));
        out.append("|---|---|---|---|\n");
        ORDERS.values().forEach(row -> out.append(row).append('\n'));
        System.out.print(out);
    }
}
