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

    /** @return the governing curve (the one chosen by the last {@link #advanceTo}), or null if no target lies ahead */
    BrakingCurve current() {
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

    /**
     * The first lower limit between a position and a stop that a constant deceleration from there would
     * pass above its target speed. Such a line (the last piece to a stop) brakes no harder than the brakes
     * anywhere, so it can cross the curve of a limit ahead; it stays below that curve all the way if it is
     * below it at its target.
     *
     * @param positionM head position, m (after {@link #advanceTo} there)
     * @param speedMps speed there, m/s
     * @param decelerationMps2 the constant deceleration, m/s²
     * @param stopM where the line ends at rest, m
     * @return the curve of that limit, or null if the line keeps below every one
     */
    BrakingCurve crossedBy(double positionM, double speedMps, double decelerationMps2, double stopM) {
        for (int i = cursor; i < curves.length && curves[i].targetM() < stopM; i++) {
            double w = curves[i].targetSpeedMps();
            double e = speedMps * speedMps - 2.0 * decelerationMps2 * (curves[i].targetM() - positionM);
            if (e > w * w * (1.0 + 1e-12)) {
                return curves[i];
            }
        }
        return null;
    }
}
