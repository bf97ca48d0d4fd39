package org.traindyn.io;

import java.util.List;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.physics.PhysicalRange;

/** Reads a tractive-effort table given as two parallel lists, checking lengths, order and ranges with field paths. */
final class EffortTable {

    final double[] speeds;
    final double[] forces;
    /** The nodes of the forces, to name the offending one in a later check. */
    final List<Node> forceNodes;

    EffortTable(double[] speeds, double[] forces, List<Node> forceNodes) {
        this.speeds = speeds;
        this.forces = forces;
        this.forceNodes = forceNodes;
    }

    /**
     * @param owner the object holding both lists
     * @param speedsField name of the speed list (strictly increasing, in {@link PhysicalRange#TABLE_SPEED_KMH})
     * @param forcesField name of the force list (in {@link PhysicalRange#TRACTIVE_EFFORT_N}, as long as the speeds)
     * @param speedUnit unit of the speeds, for messages
     * @param kmhPerSpeedUnit km/h in one unit of the speeds (1 for km/h, 3.6 for m/s)
     * @return the two lists as arrays, in the file's units
     */
    static EffortTable read(Node owner, String speedsField, String forcesField, String speedUnit,
            double kmhPerSpeedUnit) {
        List<Node> speeds = owner.get(speedsField).elements(1, PhysicalRange.MAX_TABLE_POINTS);
        List<Node> forces = owner.get(forcesField).elements(0, PhysicalRange.MAX_TABLE_POINTS);
        if (forces.size() != speeds.size()) {
            throw owner.get(forcesField).error("has %d values but %s has %d", forces.size(), speedsField,
                    speeds.size());
        }
        double[] v = new double[speeds.size()];
        double[] f = new double[speeds.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = speeds.get(i).within(PhysicalRange.TABLE_SPEED_KMH, kmhPerSpeedUnit, speedUnit);
            f[i] = forces.get(i).within(PhysicalRange.TRACTIVE_EFFORT_N);
            if (i > 0 && !(v[i] > v[i - 1])) {
                throw speeds.get(i).error("speeds must increase strictly: %s %s follows %s %s", v[i], speedUnit,
                        v[i - 1], speedUnit);
            }
        }
        return new EffortTable(v, f, forces);
    }

    /**
     * Refuses a table whose largest force exceeds the train's weight: no adhesion coefficient reaches 1.
     *
     * @param trainMassKg the train's loaded mass, kg
     */
    void notAboveWeight(double trainMassKg) {
        double weightN = trainMassKg * PhysicalConstants.STANDARD_GRAVITY;
        for (int i = 0; i < forces.length; i++) {
            if (forces[i] > weightN) {
                throw forceNodes.get(i).error("%s N exceeds the train's weight, %.0f N (%s t): no adhesion coefficient"
                        + " reaches 1", forces[i], weightN, trainMassKg / 1000.0);
            }
        }
    }
}
