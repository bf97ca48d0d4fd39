package org.traindyn.blocks;

import java.util.Objects;
import java.util.function.Consumer;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainDynamics;

/**
 * Takes trains off the network. <em>On enter</em> runs first (the paper calls
 * {@code TrainDynamics.getInstance().removeTrain(train)} there); a DynTrain still registered after
 * it is removed from the dynamics here, so no train is moved once gone. Then its tracks are released.
 *
 * @param <T> the kind of train
 */
public final class TrainDispose<T extends Train> extends TrainBlock<T> {

    private Consumer<? super T> onEnter = t -> { };
    private long disposed;

    /**
     * @param model the rail model
     * @param name the block's name
     */
    public TrainDispose(RailModel model, String name) {
        super(model, name);
    }

    /**
     * @param callback runs when a train enters, while it is still on the network
     * @return this
     */
    public TrainDispose<T> onEnter(Consumer<? super T> callback) {
        this.onEnter = Objects.requireNonNull(callback, "on enter");
        return this;
    }

    /** {@inheritDoc} */
    @Override
    public void take(T train) {
        onEnter.accept(train);
        if (train instanceof DynTrain) {
            TrainDynamics td = model().simulation().attachment(TrainDynamics.class, TrainDynamics::new);
            if (td.contains((DynTrain) train)) {
                td.removeTrain((DynTrain) train);
            }
        }
        train.leave();
        disposed++;
    }

    /** @return trains disposed of so far */
    public long disposed() {
        return disposed;
    }

    /** Not supported: a dispose is the end of a flow. */
    @Override
    public <B extends TrainBlock<? super T>> B connect(B nextBlock) {
        throw new UnsupportedOperationException(this + " is the end of a flow; nothing can follow it");
    }
}
