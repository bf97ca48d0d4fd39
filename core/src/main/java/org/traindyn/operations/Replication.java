package org.traindyn.operations;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * One replication of a timetable: its seed, what each train did, a deadlock, a train that could not obey or a failure
 * if one stopped it. Immutable.
 */
public final class Replication {

    private final long seed;
    private final List<TrainLog> trains;
    private final String deadlock;
    private final String cannotObey;
    private final String failure;
    private final double endS;
    private final double runTimeS;

    Replication(long seed, List<TrainLog> trains, String deadlock, String cannotObey, String failure, double endS,
                double runTimeS) {
        this.seed = seed;
        this.trains = Collections.unmodifiableList(new ArrayList<>(trains));
        this.deadlock = deadlock;
        this.cannotObey = cannotObey;
        this.failure = failure;
        this.endS = endS;
        this.runTimeS = runTimeS;
    }

    /**
     * A replication rebuilt from its parts: for one run in another process, whose record comes back as plain
     * values.
     *
     * @param seed the seed it ran with
     * @param trains each train's log, in timetable order
     * @param deadlock the deadlock that stopped it, or null
     * @param failure the error that stopped it, or null
     * @param endS the model time it ended at, s
     * @param runTimeS the wall-clock time it took, s
     * @return the replication
     */
    public static Replication of(long seed, List<TrainLog> trains, String deadlock, String failure, double endS,
                                 double runTimeS) {
        return new Replication(seed, trains, deadlock, null, failure, endS, runTimeS);
    }

    /**
     * A replication rebuilt from its parts, a train that could not obey included.
     *
     * @param seed the seed it ran with
     * @param trains each train's log, in timetable order
     * @param deadlock the deadlock that stopped it, or null
     * @param cannotObey the train that could not obey the physics and stopped it
     *                   ({@link org.traindyn.host.TrainCannotObeyException}'s message), or null
     * @param failure the error that stopped it, or null
     * @param endS the model time it ended at, s
     * @param runTimeS the wall-clock time it took, s
     * @return the replication
     */
    public static Replication of(long seed, List<TrainLog> trains, String deadlock, String cannotObey, String failure,
                                 double endS, double runTimeS) {
        return new Replication(seed, trains, deadlock, cannotObey, failure, endS, runTimeS);
    }

    /** @return the seed of its perturbations and simulation */
    public long seed() {
        return seed;
    }

    /** @return each train's log, in timetable order */
    public List<TrainLog> trains() {
        return trains;
    }

    /** @return the deadlock that stopped it (trains and tracks named), or null */
    public String deadlock() {
        return deadlock;
    }

    /**
     * @return the train that stopped it because the physics does not let it do what it is told (a stall, brakes
     *     weaker than the fall: {@link org.traindyn.host.TrainCannotObeyException}'s message), or null
     */
    public String cannotObey() {
        return cannotObey;
    }

    /**
     * @return the error that stopped it (the simulation reports what it cannot do, a collision for one, rather than
     *     go on), or null
     */
    public String failure() {
        return failure;
    }

    /** @return whether it ran to its end: no deadlock, no train that could not obey, no failure */
    public boolean complete() {
        return deadlock == null && cannotObey == null && failure == null;
    }

    /** @return the model time it ended at, s */
    public double endS() {
        return endS;
    }

    /** @return the wall-clock time it took, s (not part of any output that must repeat) */
    public double runTimeS() {
        return runTimeS;
    }

    /** @return every event of every train, in timetable order */
    public List<TimetableEvent> events() {
        List<TimetableEvent> out = new ArrayList<>();
        for (TrainLog t : trains) {
            out.addAll(t.events());
        }
        return out;
    }

    /**
     * The log of one train.
     *
     * @param trainId its id
     * @return the log
     * @throws IllegalArgumentException if there is no such train
     */
    public TrainLog train(String trainId) {
        for (TrainLog t : trains) {
            if (t.train().id().equals(trainId)) {
                return t;
            }
        }
        throw new IllegalArgumentException("no train '" + trainId + "' in this replication");
    }
}
