package org.traindyn.physics.motion;

import java.util.Locale;
import org.traindyn.physics.Checks;

/**
 * The braking curve to a target: at each speed, the distance a train needs to brake to the target speed at
 * the target position, in closed form. Under a constant deceleration b, {@code d(v) = (v² − v_t²)/(2b)}
 * (Wende 2003, p. 37); under a braking {@link MotionLaw} (a constant braking force added to the resistances),
 * d(v) is the distance of that law run backwards from the target, {@code dv/dτ = −f_b(v)}, to the speed v.
 * Below the target speed the curve goes on as the braking that would continue past the target (a negative
 * distance), so that it is monotone at every speed. Immutable.
 */
public final class ClosedFormBrakingCurve {

    private final double targetPositionM;
    private final double targetSpeedMps;
    /** b, m/s², for a constant deceleration; NaN for a law. */
    private final double decelerationMps2;
    private final MotionLaw law;
    /** The braking law run backwards from the target speed (speeds above it). */
    private final MotionPiece backwards;
    /** The braking law run on from the target speed (speeds below it). */
    private final MotionPiece onwards;

    private ClosedFormBrakingCurve(double targetPositionM, double targetSpeedMps, double decelerationMps2,
            MotionLaw law) {
        this.targetPositionM = Checks.finite("braking target position (m)", targetPositionM);
        this.targetSpeedMps = Checks.notNegative("braking target speed (m/s)", targetSpeedMps);
        this.decelerationMps2 = decelerationMps2;
        this.law = law;
        this.backwards = law == null ? null : law.reversed().from(targetSpeedMps);
        this.onwards = law == null ? null : law.from(targetSpeedMps);
    }

    /**
     * The curve of a constant deceleration.
     *
     * @param targetPositionM where the target speed must be reached, m
     * @param targetSpeedMps the target speed, m/s (0 for a stop)
     * @param decelerationMps2 b, m/s², &gt; 0
     * @return the curve
     */
    public static ClosedFormBrakingCurve constantDeceleration(double targetPositionM, double targetSpeedMps,
            double decelerationMps2) {
        return new ClosedFormBrakingCurve(targetPositionM, targetSpeedMps,
                Checks.positive("braking deceleration (m/s^2)", decelerationMps2), null);
    }

    /**
     * The curve of a braking law (as {@link TrainMotionLaws#braking} gives it).
     *
     * @param targetPositionM where the target speed must be reached, m
     * @param targetSpeedMps the target speed, m/s (0 for a stop)
     * @param brakingLaw the law while braking, decelerating at the target speed
     * @return the curve
     */
    public static ClosedFormBrakingCurve of(double targetPositionM, double targetSpeedMps, MotionLaw brakingLaw) {
        Checks.notNull("braking law", brakingLaw);
        if (!(brakingLaw.accelerationMps2(targetSpeedMps) < 0.0)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT, "the braking law must decelerate at the"
                    + " target speed %.6g m/s, its acceleration there is %.6g m/s^2", targetSpeedMps,
                    brakingLaw.accelerationMps2(targetSpeedMps)));
        }
        return new ClosedFormBrakingCurve(targetPositionM, targetSpeedMps, Double.NaN, brakingLaw);
    }

    /** @return where the target speed must be reached, m */
    public double targetPositionM() {
        return targetPositionM;
    }

    /** @return the target speed, m/s */
    public double targetSpeedMps() {
        return targetSpeedMps;
    }

    /**
     * The distance needed to brake from a speed to the target speed.
     *
     * @param speedMps the speed, m/s, not negative
     * @return distance, m: negative below the target speed, +∞ above a speed the brakes cannot get down from
     */
    public double distanceToTargetM(double speedMps) {
        if (law == null) {
            return (speedMps - targetSpeedMps) * (speedMps + targetSpeedMps) / (2.0 * decelerationMps2);
        }
        return speedMps >= targetSpeedMps ? backwards.distanceToSpeedM(speedMps)
                : -onwards.distanceToSpeedM(speedMps);
    }

    /**
     * Where braking from a speed must begin.
     *
     * @param speedMps the speed, m/s
     * @return position, m (−∞ where the brakes cannot get down from that speed)
     */
    public double brakingPointM(double speedMps) {
        return targetPositionM - distanceToTargetM(speedMps);
    }

    /**
     * The deceleration while braking at a speed.
     *
     * @param speedMps the speed, m/s
     * @return −dv/dt, m/s² (positive where the brakes slow the train)
     */
    public double decelerationMps2(double speedMps) {
        return law == null ? decelerationMps2 : -law.accelerationMps2(speedMps);
    }

    /**
     * The curve's speed at a position: the highest speed from which the train still brakes to the target.
     *
     * @param positionM position, m
     * @return speed, m/s (after the target, the speed of the braking continued past it, down to 0)
     */
    public double speedAtMps(double positionM) {
        double d = targetPositionM - positionM;
        if (law == null) {
            return Math.sqrt(Math.max(0.0, targetSpeedMps * targetSpeedMps + 2.0 * decelerationMps2 * d));
        }
        if (d >= 0.0) {
            return backwards.speedAtMps(backwards.timeToDistanceS(d));
        }
        double t = onwards.timeToDistanceS(-d);
        return t == Double.POSITIVE_INFINITY ? 0.0 : onwards.speedAtMps(t);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "braking to %.6g m/s at %.6g m (%s)", targetSpeedMps, targetPositionM,
                law == null ? String.format(Locale.ROOT, "%.4g m/s^2", decelerationMps2) : law.toString());
    }
}
