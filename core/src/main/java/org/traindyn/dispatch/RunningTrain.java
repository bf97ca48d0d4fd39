package org.traindyn.dispatch;

import org.traindyn.network.TrackRoute;

/**
 * What a train's {@link MovementAuthority} reads of its motion and tells it back: where its head is along its
 * route at a time, when it gets somewhere, how far ahead it needs track, and the supervision's verdicts. The
 * train implements it privately (it is the engine's side of the train, not part of the train's own API).
 * Distances along the train's route, m; times, model time, s.
 */
public interface RunningTrain {

    /** @return true between the train's entering the network and its leaving it */
    boolean isOnNetwork();

    /** @return the route it runs on (it includes the tracks under its tail) */
    TrackRoute route();

    /** @return its length, m */
    double lengthM();

    /**
     * @param timeS a time, s (now or later)
     * @return the head's route distance then, m
     */
    double headAt(double timeS);

    /**
     * @param timeS a time, s (now or later)
     * @return the speed then, m/s, not negative
     */
    double speedAt(double timeS);

    /**
     * @param routeDistanceM a route distance ahead of the head, m
     * @return when the head gets there as the train now moves, s (+∞ if it never does)
     */
    double timeAtHead(double routeDistanceM);

    /**
     * Until when the train's present plan needs no look at its authority (its run to then does not depend on more of
     * it: a follower's run well clear of the train ahead, planned again at its end), s; now if it needs one.
     *
     * @return the time, s
     */
    double planHoldsWithoutLookUntilS();

    /** @return the route distance up to which the train needs track: where its move stops it, or its route's end, m */
    double neededUpToM();

    /** @return how far ahead of its head the train asks for its route, m: more than it needs to brake for it */
    double approachDistanceM();

    /** @return the speed its present move runs at where nothing holds it back, m/s (line limits aside) */
    double cruiseSpeedMps();

    /** @return true while a move that runs on past its target (without stopping there) is under way */
    boolean runsOn();

    /**
     * The cyclic supervision has brought the train's authority up to date (the train then plans or re-plans).
     *
     * @param authorityGrew true if the authority grew
     */
    void supervised(boolean authorityGrew);

    /** The train was waiting for a route, and other trains' releases let its authority grow. */
    void authorityGrewOnRetry();

    /**
     * Dispatching gave the train another track of a passing place ahead (its route was found automatically): the train
     * runs on the new route from now on. It is the same route up to beyond the train's authority, with the same
     * start mark; its end mark (the target) has moved by the difference in length.
     *
     * @param route the new route
     */
    void rerouted(TrackRoute route);

    /**
     * The train ahead that this one follows by its motion ({@link MovementAuthority#followAhead}) has been given a
     * new motion: what this train's plan was checked against no longer holds. Called at once, at the instant of the
     * change; a train that follows nobody so is never told (the default does nothing).
     */
    default void trainAheadChangedMotion() {
    }

    /**
     * Where the head will be by the train's motion as it is now, beyond the end of its route where it runs on there
     * (the next block takes it over); else as {@link #headAt}.
     *
     * @param timeS a model time, s
     * @return route distance, m
     */
    /**
     * The deceleration the train's brakes give at rest on level track: what a train entering ahead of it on moving
     * block counts on for it to stop short.
     *
     * @return m/s², &gt; 0
     */
    double brakingDecelerationMps2();

    default double plannedHeadAt(double timeS) {
        return headAt(timeS);
    }

    /**
     * Whether the speed never falls between two times by the train's motion as it is now, counting the stop at the
     * end of its route where it does not run on there ({@link #plannedHeadAt}).
     *
     * @param fromS a model time, s
     * @param toS a later one, s
     * @return true if so; false if it may fall, or is not known (the default)
     */
    default boolean speedsUpOrHoldsBetween(double fromS, double toS) {
        return false;
    }
}
