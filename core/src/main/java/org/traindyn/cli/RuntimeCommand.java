package org.traindyn.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.function.Supplier;
import org.traindyn.TrainCharacteristics;
import org.traindyn.io.AtomicFiles;
import org.traindyn.io.DataFiles;
import org.traindyn.io.DataFormatException;
import org.traindyn.io.RunningTimeOutput;
import org.traindyn.io.TrainCatalogue;
import org.traindyn.network.TrackRoute;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.NetworkPath;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.runtime.RunningTimeException;
import org.traindyn.runtime.RunningTimeResult;
import org.traindyn.runtime.TimedPoint;

/** {@code traindyn runtime}: the fastest running time of a train over a path. */
final class RuntimeCommand {

    /** The options that take no value. */
    static final Set<String> FLAGS = Set.of("--json", "--help", "--recover");
    /** The options that take a value. */
    static final Set<String> OPTIONS = Set.of("--train", "--path", "--out", "--mass-model", "--step", "--integrator",
            "--network", "--from", "--to", "--via", "--speed-profile");

    private RuntimeCommand() {
    }

    static void usage(PrintStream out) {
        out.println("usage: traindyn runtime --train FILE --path FILE [--json] [--out DIR]");
        out.println("       traindyn runtime --train FILE --network FILE --from PLACE --to PLACE [--via PLACE,...]");
        out.println("                        [--speed-profile P] [--recover] [--json] [--out DIR]");
        out.println("                        [--mass-model point|strip] [--step SECONDS] [--integrator exact|rk4|euler|dp]");
        out.println("  --train FILE     train: TrainDyn JSON, railtoolkit YAML (2022.05) or OSRD rolling-stock JSON, or");
        out.println("                   a name of the catalogue (traindyn trains lists them; a file that exists wins)");
        out.println("  --path FILE      path: TrainDyn route JSON or railtoolkit running-path YAML (2022.05)");
        out.println("                   (each a regular file of at most 16 MiB; values in the ranges of docs/formats.md)");
        out.println("  --network FILE   run along a way through a network instead: TrainDyn network JSON, railML 3.2 or");
        out.println("                   2.x; its speed sections, gradients and track features give the route's sections");
        out.println("  --from, --to     where the run starts and ends at rest: a station (its platform stop), a signal");
        out.println("                   (in its direction) or a track, TRACK@OFFSET (m from its start) or a whole TRACK");
        out.println("  --via PLACES     places passed on the way, in order, separated by commas");
        out.println("  --speed-profile P  the alternative speed profile or train category the train runs under");
        out.println("                   (traindyn network lists them; default: the basic limits)");
        out.println("  --recover        read a defective railML export as traindyn network --recover does");
        out.println("  --json           print one JSON object instead of the readable summary");
        out.println("  --out DIR        write DIR/trajectory.csv and DIR/speed-distance.svg (both or neither)");
        out.println("  --mass-model M   point (default) or strip (homogeneous strip over the train's length)");
        out.println("  --step SECONDS   the trajectory's sampling step, and the longest integration step where the");
        out.println("                   motion has no closed form, " + PhysicalRange.STEP_S.describe(1.0, "s")
                + " (default 2; events are located exactly)");
        out.println("  --integrator I   exact (default: the motion in closed form where the forces have one, RK4 where");
        out.println("                   not), rk4, euler (the paper's eqs. 21-22) or dp (Dormand-Prince)");
        out.println("  --help           this text");
    }

    /** Runs the command; returns the exit status. */
    static int run(Arguments args, PrintStream out, PrintStream err) {
        if (args.flag("--help")) {
            usage(out);
            return 0;
        }
        String trainArg = args.required("--train");
        String networkArg = args.optional("--network");
        Path pathFile = networkArg != null ? Arguments.path(networkArg, "--network")
                : Arguments.path(args.required("--path"), "--path");
        if (networkArg != null && args.optional("--path") != null) {
            throw new UsageException("give --path or --network, not both");
        }
        String from = networkArg == null ? null : args.required("--from");
        String to = networkArg == null ? null : args.required("--to");
        String via = args.optional("--via");
        String profile = args.optional("--speed-profile");
        boolean recover = args.flag("--recover");
        if (networkArg == null && (via != null || profile != null || recover || args.optional("--from") != null
                || args.optional("--to") != null)) {
            throw new UsageException("--from, --to, --via, --speed-profile and --recover go with --network");
        }
        boolean json = args.flag("--json");
        String outDir = args.optional("--out");
        if (outDir != null) {
            Path dir = Arguments.path(outDir, "--out");
            if (Files.exists(dir) && !Files.isDirectory(dir)) {
                throw new UsageException("--out " + outDir + " is not a directory");
            }
        }
        // Only --out writes the samples: without it none are kept, so that neither the memory nor the work of
        // storing them grows with the number of steps.
        RunningTimeCalculator calc = calculator(args).withTrajectory(outDir != null);
        args.rejectUnused();

        TrainCharacteristics train = TrainCatalogue.resolve(trainArg);
        Route route;
        double unlimitedM = Double.NaN;
        if (networkArg != null) {
            Infrastructure infra = recover ? DataFiles.recoverInfrastructure(pathFile)
                    : DataFiles.readInfrastructure(pathFile);
            TrackRoute way = new NetworkWay(infra).find(from, via == null ? List.of() : Arrays.asList(via.split(",")), to);
            NetworkPath networkPath;
            try {
                networkPath = NetworkPath.of(infra, way, profile == null ? "" : profile);
            } catch (IllegalArgumentException e) {
                throw new UsageException("--speed-profile: " + e.getMessage());
            }
            route = networkPath.route(from + " to " + to + " (" + infra.name() + ")");
            unlimitedM = networkPath.unlimitedM();
        } else {
            route = DataFiles.readRoute(pathFile);
        }
        RunningTimeResult result;
        try {
            result = calc.calculate(train, route);
        } catch (IllegalArgumentException | RunningTimeException e) {
            throw new DataFormatException(pathFile, "", e.getMessage() + " (train " + trainArg + ")", e);
        }
        if (outDir != null) {
            Path dir = Paths.get(outDir);
            if (Files.exists(dir) && !Files.isDirectory(dir)) {
                throw new UsageException("--out " + outDir + " is not a directory");
            }
            new AtomicFiles()
                    .add(dir.resolve("trajectory.csv"), RunningTimeOutput.trajectoryCsv(result))
                    .add(dir.resolve("speed-distance.svg"), RunningTimeOutput.speedDistanceSvg(result, route, train.name()))
                    .commit();
        }
        if (json) {
            out.println(toJson(result, train, route, unlimitedM));
        } else {
            out.print(RunningTimeOutput.summary(result, train.name(), route.name()));
            if (unlimitedM > 0.0) {
                out.println(String.format(Locale.ROOT, "no speed limit is given on %.1f m of the way: the train's own"
                        + " maximum holds there", unlimitedM));
            }
            if (outDir != null) {
                out.println("wrote " + Paths.get(outDir).resolve("trajectory.csv") + " and "
                        + Paths.get(outDir).resolve("speed-distance.svg"));
            }
        }
        return 0;
    }


    private static RunningTimeCalculator calculator(Arguments args) {
        RunningTimeCalculator calc = RunningTimeCalculator.withDefaults();
        String model = args.optional("--mass-model");
        if (model != null) {
            switch (model) {
                case "point":
                    calc = calc.withMassModel(MassModel.POINT_MASS);
                    break;
                case "strip":
                    calc = calc.withMassModel(MassModel.HOMOGENEOUS_STRIP);
                    break;
                default:
                    throw new UsageException("--mass-model must be point or strip, was '" + Arguments.abbreviated(model)
                            + "'");
            }
        }
        String step = args.optional("--step");
        if (step != null) {
            double h;
            try {
                h = Double.parseDouble(step);
            } catch (NumberFormatException e) {
                throw new UsageException("--step must be a number of seconds, was '" + Arguments.abbreviated(step) + "'");
            }
            if (!PhysicalRange.STEP_S.contains(h)) {
                throw new UsageException("--step " + PhysicalRange.STEP_S.refusal(h, 1.0, "s"));
            }
            calc = calc.withStepS(h);
        }
        String integrator = args.optional("--integrator");
        if (integrator != null) {
            Supplier<MotionIntegrator> factory = IntegratorNames.named(integrator);
            if (factory == null) {
                throw new UsageException(IntegratorNames.refusal(integrator));
            }
            calc = calc.withIntegrator(factory);
        }
        return calc;
    }

    private static String toJson(RunningTimeResult r, TrainCharacteristics train, Route route, double unlimitedM) {
        ObjectMapper mapper = new ObjectMapper().disable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode o = mapper.createObjectNode();
        o.put("train", train.name());
        o.put("path", route.name());
        o.put("runningTime_s", round(r.runningTimeS(), 3));
        o.put("distance_m", round(r.distanceM(), 3));
        o.put("energy_kWh", round(r.tractionEnergyKWh(), 4));
        o.put("maxSpeed_mps", round(r.maxSpeedMps(), 4));
        if (!Double.isNaN(unlimitedM)) {
            o.put("noSpeedLimit_m", round(unlimitedM, 3));
        }
        ArrayNode pts = o.putArray("points");
        for (TimedPoint p : r.points()) {
            ObjectNode n = pts.addObject();
            n.put("name", p.name());
            n.put("kind", p.kind() == TimedPoint.Kind.STOP ? "stop" : "point_of_interest");
            n.put("position_m", round(p.positionM(), 3));
            n.put("time_s", round(p.timeS(), 3));
            n.put("speed_mps", round(p.speedMps(), 4));
            if (p.kind() == TimedPoint.Kind.STOP) {
                n.put("departure_s", round(p.departureS(), 3));
            }
        }
        try {
            return mapper.writeValueAsString(o);
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new UncheckedIOException(String.format(Locale.ROOT, "cannot write JSON: %s", e.getMessage()), e);
        }
    }

    private static double round(double v, int digits) {
        double f = Math.pow(10, digits);
        return Math.round(v * f) / f;
    }
}
