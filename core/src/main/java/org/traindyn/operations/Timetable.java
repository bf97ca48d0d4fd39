package org.traindyn.operations;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;

/**
 * A timetable on an infrastructure: the trains with their planned paths, the perturbations that give
 * them primary delays, and the settings of the runs (calculation period, trajectory sampling, the latest
 * end, the default seed). Immutable.
 */
public final class Timetable {

    private final String name;
    private final Infrastructure infrastructure;
    private final List<TimetableTrain> trains;
    private final Perturbation entryDelay;
    private final Perturbation dwellExtension;
    private final double calculationPeriodS;
    private final double trajectoryPeriodS;
    private final double endS;
    private final long seed;

    /**
     * Creates a timetable.
     *
     * @param name a name for reports
     * @param infrastructure the network it runs on
     * @param trains its trains, with different ids
     * @param entryDelay the entry delays, or null for none
     * @param dwellExtension the dwell extensions, or null for none
     * @param calculationPeriodS period of {@code calculateSpeeds}, s
     * @param trajectoryPeriodS time between two trajectory samples, s (a multiple of the calculation period)
     * @param endS the latest model time a run goes on to, s
     * @param seed the seed of the first replication when none is given
     */
    public Timetable(String name, Infrastructure infrastructure, List<TimetableTrain> trains, Perturbation entryDelay,
                     Perturbation dwellExtension, double calculationPeriodS, double trajectoryPeriodS, double endS,
                     long seed) {
        this.name = Objects.requireNonNull(name, "name");
        this.infrastructure = Objects.requireNonNull(infrastructure, "infrastructure");
        this.trains = Collections.unmodifiableList(new ArrayList<>(trains));
        this.entryDelay = entryDelay;
        this.dwellExtension = dwellExtension;
        if (!(calculationPeriodS > 0.0) || !(trajectoryPeriodS >= calculationPeriodS)) {
            throw new IllegalArgumentException("the trajectory period must be at least the calculation period");
        }
        this.calculationPeriodS = calculationPeriodS;
        this.trajectoryPeriodS = trajectoryPeriodS;
        this.endS = endS;
        this.seed = seed;
    }

    /** @return the name */
    public String name() {
        return name;
    }

    /** @return the network it runs on */
    public Infrastructure infrastructure() {
        return infrastructure;
    }

    /** @return the trains, in the order given */
    public List<TimetableTrain> trains() {
        return trains;
    }

    /** @return the entry delays, or null */
    public Perturbation entryDelay() {
        return entryDelay;
    }

    /** @return the dwell extensions, or null */
    public Perturbation dwellExtension() {
        return dwellExtension;
    }

    /** @return the period of the speed calculation, s */
    public double calculationPeriodS() {
        return calculationPeriodS;
    }

    /** @return the time between trajectory samples, s */
    public double trajectoryPeriodS() {
        return trajectoryPeriodS;
    }

    /** @return the latest model time of a run, s */
    public double endS() {
        return endS;
    }

    /** @return the default seed */
    public long seed() {
        return seed;
    }

    /**
     * The same timetable with other trains (for a train run alone, or a sub-timetable).
     *
     * @param others the trains
     * @param withPerturbations false to drop the perturbations
     * @return the copy
     */
    public Timetable withTrains(List<TimetableTrain> others, boolean withPerturbations) {
        return new Timetable(name, infrastructure, others, withPerturbations ? entryDelay : null,
                withPerturbations ? dwellExtension : null, calculationPeriodS, trajectoryPeriodS, endS, seed);
    }
}
