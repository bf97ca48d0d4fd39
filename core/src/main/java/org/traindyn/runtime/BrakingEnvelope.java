package org.traindyn.runtime;

import java.util.ArrayList;
import java.util.List;

/**
 * The lowest braking curve ahead of each position of one leg of a run (from a start to the next
 * stop): the speed at which the train must start braking for a lower limit or the stop. Braking
 * curves of one train never cross, so at each position the envelope is the curve of the nearest
 * target that is not already covered by a further one.
 */
final class BrakingEnvelope {

    private final BrakingCurve[] curves;
    private int cursor;

    private BrakingEnvelope(BrakingCurve[] curves) {
        this.curves = curves;
    }

    /**
     * @param targets candidate targets, in order of position; the last is the leg's stop
     * @return the envelope with the targets that matter
     */
    static BrakingEnvelope of(List<BrakingCurve> targets) {
        List<BrakingCurve> relevant = new ArrayList<>();
        BrakingCurve governing = null;
        for (int i = targets.size() - 1; i >= 0; i--) {
            BrakingCurve c = targets.get(i);
            if (governing == null || governing.speedAt(c.targetM) > c.targetSpeedMps) {
                relevant.add(0, c);
                governing = c;
            }
        }
        return new BrakingEnvelope(relevant.toArray(new BrakingCurve[0]));
    }

    /**
     * Moves to the curve governing a position; positions must not decrease between calls. The
     * caller ends its steps at every target, so the curve holds for the whole next step.
     *
     * @param positionM head position at the start of a step, m
     * @return the governing curve
     */
    BrakingCurve advanceTo(double positionM) {
        while (cursor + 1 < curves.length && curves[cursor].targetM <= positionM) {
            cursor++;
        }
        return curves[cursor];
    }

    /**
     * The governing curve's speed (the one chosen by the last {@link #advanceTo}).
     *
     * @param positionM head position, m
     * @return the speed at which braking must begin there, m/s
     */
    double speedAt(double positionM) {
        BrakingCurve c = curves[cursor];
        return positionM >= c.targetM ? c.targetSpeedMps : c.speedAt(positionM);
    }
}
