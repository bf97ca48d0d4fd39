package org.traindyn.operations;

import java.util.Objects;
import java.util.Set;

/**
 * One kind of primary delay: a share of the trains (or of their stops) gets a delay drawn from a
 * distribution, optionally only trains of some types or stops at some stations. Immutable.
 */
public final class Perturbation {

    private final double share;
    private final DelayDistribution distribution;
    private final Set<String> trainTypes;
    private final Set<String> stations;

    /**
     * Creates a perturbation.
     *
     * @param share the probability that a train (an entry) or a stop (a dwell) is perturbed, 0 – 1
     * @param distribution the delay when it is
     * @param trainTypes the train types it applies to; empty for all
     * @param stations the stations it applies to (dwell extensions); empty for all
     */
    public Perturbation(double share, DelayDistribution distribution, Set<String> trainTypes, Set<String> stations) {
        if (!(share >= 0.0 && share <= 1.0)) {
            throw new IllegalArgumentException("share must lie between 0 and 1, was " + share);
        }
        this.share = share;
        this.distribution = Objects.requireNonNull(distribution, "distribution");
        this.trainTypes = Set.copyOf(trainTypes);
        this.stations = Set.copyOf(stations);
    }

    /** @return the probability of being perturbed */
    public double share() {
        return share;
    }

    /** @return the delay distribution */
    public DelayDistribution distribution() {
        return distribution;
    }

    /**
     * @param trainType a train type's id
     * @param stationId a station's id, or null for an entry
     * @return whether this perturbation may hit there
     */
    public boolean appliesTo(String trainType, String stationId) {
        return (trainTypes.isEmpty() || trainTypes.contains(trainType))
                && (stationId == null || stations.isEmpty() || stations.contains(stationId));
    }
}
