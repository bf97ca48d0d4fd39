package org.traindyn.host;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.motion.MotionLaw;
import org.traindyn.physics.motion.MotionPiece;
import org.traindyn.physics.motion.TrainMotionLaws;

/**
 * The closed form of a plan's first piece, for a host that runs pieces exactly: the law of the piece's mode on the
 * track where it starts, from its start speed, accepted only if it ends where and at the speed the plan's piece
 * does (a piece the driver integrated numerically, or over a change of the forces, has none).
 */
final class ExactPieces {

    /** Relative difference up to which the closed form's end is the plan's: rounding of the located events. */
    private static final double AGREEMENT = 1e-9;

    private ExactPieces() {
    }

    /**
     * @param st the train, its course's track and train as last planned
     * @param p the plan
     * @return the first piece in closed form, or null if it has none
     */
    static MotionPiece firstPiece(HostedTrain st, PeriodPlan p) {
        double dt = p.firstS;
        if (st.courseTrack == null || p.firstMode == null || !(dt > 0.0) || Double.isInfinite(dt)) {
            return null;
        }
        double v0 = p.startSpeedMps;
        double v1 = p.firstEndSpeedMps;
        double ds = p.firstEndM - p.startM;
        if (p.firstConstantAcceleration) {
            return agreeing(MotionLaw.constantAcceleration((v1 - v0) / dt), v0, dt, ds, v1);
        }
        DrivingMode mode = p.firstMode;
        if (mode == DrivingMode.STOPPED && v0 == 0.0 && v1 == 0.0 && ds == 0.0) {
            // Standing, held by the brakes: kept until what it waits for changes, not planned again every period.
            return MotionLaw.holding().from(0.0);
        }
        TrainMotionLaws laws = lawsOf(st, st.courseCharacteristics);
        double permille = st.courseTrack.specificResistance(p.startM);
        if (mode == DrivingMode.ACCELERATING || mode == DrivingMode.CRUISING) {
            MotionPiece piece = agreeing(laws.fullPower(permille, v0), v0, dt, ds, v1);
            if (piece != null || mode == DrivingMode.ACCELERATING) {
                return piece;
            }
            return agreeing(laws.braking(permille), v0, dt, ds, v1);
        }
        if (mode == DrivingMode.COASTING) {
            return agreeing(laws.coasting(permille), v0, dt, ds, v1);
        }
        if (mode == DrivingMode.BRAKING) {
            return agreeing(laws.braking(permille), v0, dt, ds, v1);
        }
        return null;
    }

    /**
     * Whether the plan's first piece is one closed-form part the driver followed throughout, from the plan's start
     * speed (the driver's own motion: it ends where the piece does).
     */
    static boolean partAgrees(PeriodPlan p) {
        return p.firstPart != null && p.firstS > 0.0 && !Double.isInfinite(p.firstS)
                && p.firstPart.initialSpeedMps() == p.startSpeedMps;
    }

    /**
     * Whether the plan's first piece came as a chain of closed forms that ends when and where, at the speed, the plan
     * says (the driver's own parts: to rounding).
     */
    static boolean chainAgrees(PeriodPlan p) {
        if (p.firstChain == null || !(p.firstS > 0.0) || Double.isInfinite(p.firstS)) {
            return false;
        }
        double ds = p.firstEndM - p.startM;
        return Math.abs(p.firstChain.durationS() - p.firstS) <= AGREEMENT * Math.max(1.0, p.firstS)
                && Math.abs(p.firstChain.lengthM() - ds) <= AGREEMENT * Math.max(1.0, Math.abs(ds))
                && Math.abs(p.firstChain.endSpeedMps() - p.firstEndSpeedMps) <= AGREEMENT * Math.max(1.0,
                p.firstEndSpeedMps)
                && p.firstChain.initialSpeedMps() == p.startSpeedMps;
    }

    private static MotionPiece agreeing(MotionLaw law, double v0, double dt, double ds, double v1) {
        if (law == null) {
            return null;
        }
        MotionPiece piece = law.from(v0);
        boolean distance = Math.abs(piece.distanceAtM(dt) - ds) <= AGREEMENT * Math.max(1.0, Math.abs(ds));
        boolean speed = Math.abs(piece.speedAtMps(dt) - v1) <= AGREEMENT * Math.max(1.0, v1);
        return distance && speed ? piece : null;
    }

    private static TrainMotionLaws lawsOf(HostedTrain st, TrainModel train) {
        if (st.laws == null || st.lawsOf != train) {
            st.laws = TrainMotionLaws.of(train);
            st.lawsOf = train;
        }
        return st.laws;
    }
}
