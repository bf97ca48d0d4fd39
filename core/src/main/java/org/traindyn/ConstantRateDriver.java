package org.traindyn;

/**
 * The AnyLogic way of driving, in closed form: constant acceleration to the cruise speed, hold it,
 * and brake at the last moment to stand exactly where the train must stop. Each plan is one
 * {@link Motion} piece and the time at which to plan again (cruise speed reached, braking point).
 */
final class ConstantRateDriver {

    private static final double EPS_M = 1e-6;

    /** Once braking for a stop point it goes on unless the point moves well ahead (the train ahead left). */
    boolean brakingForStop;
    Motion motion;
    /** When to plan again, s (+∞ if only an outside change can alter the plan). */
    double replanAtS;

    /**
     * @param now time, s
     * @param s head's route distance, m
     * @param v speed, m/s
     * @param stop distance from the head to where the train must stand, m (+∞ if nowhere)
     * @param vc cruise speed, m/s
     * @param a acceleration, m/s², &gt; 0
     * @param d deceleration, m/s², &gt; 0
     */
    void plan(double now, double s, double v, double stop, double vc, double a, double d) {
        replanAtS = Double.POSITIVE_INFINITY;
        boolean mustBrake = Double.isFinite(stop) && v > 0.0 && (v * v >= 2.0 * d * stop * (1.0 - 1e-9)
                || (brakingForStop && v * v >= d * stop));
        brakingForStop = mustBrake;
        if (mustBrake) {
            // v²/(2·stop) is the service rate at the braking point: the halt falls exactly on the stop point.
            double rate = stop > EPS_M ? v * v / (2.0 * stop) : d; // after an overrun: brake as the train can
            motion = new Motion(now, s, v, -rate, 0.0);
            replanAtS = motion.endS;
        } else if (vc == 0.0 || (v == 0.0 && stop <= EPS_M)) {
            motion = Motion.standing(now, s);
        } else if (v < vc) {
            motion = new Motion(now, s, v, a, vc);
            replanAtS = motion.endS;
            if (Double.isFinite(stop)) {
                double toCruise = (vc * vc - v * v) / (2.0 * a);
                double brakePoint = (2.0 * d * stop - v * v) / (2.0 * (a + d));
                if (brakePoint < toCruise) {
                    replanAtS = motion.timeAtPosition(s + Math.max(0.0, brakePoint));
                }
            }
        } else if (v > vc) {
            motion = new Motion(now, s, v, -d, vc);
            replanAtS = motion.endS;
        } else {
            motion = new Motion(now, s, vc, 0.0, vc);
            if (Double.isFinite(stop)) {
                replanAtS = now + Math.max(0.0, stop - vc * vc / (2.0 * d)) / vc;
            }
        }
    }
}
