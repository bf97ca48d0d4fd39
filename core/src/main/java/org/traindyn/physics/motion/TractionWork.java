package org.traindyn.physics.motion;

/**
 * The traction work of a piece of motion under a tractive effort linear in speed on the piece's band,
 * {@code F(v) = F_r + F_b·(v − v_r)} about the law's reference speed v_r (the table point it was built at):
 * {@code W = ∫F(v)·v dt = F_r·Δs + F_b·∫(v − v_r)·v dt}. The law gives the integral itself: integrating
 * dv/dt = a_r + b_r·(v − v_r) + γ·(v − v_r)² over the piece, Δv = a_r·Δt + b_r·(Δs − v_r·Δt) + γ·∫(v − v_r)² dt,
 * so that no evaluation of the motion inside the piece is needed ({@link #fromLawJ}); where that is
 * ill-conditioned (γ = 0, or its terms cancel, as over a short piece), five-point Gauss–Legendre quadrature of
 * F(v)·v on stretches no longer than the speed's time constant, on which F(v)·v is smooth to a relative 1e-12
 * ({@link #byQuadratureJ}). Stateless.
 */
public final class TractionWork {

    /** Below this share of the sum of its terms the law's integral has cancelled too much to be used. */
    private static final double CANCELLATION = 1e-6;
    /** The most stretches of the quadrature: a piece of 64 time constants has settled at its balancing speed. */
    private static final int MAX_STRETCHES = 64;
    /** Gauss–Legendre nodes on [−1, 1] and their weights, five points (exact for polynomials of degree 9). */
    private static final double[] NODES = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
        0.9061798459386640};
    private static final double[] WEIGHTS = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
        0.2369268850561891, 0.2369268850561891};

    private TractionWork() {
    }

    /**
     * The work from the law's own integral, where it is well conditioned.
     *
     * @param piece the motion, from its start
     * @param timeS how long it runs, s
     * @param distanceM how far it runs in that time, m
     * @param endSpeedMps its speed then, m/s
     * @param forceAtReferenceN F_r, the tractive effort at the law's reference speed, N
     * @param forceSlopeNsPerM F_b, the slope of the effort with speed on the band, N·s/m
     * @return the work, J; NaN where the law's integral is ill-conditioned (then {@link #byQuadratureJ})
     */
    public static double fromLawJ(MotionPiece piece, double timeS, double distanceM, double endSpeedMps,
            double forceAtReferenceN, double forceSlopeNsPerM) {
        if (forceSlopeNsPerM == 0.0) {
            return forceAtReferenceN * distanceM;
        }
        MotionLaw law = piece.law();
        double vr = law.referenceSpeedMps();
        double gamma = law.gammaPerM();
        double dv = endSpeedMps - piece.initialSpeedMps();
        double ar = law.accelerationMps2(vr);
        double br = 2.0 * law.halfSlopePerS(vr);
        double along = distanceM - vr * timeS;
        double numerator = dv - ar * timeS - br * along;
        double size = Math.abs(dv) + Math.abs(ar * timeS) + Math.abs(br * along);
        if (gamma != 0.0 && Math.abs(numerator) > CANCELLATION * size) {
            double squares = numerator / gamma;
            return forceAtReferenceN * distanceM + forceSlopeNsPerM * (squares + vr * along);
        }
        return Double.NaN;
    }

    /**
     * The work by quadrature of F(v(t))·v(t), F linear on the band.
     *
     * @param piece the motion, from its start
     * @param timeS how long it runs, s
     * @param forceAtReferenceN F_r, N
     * @param forceSlopeNsPerM F_b, N·s/m
     * @return the work, J
     */
    public static double byQuadratureJ(MotionPiece piece, double timeS, double forceAtReferenceN,
            double forceSlopeNsPerM) {
        double vr = piece.law().referenceSpeedMps();
        double rate = 2.0 * Math.abs(piece.law().halfSlopePerS(piece.initialSpeedMps()));
        int stretches = rate > 0.0 ? (int) Math.min(MAX_STRETCHES, Math.ceil(timeS * rate)) : 1;
        stretches = Math.max(1, stretches);
        double width = timeS / stretches;
        double sum = 0.0;
        for (int i = 0; i < stretches; i++) {
            double mid = (i + 0.5) * width;
            for (int k = 0; k < NODES.length; k++) {
                double v = piece.speedAtMps(mid + 0.5 * width * NODES[k]);
                sum += WEIGHTS[k] * (forceAtReferenceN + forceSlopeNsPerM * (v - vr)) * v;
            }
        }
        return 0.5 * width * sum;
    }

    /**
     * The work, from the law where that is well conditioned, else by quadrature.
     *
     * @param piece the motion, from its start
     * @param timeS how long it runs, s
     * @param distanceM how far it runs in that time, m
     * @param endSpeedMps its speed then, m/s
     * @param forceAtReferenceN F_r, N
     * @param forceSlopeNsPerM F_b, N·s/m
     * @return the work, J
     */
    public static double workJ(MotionPiece piece, double timeS, double distanceM, double endSpeedMps,
            double forceAtReferenceN, double forceSlopeNsPerM) {
        if (!(timeS > 0.0)) {
            return 0.0;
        }
        double w = fromLawJ(piece, timeS, distanceM, endSpeedMps, forceAtReferenceN, forceSlopeNsPerM);
        return Double.isNaN(w) ? byQuadratureJ(piece, timeS, forceAtReferenceN, forceSlopeNsPerM) : w;
    }
}
