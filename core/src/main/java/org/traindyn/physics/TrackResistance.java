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
}
