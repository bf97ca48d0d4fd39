package org.traindyn.physics.motion;

import java.util.Arrays;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.Checks;
import org.traindyn.physics.ConstantDecelerationBraking;
import org.traindyn.physics.ConstantForceBraking;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.TrainModel;

/**
 * The {@link MotionLaw}s of one train, as {@link org.traindyn.physics.MotionEquation} evaluates its forces:
 * {@code m·ρ·dv/dt = F(v) − R(v) − i·m·g/1000 (− B)}, with F linear between two points of the tractive-effort
 * table (constant outside it), R = A + Bv + Cv² the vehicle resistance's Davis coefficients, i the specific
 * track resistance (gradient + curve + tunnel, ‰, constant on the stretch asked about) and B the braking.
 *
 * <p>A law is returned only where the forces have that form; {@code null} says "no closed form: integrate
 * numerically" — a tractive effort that is not a table (an adhesion cap such as
 * {@link org.traindyn.physics.CurtiusKnifflerAdhesion}, a power hyperbola), a vehicle resistance without
 * Davis coefficients, a braking model other than a constant deceleration or a constant force. Immutable;
 * making a law allocates that law only.
 */
public final class TrainMotionLaws {

    private final double equivalentMassKg;
    private final double newtonsPerPermille;
    /** Davis A (N), B (N·s/m), C (N·s²/m²); null if the resistance is not quadratic. */
    private final double[] davis;
    /** The tractive-effort table, m/s and N; null if the effort is not a table. */
    private final double[] speedsMps;
    private final double[] forcesN;
    private final BrakingModel braking;

    /** Points whose effort lies this close to the line through their neighbours, relative to the largest, are on it. */
    private static final double COLLINEAR = 1e-12;

    private TrainMotionLaws(TrainMotionLaws laws, double[] speedsMps, double[] forcesN) {
        this.equivalentMassKg = laws.equivalentMassKg;
        this.newtonsPerPermille = laws.newtonsPerPermille;
        this.davis = laws.davis;
        this.speedsMps = speedsMps;
        this.forcesN = forcesN;
        this.braking = laws.braking;
    }

    private TrainMotionLaws(TrainModel train) {
        this.equivalentMassKg = train.equivalentMassKg();
        // As MotionEquation: a specific resistance in N/kN acts on the weight m·g (not m·ρ·g).
        this.newtonsPerPermille = train.massKg() * PhysicalConstants.STANDARD_GRAVITY / PhysicalConstants.PERMILLE;
        this.davis = train.vehicleResistance().davisCoefficients();
        if (train.tractiveEffort() instanceof TabulatedTractiveEffort) {
            TabulatedTractiveEffort table = (TabulatedTractiveEffort) train.tractiveEffort();
            this.speedsMps = table.speedsMps();
            this.forcesN = table.forcesN();
        } else {
            this.speedsMps = null;
            this.forcesN = null;
        }
        this.braking = train.braking();
    }

    /**
     * The laws of a train.
     *
     * @param train the train's masses and force models
     * @return its laws
     */
    public static TrainMotionLaws of(TrainModel train) {
        return new TrainMotionLaws(Checks.notNull("train", train));
    }

    /**
     * The same laws with every point of the tractive-effort table that lies on the straight line between the points
     * kept on either side of it left out (to 1e-12 of the largest effort, rounding): the effort is the same function
     * of speed, in fewer segments (a table sampled every km/h from a few straight pieces has a few segments), so that
     * a run through the table crosses fewer points. The first and the last point are kept.
     *
     * @return the laws on the merged table (this object if nothing merges, or full traction has no closed form)
     */
    public TrainMotionLaws mergingCollinearPoints() {
        if (!tractionInClosedForm() || speedsMps.length < 3) {
            return this;
        }
        int n = speedsMps.length;
        double largest = 0.0;
        for (double f : forcesN) {
            largest = Math.max(largest, Math.abs(f));
        }
        double tolerance = COLLINEAR * largest;
        double[] keptSpeeds = new double[n];
        double[] keptForces = new double[n];
        int m = 0;
        int from = 0;
        keptSpeeds[m] = speedsMps[0];
        keptForces[m++] = forcesN[0];
        for (int to = 2; to < n; to++) {
            if (!onLine(from, to, tolerance)) {
                from = to - 1;
                keptSpeeds[m] = speedsMps[from];
                keptForces[m++] = forcesN[from];
            }
        }
        keptSpeeds[m] = speedsMps[n - 1];
        keptForces[m++] = forcesN[n - 1];
        if (m == n) {
            return this;
        }
        return new TrainMotionLaws(this, Arrays.copyOf(keptSpeeds, m), Arrays.copyOf(keptForces, m));
    }

    /** Whether every point strictly between two of the table lies on the line through them. */
    private boolean onLine(int from, int to, double tolerance) {
        double slope = (forcesN[to] - forcesN[from]) / (speedsMps[to] - speedsMps[from]);
        for (int k = from + 1; k < to; k++) {
            double line = forcesN[from] + slope * (speedsMps[k] - speedsMps[from]);
            if (!(Math.abs(forcesN[k] - line) <= tolerance)) {
                return false;
            }
        }
        return true;
    }

    /** @return the speeds of the table points the segments run between, m/s (a copy; empty without a table) */
    public double[] tableSpeedsMps() {
        return speedsMps == null ? new double[0] : speedsMps.clone();
    }

    /** @return the number of points of the tractive-effort table (0 without one) */
    public int tablePoints() {
        return speedsMps == null ? 0 : speedsMps.length;
    }

    /** @return the tractive effort at each of {@link #tableSpeedsMps}, N (a copy; empty without a table) */
    public double[] tableForcesN() {
        return forcesN == null ? new double[0] : forcesN.clone();
    }

    /** @return whether full traction has closed forms (a tabulated effort and a quadratic resistance) */
    public boolean tractionInClosedForm() {
        return speedsMps != null && davis != null;
    }

    /**
     * Full traction at a speed: the law of the table segment the speed lies in; at a point of the table, the
     * segment the motion goes into (above it if the train accelerates there, below if it decelerates). The
     * law's speed band is the segment's (from 0 below the first point, to +∞ above the last).
     *
     * @param trackPermille specific track resistance, N/kN (gradient + curve + tunnel, negative downhill)
     * @param speedMps speed, m/s, not negative
     * @return the law, or null if full traction has no closed form
     */
    public MotionLaw fullPower(double trackPermille, double speedMps) {
        if (!tractionInClosedForm()) {
            return null;
        }
        return fullPowerOnSegment(trackPermille, fullPowerSegment(trackPermille, speedMps));
    }

    /**
     * The segment of the tractive-effort table whose law {@link #fullPower} gives at a speed.
     *
     * @param trackPermille specific track resistance, N/kN
     * @param speedMps speed, m/s, not negative
     * @return −1 below the first point, i between points i and i + 1, the last index above the last point
     * @throws IllegalStateException if full traction has no closed form
     */
    public int fullPowerSegment(double trackPermille, double speedMps) {
        if (!tractionInClosedForm()) {
            throw new IllegalStateException("full traction has no closed form for this train");
        }
        Checks.finite("track resistance (permille)", trackPermille);
        Checks.notNegative("speed (m/s)", speedMps);
        int k = Arrays.binarySearch(speedsMps, speedMps);
        if (k >= 0) {
            // On a table point: both neighbours give the same force there, so the acceleration decides.
            double r = resistanceN(speedMps) + trackPermille * newtonsPerPermille;
            return forcesN[k] - r < 0.0 ? k - 1 : k;
        }
        return -k - 2;
    }

    /**
     * Full traction on one segment of the tractive-effort table.
     *
     * @param trackPermille specific track resistance, N/kN
     * @param segment −1 below the first point, i between points i and i + 1, the last index above the last
     * @return the law, or null if full traction has no closed form
     */
    public MotionLaw fullPowerOnSegment(double trackPermille, int segment) {
        if (!tractionInClosedForm()) {
            return null;
        }
        int last = speedsMps.length - 1;
        if (segment < -1 || segment > last) {
            throw new IllegalArgumentException("tractive-effort segment must be between -1 and " + last + ", was "
                    + segment);
        }
        double reference;
        double forceN;
        double slopeNsPerM;
        double low;
        double high;
        if (segment == -1) {
            reference = speedsMps[0];
            forceN = forcesN[0];
            slopeNsPerM = 0.0;
            low = 0.0;
            high = speedsMps[0];
        } else if (segment == last) {
            reference = speedsMps[last];
            forceN = forcesN[last];
            slopeNsPerM = 0.0;
            low = speedsMps[last];
            high = Double.POSITIVE_INFINITY;
        } else {
            reference = speedsMps[segment];
            forceN = forcesN[segment];
            slopeNsPerM = (forcesN[segment + 1] - forcesN[segment]) / (speedsMps[segment + 1] - speedsMps[segment]);
            low = speedsMps[segment];
            high = speedsMps[segment + 1];
        }
        double rN = resistanceN(reference);
        double rSlope = davis[1] + 2.0 * davis[2] * reference;
        return MotionLaw.centred(reference, (forceN - trackPermille * newtonsPerPermille - rN) / equivalentMassKg,
                (slopeNsPerM - rSlope) / equivalentMassKg, -davis[2] / equivalentMassKg, low, high);
    }

    /**
     * Coasting: no traction, no braking.
     *
     * @param trackPermille specific track resistance, N/kN
     * @return the law at every speed, or null if the resistance is not quadratic
     */
    public MotionLaw coasting(double trackPermille) {
        if (davis == null) {
            return null;
        }
        return law(0.0, -Checks.finite("track resistance (permille)", trackPermille) * newtonsPerPermille, 0.0);
    }

    /**
     * Full service braking.
     *
     * @param trackPermille specific track resistance, N/kN
     * @return the law at every speed: a constant deceleration whatever the track, or the constant braking force
     *         added to the resistances; null for another braking model, or a constant force with a resistance
     *         that is not quadratic
     */
    public MotionLaw braking(double trackPermille) {
        Checks.finite("track resistance (permille)", trackPermille);
        if (braking instanceof ConstantDecelerationBraking) {
            return MotionLaw.constantAcceleration(-((ConstantDecelerationBraking) braking).decelerationMps2());
        }
        if (braking instanceof ConstantForceBraking && davis != null) {
            // The model's force is the same whatever its arguments.
            double brakeN = braking.brakingForceN(0.0, equivalentMassKg);
            return law(0.0, -trackPermille * newtonsPerPermille - brakeN, 0.0);
        }
        return null;
    }

    /** The law m·ρ·dv/dt = forceN + slope·(v − v_r) − R(v), about v_r. */
    private MotionLaw law(double referenceMps, double forceN, double slopeNsPerM) {
        double rN = resistanceN(referenceMps);
        double rSlope = davis[1] + 2.0 * davis[2] * referenceMps;
        return MotionLaw.centred(referenceMps, (forceN - rN) / equivalentMassKg,
                (slopeNsPerM - rSlope) / equivalentMassKg, -davis[2] / equivalentMassKg);
    }

    private double resistanceN(double speedMps) {
        return davis[0] + speedMps * (davis[1] + speedMps * davis[2]);
    }
}
