package org.traindyn.physics.motion;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.CurtiusKnifflerAdhesion;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.physics.SauthoffPassengerCarResistance;
import org.traindyn.physics.SpecificQuadraticResistance;
import org.traindyn.physics.StrahlFreightWagonResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.TunnelType;
import org.traindyn.physics.WendeTractionUnitResistance;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.units.Speed;

/**
 * The laws built from a train reproduce {@link MotionEquation}'s acceleration to rounding, in every closed-form
 * mode, for the project's resistance formulas (Davis, the paper's specific form, Wende with Strahl and Sauthoff)
 * on a line with gradients, a curve and a tunnel; forces without a closed form give null; and the closed form
 * of a whole run agrees with the project's RK4 at h = 0.01 s to 1e-9 m and 1e-9 m/s.
 */
class TrainMotionLawsTest {

    private static final double G = PhysicalConstants.STANDARD_GRAVITY;
    /** 5 ‰ up, 3 ‰ down, 8 ‰ up; an 800 m curve and a double-track tunnel on the 8 ‰ (OSRD's benchmark line). */
    private static final TrackProfile LINE = TrackProfile.builder().gradient(0, 5_000, 5).gradient(5_000, 15_000, -3)
            .gradient(15_000, 30_000, 8).curve(20_000, 24_000, 800).tunnel(21_000, 23_000, TunnelType.DOUBLE_TRACK)
            .build();
    private static final double[] POSITIONS_M = {2_500, 10_000, 17_000, 20_500, 22_000, 40_000};

    /** The OSRD standard train (DESIGN.md §8): 850 t, ρ 1.05, Davis 5525/244.8/13.2192, 450 → 180 kN, 0.5 m/s². */
    static TrainCharacteristics osrdStandardTrain(BrakingModel braking) {
        int n = 101;
        double[] v = new double[n];
        double[] f = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = 83.33 * i / (n - 1);
            f[i] = 450_000.0 - (450_000.0 - 180_000.0) * i / (n - 1);
        }
        return TrainCharacteristics.builder("OSRD standard train")
                .vehicle(Vehicle.tractionUnit("standard").massTonnes(850).rotatingMassFactor(1.05).lengthM(400)
                        .maxSpeed(Speed.ofMps(83.33)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(v, f))
                .resistance(new DavisResistance(5525.0, 244.8, 13.2192))
                .braking(braking)
                .build();
    }

    /**
     * A freight train after railtoolkit's example: a locomotive with Wende's resistance (84 t driven, f_td0
     * 2.2 ‰, f_t2 5 ‰) and 1,200 t of wagons with Strahl's (1.4 ‰, 7 ‰ at 100 km/h), its effort from a table
     * starting at 5 km/h; and a passenger version with Sauthoff's cars.
     */
    static TrainCharacteristics railtoolkitLike(boolean freight) {
        double[] kmh = {5, 10, 20, 40, 60, 80, 100, 120};
        double[] kn = {300, 300, 290, 240, 170, 125, 100, 84};
        double carsKg = freight ? 1_200_000.0 : 400_000.0;
        return TrainCharacteristics.builder(freight ? "freight" : "passenger")
                .vehicle(Vehicle.tractionUnit("loco").massTonnes(84).rotatingMassFactor(1.09).lengthM(19)
                        .maxSpeed(Speed.ofKmh(120)).resistance(new WendeTractionUnitResistance(84_000, 0, 2.2, 0, 5))
                        .build())
                .vehicle(Vehicle.hauled("cars").massKg(carsKg).rotatingMassFactor(1.04).lengthM(400)
                        .resistance(freight ? new StrahlFreightWagonResistance(carsKg, 1.4, 7.0)
                                : new SauthoffPassengerCarResistance(carsKg, 1.0, 0.6, 1.9)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofKmhKilonewtons(kmh, kn))
                .braking(BrakingModel.constantForce(600_000.0))
                .build();
    }

    /** A train with the paper's specific resistance o = 1.5 + 0.008·v + 0.00025·v² N/kN (v in km/h). */
    static TrainCharacteristics paperSpecific() {
        return TrainCharacteristics.builder("paper")
                .vehicle(Vehicle.tractionUnit("unit").massTonnes(400).rotatingMassFactor(1.1).lengthM(200)
                        .maxSpeed(Speed.ofKmh(160)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofKmhKilonewtons(new double[] {0, 50, 100, 160},
                        new double[] {250, 250, 140, 85}))
                .resistance(new SpecificQuadraticResistance(400_000, 1.5, 0.008, 0.00025))
                .brakingDecelerationMps2(0.7)
                .build();
    }

    /** |closed − MotionEquation| over the sum of the forces' magnitudes (÷ m·ρ): a relative rounding error. */
    private static double relativeError(TrainCharacteristics train, MotionEquation eq, DrivingMode mode, MotionLaw law,
            double positionM, double speedMps, double trackPermille) {
        double scale = (train.tractiveEffort().maxForceN(speedMps) + Math.abs(train.vehicleResistance().forceN(speedMps))
                + Math.abs(trackPermille) * train.massKg() * G / 1000.0) / train.equivalentMassKg();
        if (mode == DrivingMode.BRAKING) {
            scale += Math.abs(eq.brakingN(mode, positionM, speedMps)) / train.equivalentMassKg();
        }
        return Math.abs(law.accelerationMps2(speedMps) - eq.acceleration(mode, positionM, speedMps)) / scale;
    }

    @Test
    void everyClosedFormLawReproducesTheEquationOfMotionToRounding() {
        TrainCharacteristics[] trains = {osrdStandardTrain(BrakingModel.constantDeceleration(0.5)),
            osrdStandardTrain(BrakingModel.constantForce(400_000.0)), railtoolkitLike(true), railtoolkitLike(false),
            paperSpecific()};
        double worst = 0.0;
        int evaluations = 0;
        for (TrainCharacteristics train : trains) {
            TrainMotionLaws laws = TrainMotionLaws.of(train);
            assertTrue(laws.tractionInClosedForm(), train.name());
            TrackResistance track = LINE.resistance(MassModel.POINT_MASS, train.lengthM());
            MotionEquation eq = new MotionEquation(train, track);
            for (double x : POSITIONS_M) {
                double permille = track.specificResistance(x);
                MotionLaw coasting = laws.coasting(permille);
                MotionLaw braking = laws.braking(permille);
                for (int k = 0; k <= 400; k++) {
                    // Every 1/400 of 1.1 times the top speed, and every table point exactly (below).
                    double v = 1.1 * train.maxSpeedMps() * k / 400.0;
                    MotionLaw full = laws.fullPower(permille, v);
                    assertTrue(full.lowSpeedMps() <= v && v <= full.highSpeedMps(), "the speed lies in the band");
                    worst = Math.max(worst, relativeError(train, eq, DrivingMode.ACCELERATING, full, x, v, permille));
                    // The same law holds through its band.
                    double inside = full.lowSpeedMps() + 0.37 * (Math.min(full.highSpeedMps(), 200.0) - full.lowSpeedMps());
                    worst = Math.max(worst, relativeError(train, eq, DrivingMode.ACCELERATING, full, x, inside,
                            permille));
                    worst = Math.max(worst, relativeError(train, eq, DrivingMode.COASTING, coasting, x, v, permille));
                    worst = Math.max(worst, relativeError(train, eq, DrivingMode.BRAKING, braking, x, v, permille));
                    evaluations += 4;
                }
                for (double corner : ((TabulatedTractiveEffort) train.tractiveEffort()).speedsMps()) {
                    MotionLaw full = laws.fullPower(permille, corner);
                    worst = Math.max(worst, relativeError(train, eq, DrivingMode.ACCELERATING, full, x, corner,
                            permille));
                    // At a corner the law is the segment the motion enters.
                    double a = eq.acceleration(DrivingMode.ACCELERATING, x, corner);
                    assertEquals(a < 0.0 ? corner : full.lowSpeedMps(), a < 0.0 ? full.highSpeedMps() : corner, 0.0,
                            "the segment the motion goes into at " + corner + " m/s");
                    evaluations++;
                }
            }
        }
        System.out.printf(Locale.ROOT, "laws vs MotionEquation: %d accelerations, largest error %.2g of the forces%n",
                evaluations, worst);
        assertTrue(worst <= 2e-15, "to rounding: " + worst);
    }

    @Test
    void forcesWithoutAClosedFormGiveNoLaw() {
        TrainCharacteristics plain = osrdStandardTrain(BrakingModel.constantDeceleration(0.5));
        TrainCharacteristics capped = TrainCharacteristics.builder("capped")
                .vehicle(Vehicle.tractionUnit("standard").massTonnes(850).rotatingMassFactor(1.05).lengthM(400)
                        .maxSpeed(Speed.ofMps(83.33)).build())
                .tractiveEffort(new CurtiusKnifflerAdhesion(plain.tractiveEffort(), 850_000.0))
                .resistance(new DavisResistance(5525.0, 244.8, 13.2192))
                .brakingDecelerationMps2(0.5)
                .build();
        TrainMotionLaws cappedLaws = TrainMotionLaws.of(capped);
        assertNull(cappedLaws.fullPower(0.0, 10.0), "an adhesion cap is not linear in speed");
        assertNotNull(cappedLaws.coasting(0.0));
        TrainCharacteristics cubic = TrainCharacteristics.builder("cubic")
                .vehicle(Vehicle.tractionUnit("u").massTonnes(100).lengthM(50).maxSpeed(Speed.ofKmh(100)).build())
                .tractiveEffort(plain.tractiveEffort())
                .resistance(v -> 1000.0 + v * v * v)
                .braking(BrakingModel.constantForce(100_000.0))
                .build();
        TrainMotionLaws cubicLaws = TrainMotionLaws.of(cubic);
        assertNull(cubicLaws.fullPower(0.0, 10.0), "a cubic resistance");
        assertNull(cubicLaws.coasting(0.0));
        assertNull(cubicLaws.braking(0.0));
        TrainCharacteristics custom = plain.withBraking((other, mass) -> -0.4 - 0.001 * other / mass);
        assertNull(TrainMotionLaws.of(custom).braking(0.0), "a braking model of unknown form");
    }

    @Test
    void aRunAtFullPowerThenCoastingThenBrakingAgreesWithTheProjectsRk4WithinANanometre() {
        for (TrainCharacteristics train : new TrainCharacteristics[] {osrdStandardTrain(BrakingModel.constantForce(
                400_000.0)), railtoolkitLike(true), paperSpecific()}) {
            TrainMotionLaws laws = TrainMotionLaws.of(train);
            // On the 5 ‰ climb: full power from rest to 95 % of the top speed, segment by segment.
            double permille = 5.0;
            MotionEquation eq = new MotionEquation(train, TrackProfile.builder().gradient(-1e6, 1e7, permille).build()
                    .resistance(MassModel.POINT_MASS, train.lengthM()));
            double v = 0.0;
            double x = 0.0;
            double worstV = 0.0;
            double worstS = 0.0;
            int pieces = 0;
            double top = 0.95 * train.maxSpeedMps();
            while (v < top) {
                MotionLaw law = laws.fullPower(permille, v);
                MotionPiece piece = law.from(v);
                double corner = piece.timeToLeaveBandS();
                double end = Math.min(corner, piece.timeToSpeedS(top));
                double[] err = againstRk4(eq, DrivingMode.ACCELERATING, piece, x, Math.min(end, 900.0));
                worstV = Math.max(worstV, err[0]);
                worstS = Math.max(worstS, err[1]);
                if (end == Double.POSITIVE_INFINITY) {
                    // Its balancing speed on the climb lies below the top: 15 minutes' approach to it.
                    v = piece.speedAtMps(900.0);
                    x += piece.distanceAtM(900.0);
                    pieces++;
                    break;
                }
                x += piece.distanceAtM(end);
                // At a corner the next piece starts on the table point itself, not a rounding below it.
                v = end == corner ? law.highSpeedMps() : top;
                pieces++;
            }
            double[] coast = againstRk4(eq, DrivingMode.COASTING, laws.coasting(permille).from(v), x, 120.0);
            // (from wherever full power ended: the top speed, or near the balancing speed)
            MotionPiece brake = laws.braking(permille).from(v);
            double[] braking = againstRk4(eq, DrivingMode.BRAKING, brake, x, brake.haltTimeS() * (1 - 1e-9));
            System.out.printf(Locale.ROOT, "%s, %d full-power pieces to %.1f m/s, then coasting, braking: closed form vs"
                    + " the project's RK4 at 0.01 s, largest differences %.2g m/s, %.2g m (coasting %.2g m/s, %.2g m;"
                    + " braking %.2g m/s, %.2g m)%n", train.name(), pieces, v, worstV, worstS, coast[0], coast[1],
                    braking[0], braking[1]);
            for (double e : new double[] {worstV, worstS, coast[0], coast[1], braking[0], braking[1]}) {
                assertTrue(e <= 1e-9, train.name() + ": " + e);
            }
        }
    }

    /** RK4 (the project's integrator) from the piece's start for as long as it lasts: largest {|Δv|, |Δs|}. */
    private static double[] againstRk4(MotionEquation eq, DrivingMode mode, MotionPiece piece, double startM,
            double durationS) {
        double h = 0.01;
        MotionIntegrator rk4 = new RungeKutta4Integrator();
        double[] y = {startM, piece.initialSpeedMps(), 0.0};
        double worstV = 0.0;
        double worstS = 0.0;
        for (long k = 1; k * h <= durationS; k++) {
            rk4.step(eq, mode, y, h);
            double t = k * h;
            worstV = Math.max(worstV, Math.abs(piece.speedAtMps(t) - y[MotionIntegrator.SPEED]));
            worstS = Math.max(worstS, Math.abs(startM + piece.distanceAtM(t) - y[MotionIntegrator.POSITION]));
        }
        return new double[] {worstV, worstS};
    }
}
