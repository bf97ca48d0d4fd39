package org.traindyn.network;

/**
 * The records that the occupancy and the interlocking hold of one object (a train, a track), kept with the object so
 * that they are found without a lookup by identity: a train asks for its own several times a second, and among
 * thousands of trains and tracks the lookups of a hash table were a tenth of a simulation's time. A cache: a
 * registry whose entry is not here looks it up as before, and puts it here again. Holds the entries of two
 * registries (one simulation's occupancy and interlocking); a third (a network reused by the next replication)
 * takes the place of the oldest. Not thread-safe, as the registries.
 */
public final class RecordSlots {

    private static final int SIZE = 2;

    private final Object[] registries = new Object[SIZE];
    private final Object[] records = new Object[SIZE];
    private int next;

    /** Empty slots, for an object to keep (see {@link RecordKeeper}). */
    public RecordSlots() {
    }

    /** @return the record a registry keeps here, or null */
    Object get(Object registry) {
        if (registries[0] == registry) {
            return records[0];
        }
        return registries[1] == registry ? records[1] : null;
    }

    void put(Object registry, Object record) {
        for (int i = 0; i < SIZE; i++) {
            if (registries[i] == registry) {
                records[i] = record;
                return;
            }
        }
        registries[next] = registry;
        records[next] = record;
        next = (next + 1) % SIZE;
    }

    void remove(Object registry) {
        for (int i = 0; i < SIZE; i++) {
            if (registries[i] == registry) {
                registries[i] = null;
                records[i] = null;
            }
        }
    }

    /** @return the slots an object keeps: a keeper's, a track's, or null */
    static RecordSlots of(Object owner) {
        if (owner instanceof RecordKeeper) {
            return ((RecordKeeper) owner).networkRecords();
        }
        return owner instanceof RailwayTrack ? ((RailwayTrack) owner).recordSlots() : null;
    }
}
