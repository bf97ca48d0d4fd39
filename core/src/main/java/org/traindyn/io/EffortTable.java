package org.traindyn.io;

import java.util.List;

/** Reads a tractive-effort table given as two parallel lists, checking lengths and order with field paths. */
final class EffortTable {

    final double[] speeds;
    final double[] forces;

    private EffortTable(double[] speeds, double[] forces) {
        this.speeds = speeds;
        this.forces = forces;
    }

    /**
     * @param owner the object holding both lists
     * @param speedsField name of the speed list (strictly increasing, not negative)
     * @param forcesField name of the force list (not negative, as long as the speeds)
     * @param speedUnit unit of the speeds, for messages
     * @return the two lists as arrays, in the file's units
     */
    static EffortTable read(Node owner, String speedsField, String forcesField, String speedUnit) {
        List<Node> speeds = owner.get(speedsField).elements(1);
        List<Node> forces = owner.get(forcesField).elements();
        if (forces.size() != speeds.size()) {
            throw owner.get(forcesField).error("has %d values but %s has %d", forces.size(), speedsField,
                    speeds.size());
        }
        double[] v = new double[speeds.size()];
        double[] f = new double[speeds.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = speeds.get(i).notNegative();
            f[i] = forces.get(i).notNegative();
            if (i > 0 && !(v[i] > v[i - 1])) {
                throw speeds.get(i).error("speeds must increase strictly: %s %s follows %s %s", v[i], speedUnit,
                        v[i - 1], speedUnit);
            }
        }
        return new EffortTable(v, f);
    }
}
