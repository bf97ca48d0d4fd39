package org.traindyn.driving;

/**
 * The lowest braking curve ahead of each position for a set of fixed targets (the lower limits of a
 * train's way): the speed at which the train must start braking for one of them. Braking curves of
 * one train never cross, so at each position the envelope is the curve of the nearest target ahead
 * that is not already covered by a further one. Keeps a cursor: not thread-safe.
 */
final class BrakingEnvelope {

    private final BrakingCurve[] curves;
    private int cursor;

    /**
     * @param relevant the curves that govern somewhere, in order of their targets' positions; each must be
     *                 known back to the previous one's target (or to the start of the line)
     */
    BrakingEnvelope(BrakingCurve[] relevant) {
        this.curves = relevant;
    }

    /**
     * Moves to the curve governing a position: that of the first relevant target beyond it. Steps
     * end at every target, so the curve holds for the whole next step.
     *
     * @param positionM head position at the start of a step, m
     * @return the governing curve, or null if no target lies ahead
     */
    BrakingCurve advanceTo(double positionM) {
        while (cursor > 0 && curves[cursor - 1].targetM() > positionM) {
            cursor--;
        }
        while (cursor < curves.length && curves[cursor].targetM() <= positionM) {
            cursor++;
        }
        return cursor < curves.length ? curves[cursor] : null;
    }

    /**
     * The governing curve's speed (the one chosen by the last {@link #advanceTo}).
     *
     * @param positionM head position, m
     * @return the speed at which braking must begin there, m/s (+∞ with no target ahead)
     */
    double speedAt(double positionM) {
        return cursor < curves.length ? curves[cursor].speedAt(positionM) : Double.POSITIVE_INFINITY;
    }
}
