package org.traindyn.io;

import java.util.Locale;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.TimedPoint;
import org.traindyn.runtime.Trajectory;

/** Turns a running-time result into CSV, an SVG speed–distance diagram, JSON-ready values and a readable summary. */
public final class RunningTimeOutput {

    private RunningTimeOutput() {
    }

    /**
     * The trajectory as CSV: one row per sample with time, position, speed, acceleration, mode and forces.
     *
     * @param result the calculation's result
     * @return CSV text with a header row
     */
    public static String trajectoryCsv(RunningTimeResult result) {
        Trajectory t = result.trajectory();
        StringBuilder b = new StringBuilder(t.size() * 96);
        b.append("t_s,s_m,v_mps,a_mps2,mode,traction_N,vehicle_resistance_N,track_resistance_N,braking_N\n");
        for (int i = 0; i < t.size(); i++) {
            b.append(String.format(Locale.ROOT, "%.4f,%.4f,%.6f,%.6f,%s,%.1f,%.1f,%.1f,%.1f%n", t.timeS(i),
                    t.positionM(i), t.speedMps(i), t.accelerationMps2(i), t.mode(i), t.tractionN(i),
                    t.vehicleResistanceN(i), t.trackResistanceN(i), t.brakingN(i)));
        }
        return b.toString();
    }

    /**
     * A speed–distance diagram with the route's speed limits drawn in.
     *
     * @param result the calculation's result
     * @param route the route it ran on
     * @param trainName for the title
     * @return SVG text
     */
    public static String speedDistanceSvg(RunningTimeResult result, Route route, String trainName) {
        Trajectory t = result.trajectory();
        double[] s = new double[t.size()];
        double[] v = new double[t.size()];
        for (int i = 0; i < t.size(); i++) {
            s[i] = t.positionM(i) / 1000.0;
            v[i] = t.speedMps(i) * 3.6;
        }
        int n = route.sections().size();
        double[] x = new double[n + 1];
        double[] lim = new double[n];
        for (int i = 0; i < n; i++) {
            Route.Section sec = route.sections().get(i);
            x[i] = sec.startM() / 1000.0;
            lim[i] = sec.speedLimit().toKmh();
        }
        x[n] = route.endM() / 1000.0;
        String title = String.format(Locale.ROOT, "%s on %s: %.1f s", trainName, route.name(), result.runningTimeS());
        return new SvgPlot(title, "position (km)", "speed (km/h)")
                .steps("speed limit", "#d62728", x, lim)
                .line("speed", "#1f77b4", s, v)
                .toSvg();
    }

    /**
     * A readable summary: totals and a table of timed points.
     *
     * @param result the calculation's result
     * @param trainName train name
     * @param routeName route name
     * @return text with line breaks
     */
    public static String summary(RunningTimeResult result, String trainName, String routeName) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "train %s on %s%n", trainName, routeName));
        b.append(String.format(Locale.ROOT, "running time %.3f s (%s), distance %.1f m, max speed %.2f km/h,"
                        + " traction energy %.3f kWh%n", result.runningTimeS(), clock(result.runningTimeS()),
                result.distanceM(), result.maxSpeedMps() * 3.6, result.tractionEnergyKWh()));
        if (!result.points().isEmpty()) {
            b.append(String.format(Locale.ROOT, "%-24s %12s %12s %12s%n", "point", "position m", "time s", "speed km/h"));
            for (TimedPoint p : result.points()) {
                b.append(String.format(Locale.ROOT, "%-24s %12.2f %12.3f %12.2f%n", p.name(), p.positionM(), p.timeS(),
                        p.speedMps() * 3.6));
            }
        }
        return b.toString();
    }

    private static String clock(double seconds) {
        long ms = Math.round(seconds * 1000);
        return String.format(Locale.ROOT, "%d:%02d:%02d.%03d", ms / 3_600_000, ms / 60_000 % 60, ms / 1000 % 60, ms % 1000);
    }
}
