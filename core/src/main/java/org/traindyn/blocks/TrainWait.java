package org.traindyn.blocks;

import java.util.ArrayList;
import java.util.List;
import org.traindyn.RailModel;
import org.traindyn.Train;

/**
 * Holds trains, standing where their last move left them, until the model lets one go on with
 * {@link #continueTrain(Train)} (e.g. when a signal clears or a crew is ready).
 *
 * @param <T> the kind of train
 */
public final class TrainWait<T extends Train> extends TrainBlock<T> {

    private final List<T> waiting = new ArrayList<>();

    /**
     * @param model the rail model
     * @param name the block's name
     */
    public TrainWait(RailModel model, String name) {
        super(model, name);
    }

    /** {@inheritDoc} */
    @Override
    public void take(T train) {
        waiting.add(train);
    }

    /**
     * Lets a waiting train go on to the next block.
     *
     * @param train a train waiting here
     * @throws IllegalArgumentException if it is not waiting here
     */
    public void continueTrain(T train) {
        if (!waiting.remove(train)) {
            throw new IllegalArgumentException(train + " is not waiting in " + this);
        }
        passOn(train);
    }

    /** @return the trains waiting here, first come first */
    public List<T> waiting() {
        return List.copyOf(waiting);
    }
}
