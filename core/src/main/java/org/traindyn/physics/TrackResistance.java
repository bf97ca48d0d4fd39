package org.traindyn.physics;

/**
 * The specific resistance of the track under a train (gradient, curves, tunnels), in N/kN, as a
 * function of the position of the train's head along its way.
 */
public interface TrackResistance {

    /** A level, straight, open line everywhere. */
    TrackResistance LEVEL = new TrackResistance() {
        @Override
        public double specificResistance(double headPositionM) {
            return 0.0;
        }

        @Override
        public void components(double headPositionM, double[] permille) {
            permille[0] = 0.0;
            permille[1] = 0.0;
            permille[2] = 0.0;
        }

        @Override
        public double constantUntilM(double headPositionM) {
            return Double.POSITIVE_INFINITY;
        }
    };

    /**
     * Total specific track resistance: gradient + curve + tunnel.
     *
     * @param headPositionM position of the train's head, m
     * @return specific resistance, N/kN (negative downhill)
     */
    double specificResistance(double headPositionM);

    /**
     * The three parts of the track resistance.
     *
     * @param headPositionM position of the train's head, m
     * @param permille filled with {gradient, curve, tunnel}, N/kN; length at least 3
     */
    void components(double headPositionM, double[] permille);

    /**
     * How far ahead the resistance stays what it is at a position, so that a closed form of the motion may hold
     * over a stretch. By default nothing is known beyond the position itself.
     *
     * @param headPositionM head position, m
     * @return the head position up to which {@link #specificResistance} is the same as at {@code headPositionM},
     *     m (+∞ if it never changes); {@code headPositionM} itself if that is not known
     */
    default double constantUntilM(double headPositionM) {
        return headPositionM;
    }
}
