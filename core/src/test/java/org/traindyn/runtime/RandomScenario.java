package org.traindyn.runtime;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;
import java.util.function.Supplier;
import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.CombinedResistance;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.physics.SauthoffPassengerCarResistance;
import org.traindyn.physics.SpecificQuadraticResistance;
import org.traindyn.physics.StrahlFreightWagonResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TunnelType;
import org.traindyn.physics.VehicleResistance;
import org.traindyn.physics.WendeTractionUnitResistance;
import org.traindyn.physics.integration.ClosedFormIntegrator;
import org.traindyn.physics.integration.DormandPrinceIntegrator;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.PaperEulerIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.units.Speed;

/**
 * One seeded random running-time case: a valid train, a valid route and the calculator's settings,
 * drawn across the documented input ranges (README, "Ranges of the inputs"). Most cases look like
 * real trains and lines (so that their runs exercise every driving mode); about one in five draws
 * each quantity anywhere in its range (so that the extremes are run too). Gradients stay within
 * −40…+40 ‰. Every case is a pure function of its seed, so a failure is reproduced from the seed
 * alone, and {@link #describe()} prints it as builder calls for a regression test.
 */
final class RandomScenario {

    /** The seed the case was drawn from. */
    final long seed;
    final TrainCharacteristics train;
    final Route route;
    final MassModel massModel;
    final double stepS;
    /** "rk4", "euler" or "dp" as drawn ("exact", the closed form, where asked for: {@link #withIntegrator}). */
    final String integrator;
    private final StringBuilder code;

    private RandomScenario(long seed, TrainCharacteristics train, Route route, MassModel massModel, double stepS,
                           String integrator, StringBuilder code) {
        this.seed = seed;
        this.train = train;
        this.route = route;
        this.massModel = massModel;
        this.stepS = stepS;
        this.integrator = integrator;
        this.code = code;
    }

    /** @return the calculator with this case's settings, keeping the trajectory */
    RunningTimeCalculator calculator() {
        return RunningTimeCalculator.withDefaults().withMassModel(massModel).withStepS(stepS)
                .withIntegrator(integratorFactory(integrator));
    }

    /**
     * The same case with another integrator.
     *
     * @param name "exact", "rk4", "euler" or "dp"
     * @return the case
     */
    RandomScenario withIntegrator(String name) {
        return new RandomScenario(seed, train, route, massModel, stepS, name, code);
    }

    static Supplier<MotionIntegrator> integratorFactory(String name) {
        switch (name) {
            case "euler":
                return PaperEulerIntegrator::new;
            case "dp":
                return DormandPrinceIntegrator::new;
            case "exact":
                return ClosedFormIntegrator::new;
            default:
                return RungeKutta4Integrator::new;
        }
    }

    /** @return the case as Java builder calls, for turning a failure into a regression test */
    String describe() {
        return "// seed " + seed + ", " + massModel + ", step " + stepS + " s, " + integrator + "\n" + code;
    }

    // ------------------------------------------------------------------ drawing

    /**
     * Draws the case of a seed.
     *
     * @param seed any number
     * @return the case
     */
    static RandomScenario generate(long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        StringBuilder code = new StringBuilder();
        boolean wide = rnd.nextInt(5) == 0;
        TrainCharacteristics train = train(rnd, wide, code);
        Route route = route(rnd, wide, train, code);
        MassModel model = rnd.nextInt(3) == 0 ? MassModel.HOMOGENEOUS_STRIP : MassModel.POINT_MASS;
        double step = pick(rnd, new double[] {2, 2, 2, 2, 1, 0.5, 0.25, 5, 10, 60});
        // The paper's Euler and Dormand–Prince cost more per step: fewer of them.
        int which = rnd.nextInt(10);
        String integrator = which < 7 ? "rk4" : which < 9 ? "euler" : "dp";
        return new RandomScenario(seed, train, route, model, step, integrator, code);
    }

    private static TrainCharacteristics train(SplittableRandom rnd, boolean wide, StringBuilder code) {
        // A kind sets the scale of masses, speeds and power; wide cases draw each figure over its whole range.
        int kind = rnd.nextInt(4); // 0 freight, 1 regional, 2 high speed, 3 a light vehicle
        int vehicles = wide ? 1 + rnd.nextInt(rnd.nextBoolean() ? 3 : 60)
                : kind == 0 ? 1 + rnd.nextInt(40) : kind == 3 ? 1 : 1 + rnd.nextInt(10);
        double massScaleKg = wide ? logUniform(rnd, 100, 1e8 / vehicles)
                : kind == 0 ? 20_000 + rnd.nextDouble() * 70_000 : kind == 3 ? logUniform(rnd, 500, 20_000)
                : 30_000 + rnd.nextDouble() * 40_000;
        double vmaxKmh = wide ? logUniform(rnd, 1, 600)
                : kind == 0 ? 60 + rnd.nextInt(8) * 10 : kind == 2 ? 200 + rnd.nextInt(16) * 10
                : 60 + rnd.nextInt(14) * 10;
        TrainCharacteristics.Builder b = TrainCharacteristics.builder("random train");
        code.append("TrainCharacteristics train = TrainCharacteristics.builder(\"random train\")\n");
        double totalMass = 0.0;
        double totalLength = 0.0;
        double maxLength = wide ? 1e4 : 1500;
        boolean trainResistance = rnd.nextInt(3) == 0;
        List<VehicleResistance> parts = new ArrayList<>();
        for (int i = 0; i < vehicles; i++) {
            boolean traction = i == 0 || rnd.nextInt(12) == 0;
            double mass = clamp(massScaleKg * (0.5 + rnd.nextDouble()), 100, 1e8 / vehicles);
            double load = traction || rnd.nextInt(3) == 0 ? 0.0 : mass * rnd.nextDouble() * 2.5;
            load = Math.min(load, 1e8 / vehicles - mass);
            double rho = wide ? 1.0 + rnd.nextDouble() : traction ? 1.05 + rnd.nextDouble() * 0.2
                    : 1.01 + rnd.nextDouble() * 0.08;
            double length = wide ? logUniform(rnd, 1, Math.max(1, Math.min(1e4, (maxLength - totalLength) / 2)))
                    : kind == 3 ? 3 + rnd.nextDouble() * 10 : 10 + rnd.nextDouble() * 18;
            if (totalLength + length > maxLength) {
                break;
            }
            Double vmax = traction || rnd.nextBoolean() ? clamp(vmaxKmh * (1 + rnd.nextDouble() * 0.3), 1, 600) : null;
            Drawn res = trainResistance ? null : vehicleResistance(rnd, traction, mass + load, mass);
            Vehicle.Builder vb = (traction ? Vehicle.tractionUnit("v" + i) : Vehicle.hauled("v" + i)).massKg(mass)
                    .loadKg(load).rotatingMassFactor(rho).lengthM(length);
            code.append(String.format(Locale.ROOT, "    .vehicle(Vehicle.%s(\"v%d\").massKg(%s).loadKg(%s)"
                    + ".rotatingMassFactor(%s).lengthM(%s)", traction ? "tractionUnit" : "hauled", i, mass, load, rho,
                    length));
            if (vmax != null) {
                vb.maxSpeed(Speed.ofKmh(vmax));
                code.append(String.format(Locale.ROOT, ".maxSpeed(Speed.ofKmh(%s))", vmax));
            }
            if (res != null) {
                vb.resistance(res.resistance);
                parts.add(res.resistance);
                code.append(".resistance(").append(res.code).append(')');
            }
            code.append(".build())\n");
            b.vehicle(vb.build());
            totalMass += mass + load;
            totalLength += length;
        }
        double weightN = totalMass * PhysicalConstants.STANDARD_GRAVITY;
        if (trainResistance || parts.isEmpty()) {
            Drawn r = trainResistance(rnd, wide, totalMass);
            b.resistance(r.resistance);
            code.append("    .resistance(").append(r.code).append(")\n");
        }
        // Tractive effort: constant up to an adhesion limit, then constant power, as real traction is;
        // sometimes a table of any shape. No force above the train's weight (the range's rule).
        double startN = Math.min(weightN, Math.min(1e7, weightN * (wide ? logUniform(rnd, 0.002, 1.0)
                : 0.03 + rnd.nextDouble() * (kind == 0 ? 0.12 : 0.2))));
        double vmaxMps = vmaxKmh / 3.6;
        double powerW = startN * vmaxMps * (wide ? logUniform(rnd, 0.05, 2) : 0.15 + rnd.nextDouble() * 0.5);
        int points = rnd.nextInt(8) == 0 ? 1 : 2 + rnd.nextInt(rnd.nextInt(10) == 0 ? 200 : 12);
        double topKmh = Math.min(600, vmaxKmh * (0.6 + rnd.nextDouble() * 0.9));
        double[] speedsKmh = new double[points];
        double[] forcesN = new double[points];
        boolean arbitrary = rnd.nextInt(8) == 0;
        for (int i = 0; i < points; i++) {
            speedsKmh[i] = points == 1 ? 0.0 : topKmh * i / (points - 1);
            if (i > 0 && rnd.nextInt(4) == 0) {
                // Uneven spacing, still strictly increasing.
                speedsKmh[i] = speedsKmh[i - 1] + (topKmh * i / (points - 1) - speedsKmh[i - 1]) * (0.3 + 0.7 * rnd.nextDouble());
            }
            double v = speedsKmh[i] / 3.6;
            forcesN[i] = arbitrary ? startN * rnd.nextDouble() : Math.min(startN, v > 0 ? powerW / v : startN);
        }
        if (arbitrary) {
            forcesN[0] = Math.max(forcesN[0], startN * 0.2);
        }
        b.tractiveEffort(TabulatedTractiveEffort.ofKmhNewtons(speedsKmh, forcesN));
        code.append("    .tractiveEffort(TabulatedTractiveEffort.ofKmhNewtons(").append(array(speedsKmh)).append(", ")
                .append(array(forcesN)).append("))\n");
        // Braking: timetable decelerations, sometimes anywhere in range; or a force giving such a deceleration.
        double decel = wide ? logUniform(rnd, 0.01, 5) : 0.15 + rnd.nextDouble() * 0.9;
        if (rnd.nextInt(3) == 0) {
            // m·ρ is only known once built: build once to learn it.
            TrainCharacteristics probe = b.brakingDecelerationMps2(1.0).build();
            double force = clamp(decel * probe.equivalentMassKg(), 1.0, 5e8);
            force = Math.min(force, 5.0 * probe.equivalentMassKg() * 0.999);
            force = Math.max(force, 0.01 * probe.equivalentMassKg() * 1.001);
            b.braking(BrakingModel.constantForce(force));
            code.append(String.format(Locale.ROOT, "    .braking(BrakingModel.constantForce(%s))\n", force));
        } else {
            b.brakingDecelerationMps2(decel);
            code.append(String.format(Locale.ROOT, "    .brakingDecelerationMps2(%s)\n", decel));
        }
        if (rnd.nextInt(6) == 0) {
            double trainMax = clamp(vmaxKmh * (0.5 + rnd.nextDouble()), 1, 600);
            b.maxSpeed(Speed.ofKmh(trainMax));
            code.append(String.format(Locale.ROOT, "    .maxSpeed(Speed.ofKmh(%s))\n", trainMax));
        }
        code.append("    .build();\n");
        return b.build();
    }

    /** A resistance drawn, with its Java text for {@link #describe()}. */
    private static final class Drawn {
        final VehicleResistance resistance;
        final String code;

        Drawn(VehicleResistance resistance, String code) {
            this.resistance = resistance;
            this.code = code;
        }
    }

    private static Drawn vehicleResistance(SplittableRandom rnd, boolean traction, double loadedKg, double emptyKg) {
        int type = rnd.nextInt(4);
        if (traction && type < 2) {
            double driven = emptyKg * (0.5 + 0.5 * rnd.nextDouble());
            double carrying = emptyKg - driven;
            double fd = 1 + rnd.nextDouble() * 4;
            double fc = rnd.nextDouble() * 3;
            double air = 0.2 + rnd.nextDouble() * 10;
            return new Drawn(new WendeTractionUnitResistance(driven, carrying, fd, fc, air), String.format(Locale.ROOT, "new WendeTractionUnitResistance(%s, %s, %s, %s, %s)",
                    driven, carrying, fd, fc, air));
        }
        if (type == 0) {
            double f0 = 0.5 + rnd.nextDouble() * 3;
            double f2 = 0.2 + rnd.nextDouble() * 8;
            return new Drawn(new StrahlFreightWagonResistance(loadedKg, f0, f2), String.format(Locale.ROOT, "new StrahlFreightWagonResistance(%s, %s, %s)", loadedKg, f0,
                    f2));
        }
        if (type == 1) {
            double f0 = 0.5 + rnd.nextDouble() * 2;
            double f1 = rnd.nextDouble() * 2;
            double f2 = 0.2 + rnd.nextDouble() * 6;
            return new Drawn(new SauthoffPassengerCarResistance(loadedKg, f0, f1, f2), String.format(Locale.ROOT, "new SauthoffPassengerCarResistance(%s, %s, %s, %s)",
                    loadedKg, f0, f1, f2));
        }
        double a = 0.5 + rnd.nextDouble() * 3;
        double bb = (rnd.nextDouble() - 0.3) * 0.02;
        double c = 0.0002 + rnd.nextDouble() * 0.0015;
        return new Drawn(new SpecificQuadraticResistance(loadedKg, a, bb, c), String.format(Locale.ROOT, "new SpecificQuadraticResistance(%s, %s, %s, %s)", loadedKg, a,
                bb, c));
    }

    private static Drawn trainResistance(SplittableRandom rnd, boolean wide, double massKg) {
        double weightKn = massKg * PhysicalConstants.STANDARD_GRAVITY / 1000.0;
        if (rnd.nextBoolean()) {
            // Davis A, B, C in N as OSRD gives them, scaled from specific values of real trains.
            double a = Math.min(2e7, weightKn * (wide ? rnd.nextDouble() * 20 : 0.5 + rnd.nextDouble() * 3));
            double c = Math.min(1e4, wide ? logUniform(rnd, 0.01, 1e4) : weightKn * (0.00002 + rnd.nextDouble() * 0.0002) * 12.96 + rnd.nextDouble() * 10);
            // B: sometimes negative, as fits give, but never so much that the resistance turns negative.
            double bLimit = Math.min(4e5, 2 * Math.sqrt(a * c));
            double b = rnd.nextInt(4) == 0 ? -rnd.nextDouble() * bLimit * 0.9
                    : Math.min(4e5, weightKn * rnd.nextDouble() * 0.05);
            return new Drawn(new DavisResistance(a, b, c), String.format(Locale.ROOT, "new DavisResistance(%s, %s, %s)", a, b, c));
        }
        if (rnd.nextInt(3) == 0) {
            double a = 1 + rnd.nextDouble();
            double davisA = rnd.nextDouble() * 1000;
            double davisC = rnd.nextDouble() * 5;
            return new Drawn(new CombinedResistance(new SpecificQuadraticResistance(massKg, a, 0.0, 0.0003),
                    new DavisResistance(davisA, 0, davisC)), String.format(Locale.ROOT, "new CombinedResistance("
                    + "new SpecificQuadraticResistance(%s, %s, 0.0, 0.0003), new DavisResistance(%s, 0, %s))", massKg, a,
                    davisA, davisC));
        }
        double a = wide ? rnd.nextDouble() * 20 : 0.5 + rnd.nextDouble() * 3;
        double c = wide ? rnd.nextDouble() * 0.01 : 0.0002 + rnd.nextDouble() * 0.0015;
        double b = (rnd.nextDouble() - 0.2) * 0.01;
        // Keep a + b·v + c·v² positive for every v (v in km/h): b² < 4ac or b ≥ 0.
        if (b < 0 && b * b >= 4 * a * c) {
            b = -0.9 * Math.sqrt(4 * a * c);
        }
        return new Drawn(new SpecificQuadraticResistance(massKg, a, b, c), String.format(Locale.ROOT, "new SpecificQuadraticResistance(%s, %s, %s, %s)", massKg, a, b,
                c));
    }

    private static Route route(SplittableRandom rnd, boolean wide, TrainCharacteristics train, StringBuilder code) {
        double start = rnd.nextInt(4) == 0 ? (rnd.nextDouble() - 0.5) * (rnd.nextInt(5) == 0 ? 1.9e7 : 2e5) : 0.0;
        start = Math.round(start * 1000) / 1000.0;
        double minLength = train.lengthM() * 1.05 + 1;
        double length = Math.max(minLength, rnd.nextInt(6) == 0 ? logUniform(rnd, minLength, minLength * 3)
                : logUniform(rnd, 500, wide ? 200_000 : 60_000));
        int sections = rnd.nextInt(5) == 0 ? 1 : 1 + rnd.nextInt(rnd.nextInt(4) == 0 ? 120 : 25);
        Route.Builder b = Route.builder("random route");
        code.append("Route route = Route.builder(\"random route\")\n");
        double[] cuts = new double[sections + 1];
        cuts[0] = start;
        cuts[sections] = start + length;
        for (int i = 1; i < sections; i++) {
            cuts[i] = start + rnd.nextDouble() * length;
        }
        java.util.Arrays.sort(cuts, 1, sections);
        // Some very short sections: 1 cm to a few metres, as surveys with many changes give.
        for (int i = 1; i < sections; i++) {
            if (rnd.nextInt(8) == 0) {
                cuts[i] = cuts[i - 1] + logUniform(rnd, 0.01, 20);
            }
            cuts[i] = Math.round(cuts[i] * 1000) / 1000.0;
            if (cuts[i] < cuts[i - 1] + 0.01) {
                cuts[i] = cuts[i - 1] + 0.01;
            }
        }
        if (cuts[sections] < cuts[sections - 1] + 0.01) {
            cuts[sections] = cuts[sections - 1] + 0.01;
        }
        double vmax = train.maxSpeedMps() * 3.6;
        for (int i = 0; i < sections; i++) {
            double limit = rnd.nextInt(5) == 0 ? logUniform(rnd, 1, 600)
                    : clamp(Math.round(vmax * (0.3 + rnd.nextDouble()) / 10) * 10, 1, 600);
            double gradient = rnd.nextInt(3) == 0 ? 0.0 : rnd.nextInt(4) == 0 ? (rnd.nextDouble() * 80 - 40)
                    : Math.round((rnd.nextDouble() * 30 - 15) * 10) / 10.0;
            double radius = 0.0;
            int r = rnd.nextInt(8);
            if (r == 0) {
                radius = 30.5 + rnd.nextDouble() * 269; // Röckl's tight branch, 500/(R − 30)
            } else if (r == 1) {
                radius = 300 + logUniform(rnd, 1, 1e6 - 300); // the wide branch, 650/(R − 55)
            }
            TunnelType tunnel = rnd.nextInt(10) == 0 ? TunnelType.SINGLE_TRACK
                    : rnd.nextInt(10) == 0 ? TunnelType.DOUBLE_TRACK : TunnelType.NONE;
            b.section(Route.Section.of(cuts[i], cuts[i + 1], Speed.ofKmh(limit), gradient, radius, tunnel));
            code.append(String.format(Locale.ROOT,
                    "    .section(Route.Section.of(%s, %s, Speed.ofKmh(%s), %s, %s, TunnelType.%s))\n", cuts[i],
                    cuts[i + 1], limit, gradient, radius, tunnel));
        }
        double end = cuts[sections];
        int stops = rnd.nextInt(3) == 0 ? 0 : rnd.nextInt(rnd.nextInt(5) == 0 ? 30 : 5);
        java.util.Set<Double> taken = new java.util.HashSet<>();
        double previous = Double.NaN;
        for (int i = 0; i < stops; i++) {
            double x;
            int where = rnd.nextInt(6);
            if (where == 0 && sections > 1) {
                x = cuts[1 + rnd.nextInt(sections - 1)]; // at a change of section
            } else if (where == 1 && !Double.isNaN(previous)) {
                x = previous + logUniform(rnd, 0.001, 5); // just after the last stop: a millimetre to metres
            } else if (where == 2) {
                x = end - logUniform(rnd, 0.001, 50); // just before the end
            } else {
                x = start + rnd.nextDouble() * length;
            }
            if (!(x > start) || x > end || !taken.add(x)) {
                continue;
            }
            double dwell = rnd.nextInt(4) == 0 ? 0.0 : rnd.nextInt(50) == 0 ? 86_400 : rnd.nextInt(300);
            b.stop("S" + i, x, dwell);
            code.append(String.format(Locale.ROOT, "    .stop(\"S%d\", %s, %s)\n", i, x, dwell));
            previous = x;
        }
        int pois = rnd.nextInt(3) == 0 ? 0 : rnd.nextInt(rnd.nextInt(6) == 0 ? 60 : 8);
        for (int i = 0; i < pois; i++) {
            boolean rear = rnd.nextInt(3) == 0;
            double x;
            int where = rnd.nextInt(4);
            if (where == 0) {
                x = cuts[rnd.nextInt(sections + 1)];
            } else {
                x = start + rnd.nextDouble() * length;
            }
            if (rear && x + train.lengthM() > end) {
                // The rear never gets past end − length: such a point is bad input, tested on its own.
                x = start + rnd.nextDouble() * (end - train.lengthM() - start);
            }
            Route.Measure m = rear ? Route.Measure.REAR : Route.Measure.FRONT;
            b.pointOfInterest("P" + i, x, m);
            code.append(String.format(Locale.ROOT, "    .pointOfInterest(\"P%d\", %s, Route.Measure.%s)\n", i, x, m));
        }
        code.append("    .build();\n");
        return b.build();
    }

    private static double pick(SplittableRandom rnd, double[] values) {
        return values[rnd.nextInt(values.length)];
    }

    private static double logUniform(SplittableRandom rnd, double lo, double hi) {
        if (hi <= lo) {
            return lo;
        }
        return Math.min(hi, Math.max(lo, Math.exp(Math.log(lo) + rnd.nextDouble() * (Math.log(hi) - Math.log(lo)))));
    }

    private static double clamp(double x, double lo, double hi) {
        return Math.max(lo, Math.min(hi, x));
    }

    private static String array(double[] a) {
        StringBuilder s = new StringBuilder("new double[] {");
        for (int i = 0; i < a.length; i++) {
            s.append(i == 0 ? "" : ", ").append(a[i]);
        }
        return s.append('}').toString();
    }
}
