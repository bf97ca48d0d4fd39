package org.traindyn.blocks;

import java.util.Objects;
import org.traindyn.RailModel;
import org.traindyn.Train;

/**
 * A step of a train flow: a train enters with {@link #take(Train)} and, once done here, goes on to
 * the block connected after this one.
 *
 * @param <T> the kind of train
 */
public abstract class TrainBlock<T extends Train> {

    private final RailModel model;
    private final String name;
    private TrainBlock<? super T> next;

    /**
     * @param model the rail model
     * @param name the block's name, for messages
     */
    protected TrainBlock(RailModel model, String name) {
        this.model = Objects.requireNonNull(model, "model");
        this.name = Objects.requireNonNull(name, "name");
    }

    /**
     * Connects the block trains go to after this one.
     *
     * @param nextBlock the next block
     * @param <B> its type
     * @return {@code nextBlock}, to chain {@code a.connect(b).connect(c)}
     */
    public <B extends TrainBlock<? super T>> B connect(B nextBlock) {
        this.next = Objects.requireNonNull(nextBlock, "next block");
        return nextBlock;
    }

    /**
     * A train enters this block.
     *
     * @param train the train
     */
    public abstract void take(T train);

    /** @return the rail model */
    public RailModel model() {
        return model;
    }

    /** @return the name */
    public String name() {
        return name;
    }

    /**
     * Hands a train to the next block.
     *
     * @param train the train
     * @throws IllegalStateException if nothing is connected after this block
     */
    protected void passOn(T train) {
        if (next == null) {
            throw new IllegalStateException(this + " has no block connected after it: " + train
                    + " cannot leave it (call connect)");
        }
        next.take(train);
    }

    @Override
    public String toString() {
        return getClass().getSimpleName() + " '" + name + "'";
    }
}
