package org.traindyn.bench;

import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.physics.motion.ClosedFormBrakingCurve;
import org.traindyn.physics.motion.MotionEvents;
import org.traindyn.physics.motion.MotionLaw;
import org.traindyn.physics.motion.MotionPiece;
import org.traindyn.physics.motion.TrainMotionLaws;
import org.traindyn.units.Speed;

/**
 * Closed-form motion ({@code org.traindyn.physics.motion}) against one RK4 step of the same equation, on the OSRD
 * standard train of {@link IntegratorStepBenchmark} (850 t, ρ 1.05, Davis 5525/244.8/13.2192, effort 450 kN at
 * rest falling linearly to 180 kN at 83.33 m/s in a 101-point table, constant braking force 400 kN) on a 5 ‰
 * climb: building a law and a piece, each closed form on a full-power piece (two real roots) and on a braking
 * piece (complex roots), the time at a distance by Halley's iteration, the braking point.
 *
 * <p>The full-power piece starts at 25.4 m/s in the table segment 25.0–25.8 m/s; the queries lie inside it.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
public class ClosedFormMotionBenchmark {

    private static final double PERMILLE = 5.0;

    private final double[] y = new double[MotionIntegrator.STATE_SIZE];
    private TrainMotionLaws laws;
    private MotionEquation equation;
    private MotionIntegrator rk4;
    private MotionLaw law;
    private MotionPiece fullPower;
    private MotionPiece braking;
    private ClosedFormBrakingCurve stop;
    private double permille;
    private double speedMps;
    private double timeS;
    private double targetSpeedMps;
    private double targetDistanceM;
    private double brakingTimeS;
    private double brakingSpeedMps;
    private double horizonS;

    /** Builds the train, its laws and the pieces once per trial. */
    @Setup
    public void setUp() {
        int n = 101;
        double[] v = new double[n];
        double[] f = new double[n];
        for (int i = 0; i < n; i++) {
            v[i] = 83.33 * i / (n - 1);
            f[i] = 450_000.0 - (450_000.0 - 180_000.0) * i / (n - 1);
        }
        TrainCharacteristics train = TrainCharacteristics.builder("OSRD standard train")
                .vehicle(Vehicle.tractionUnit("standard").massTonnes(850).rotatingMassFactor(1.05).lengthM(400)
                        .maxSpeed(Speed.ofMps(83.33)).build())
                .tractiveEffort(TabulatedTractiveEffort.ofMpsNewtons(v, f))
                .resistance(new DavisResistance(5525.0, 244.8, 13.2192))
                .braking(BrakingModel.constantForce(400_000.0))
                .build();
        laws = TrainMotionLaws.of(train);
        equation = new MotionEquation(train, TrackProfile.builder().gradient(-1e6, 1e6, PERMILLE).build()
                .resistance(MassModel.POINT_MASS, train.lengthM()));
        rk4 = new RungeKutta4Integrator();
        permille = PERMILLE;
        speedMps = 25.4;
        law = laws.fullPower(permille, speedMps);
        fullPower = law.from(speedMps);
        timeS = 0.6 * fullPower.timeToLeaveBandS();
        targetSpeedMps = fullPower.speedAtMps(timeS);
        targetDistanceM = fullPower.distanceAtM(timeS);
        braking = laws.braking(permille).from(speedMps);
        brakingTimeS = 0.4 * braking.haltTimeS();
        brakingSpeedMps = braking.speedAtMps(brakingTimeS);
        horizonS = fullPower.timeToLeaveBandS();
        stop = ClosedFormBrakingCurve.of(12_000.0, 0.0, laws.braking(permille));
        // The stop is placed so that the full-power piece from 11,000 m meets its curve inside the segment.
        double meet = 0.5 * horizonS;
        double stopM = 11_000.0 + fullPower.distanceAtM(meet) + stop.distanceToTargetM(fullPower.speedAtMps(meet));
        stop = ClosedFormBrakingCurve.of(stopM, 0.0, laws.braking(permille));
    }

    /**
     * One RK4 step of 1 s of the same full-power equation (four evaluations of the forces): the unit the
     * figures below compare with.
     *
     * @return the new speed, m/s
     */
    @Benchmark
    public double rk4Step() {
        y[MotionIntegrator.POSITION] = 12_000.0;
        y[MotionIntegrator.SPEED] = speedMps;
        y[MotionIntegrator.WORK] = 0.0;
        rk4.step(equation, DrivingMode.ACCELERATING, y, 1.0);
        return y[MotionIntegrator.SPEED];
    }

    /** @return the full-power law at the speed (table segment found, α, β, γ and K computed) */
    @Benchmark
    public MotionLaw buildLaw() {
        return laws.fullPower(permille, speedMps);
    }

    /** @return the piece of a law from a speed (its per-piece constants) */
    @Benchmark
    public MotionPiece buildPiece() {
        return law.from(speedMps);
    }

    /** @return v(t) on the full-power piece, m/s */
    @Benchmark
    public double speedAt() {
        return fullPower.speedAtMps(timeS);
    }

    /** @return s(t) on the full-power piece, m */
    @Benchmark
    public double distanceAt() {
        return fullPower.distanceAtM(timeS);
    }

    /** @return t(v) on the full-power piece, s */
    @Benchmark
    public double timeToSpeed() {
        return fullPower.timeToSpeedS(targetSpeedMps);
    }

    /** @return s(v) on the full-power piece, m */
    @Benchmark
    public double distanceToSpeed() {
        return fullPower.distanceToSpeedM(targetSpeedMps);
    }

    /** @return the time and distance to the table corner (a full piece), s + m */
    @Benchmark
    public double timeAndDistanceToCorner() {
        double high = law.highSpeedMps();
        return fullPower.timeToSpeedS(high) + fullPower.distanceToSpeedM(high);
    }

    /** @return t(s) on the full-power piece by Halley's iteration, s */
    @Benchmark
    public double timeToDistance() {
        return fullPower.timeToDistanceS(targetDistanceM);
    }

    /** @return v(t) on the braking piece (complex roots), m/s */
    @Benchmark
    public double brakingSpeedAt() {
        return braking.speedAtMps(brakingTimeS);
    }

    /** @return s(t) on the braking piece, m */
    @Benchmark
    public double brakingDistanceAt() {
        return braking.distanceAtM(brakingTimeS);
    }

    /** @return t(v) on the braking piece, s */
    @Benchmark
    public double brakingTimeToSpeed() {
        return braking.timeToSpeedS(brakingSpeedMps);
    }

    /** @return s(v) on the braking piece, m */
    @Benchmark
    public double brakingDistanceToSpeed() {
        return braking.distanceToSpeedM(brakingSpeedMps);
    }

    /** @return the braking piece from the speed, with its halt time and distance, s + m */
    @Benchmark
    public double buildBrakingPiece() {
        MotionPiece p = laws.braking(permille).from(speedMps);
        return p.haltTimeS() + p.haltDistanceM();
    }

    /** @return where the full-power piece meets the constant-force braking curve of a stop, s */
    @Benchmark
    public double brakingPoint() {
        return MotionEvents.brakingPointTimeS(fullPower, 11_000.0, stop, horizonS);
    }
}
