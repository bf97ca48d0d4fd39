package org.traindyn.blocks;

import java.util.Locale;
import java.util.Objects;
import java.util.function.ToDoubleFunction;
import org.traindyn.RailModel;
import org.traindyn.Train;

/**
 * Holds each train for a time (a dwell at a platform), then passes it to the next block. The
 * train stands where its last move left it.
 *
 * @param <T> the kind of train
 */
public final class TrainDelay<T extends Train> extends TrainBlock<T> {

    private final ToDoubleFunction<? super T> delayS;
    private int inside;

    /**
     * @param model the rail model
     * @param name the block's name
     * @param seconds the dwell, s, &gt;= 0
     */
    public TrainDelay(RailModel model, String name, double seconds) {
        this(model, name, t -> seconds);
    }

    /**
     * @param model the rail model
     * @param name the block's name
     * @param seconds each train's dwell, s, &gt;= 0
     */
    public TrainDelay(RailModel model, String name, ToDoubleFunction<? super T> seconds) {
        super(model, name);
        this.delayS = Objects.requireNonNull(seconds, "delay");
    }

    /** {@inheritDoc} */
    @Override
    public void take(T train) {
        double d = delayS.applyAsDouble(train);
        if (!(d >= 0.0) || Double.isInfinite(d)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s: delay of %s must be finite and >= 0 s, was %s", this, train, d));
        }
        inside++;
        model().simulation().schedule(d, () -> {
            inside--;
            passOn(train);
        });
    }

    /** @return trains being held now */
    public int inside() {
        return inside;
    }
}
