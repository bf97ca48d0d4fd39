package org.traindyn.examples.passingloop;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/** What a passing-loop run produced: the trains' records, the pictures and the counts. */
public final class PassingLoopResult {

    private final LoopScenario scenario;
    private final List<LoopTrainRecord> trains;
    private final List<LoopSnapshot> snapshots;
    private final List<Crossing> crossings;
    private final long entered;
    private final long left;
    private final int onNetworkAtEnd;
    private final long collisions;
    private final long calculations;

    PassingLoopResult(LoopScenario scenario, List<LoopTrainRecord> trains, List<LoopSnapshot> snapshots, long entered,
                      long left, int onNetworkAtEnd, long collisions, long calculations) {
        this.scenario = scenario;
        this.trains = Collections.unmodifiableList(new ArrayList<>(trains));
        this.snapshots = Collections.unmodifiableList(new ArrayList<>(snapshots));
        this.crossings = Collections.unmodifiableList(Crossing.find(trains));
        this.entered = entered;
        this.left = left;
        this.onNetworkAtEnd = onNetworkAtEnd;
        this.collisions = collisions;
        this.calculations = calculations;
    }

    /** @return the settings */
    public LoopScenario scenario() {
        return scenario;
    }

    /** @return every train planned, in order of planned departure (E1, W1, E2, …) */
    public List<LoopTrainRecord> trains() {
        return trains;
    }

    /** @return the pictures taken during crossings, in time order */
    public List<LoopSnapshot> snapshots() {
        return snapshots;
    }

    /** @return every place where an eastbound and a westbound train passed each other, in time order */
    public List<Crossing> crossings() {
        return crossings;
    }

    /** @return trains that entered the network */
    public long entered() {
        return entered;
    }

    /** @return trains that left it at the far end */
    public long left() {
        return left;
    }

    /** @return trains still on the network when the run ended */
    public int onNetworkAtEnd() {
        return onNetworkAtEnd;
    }

    /** @return overlaps between trains found, summed over all calculations */
    public long collisions() {
        return collisions;
    }

    /** @return calculations done */
    public long calculations() {
        return calculations;
    }
}
