package org.traindyn.physics.motion;

import java.util.Random;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.physics.PhysicalRange;

/**
 * Random laws of motion of the kinds a train meets, drawn from the library's documented input ranges
 * ({@link PhysicalRange}, README "Ranges of the inputs") in specific form (per unit of weight, so that the
 * train's mass drops out): base resistance 0–20 ‰, linear ±0.1 ‰ per km/h, quadratic 0–0.01 ‰ per (km/h)²,
 * gradient ±150 ‰, ρ 1–2, braking 0.01–5 m/s², speeds 0–600 km/h; a tractive effort of 0–400 ‰ of the weight
 * (no adhesion coefficient goes higher) on a table segment 1–20 km/h wide across which it changes by −50 % to
 * +20 %. A quarter each: full traction on a segment, coasting, a constant braking force, a constant deceleration.
 * Small coefficients are drawn often (cubes of uniform numbers) and exact zeros now and then, so that the
 * special cases (γ = 0, β = 0) come up.
 */
final class RandomTrainLaws {

    /** 600 km/h, m/s. */
    static final double TOP_MPS = PhysicalRange.SPEED_LIMIT_KMH.max() / PhysicalConstants.KMH_PER_MPS;
    private static final double G = PhysicalConstants.STANDARD_GRAVITY;
    private static final double KMH = PhysicalConstants.KMH_PER_MPS;

    private final Random random;

    /** One drawn case: the law on its band and a speed in it. */
    static final class Case {
        final MotionLaw law;
        final double v0;
        final String kind;

        Case(MotionLaw law, double v0, String kind) {
            this.law = law;
            this.v0 = v0;
            this.kind = kind;
        }

        @Override
        public String toString() {
            return kind + " " + law + " from v0 = " + v0 + " m/s";
        }
    }

    RandomTrainLaws(long seed) {
        this.random = new Random(seed);
    }

    private double uniform(double lo, double hi) {
        return lo + (hi - lo) * random.nextDouble();
    }

    /** A number in [0, max] skewed towards 0, exactly 0 one time in eight. */
    private double small(double max) {
        if (random.nextInt(8) == 0) {
            return 0.0;
        }
        double u = random.nextDouble();
        return max * u * u * u;
    }

    Case next(int index) {
        double rho = uniform(PhysicalRange.ROTATING_MASS_FACTOR.min(), PhysicalRange.ROTATING_MASS_FACTOR.max());
        // Specific forces in N/kN act on m·g; the law divides by m·ρ.
        double perPermille = G / (1000.0 * rho);
        double a = small(PhysicalRange.BASE_RESISTANCE_PERMILLE.max());
        double b = (random.nextBoolean() ? 1 : -1) * small(PhysicalRange.LINEAR_RESISTANCE_PERMILLE_PER_KMH.max());
        double c = small(PhysicalRange.QUADRATIC_RESISTANCE_PERMILLE_PER_KMH2.max());
        double grade = random.nextInt(6) == 0 ? 0.0 : uniform(PhysicalRange.GRADIENT_PERMILLE.min(),
                PhysicalRange.GRADIENT_PERMILLE.max());
        double gamma = -perPermille * c * KMH * KMH;
        switch (index % 4) {
            case 0: {
                double low = uniform(0.0, TOP_MPS - 1.0);
                double width = uniform(1.0, 20.0) / KMH;
                double high = Math.min(low + width, TOP_MPS);
                double effort = uniform(0.0, 400.0);
                double change = effort * uniform(-0.5, 0.2);
                double slope = change / (high - low);
                // About the segment's low end: a = f − R(v) − i, b = f' − R'(v), all ‰.
                double resistance = a + b * KMH * low + c * KMH * KMH * low * low;
                double resistanceSlope = b * KMH + 2.0 * c * KMH * KMH * low;
                MotionLaw law = MotionLaw.centred(low, perPermille * (effort - resistance - grade),
                        perPermille * (slope - resistanceSlope), gamma).withSpeedBand(low, high);
                return new Case(law, uniform(low, high), "full traction");
            }
            case 1:
                return new Case(MotionLaw.of(-perPermille * (a + grade), -perPermille * b * KMH, gamma)
                        .withSpeedBand(0.0, TOP_MPS), uniform(0.0, TOP_MPS), "coasting");
            case 2: {
                double brake = uniform(PhysicalRange.BRAKING_DECELERATION_MPS2.min(),
                        PhysicalRange.BRAKING_DECELERATION_MPS2.max());
                return new Case(MotionLaw.of(-perPermille * (a + grade) - brake, -perPermille * b * KMH, gamma)
                        .withSpeedBand(0.0, TOP_MPS), uniform(0.0, TOP_MPS), "constant braking force");
            }
            default:
                return new Case(MotionLaw.constantAcceleration(-uniform(PhysicalRange.BRAKING_DECELERATION_MPS2.min(),
                        PhysicalRange.BRAKING_DECELERATION_MPS2.max())).withSpeedBand(0.0, TOP_MPS),
                        uniform(0.0, TOP_MPS), "constant deceleration");
        }
    }
}
