package org.traindyn.network;

/**
 * Which trains a track of a passing place or station is meant for, when dispatching chooses among its tracks: the
 * main track for trains that run through, a platform track for trains that stop there.
 */
public enum TrackUse {
    /** Preferred for trains that run through the place without stopping (a loop's main track). */
    THROUGH,
    /** Preferred for trains that stop at the place; trains running through take it last (a platform track). */
    STOPPING
}
