package org.traindyn.dispatch;

import org.traindyn.kernel.Event;

/**
 * A train's part in the supervision at events ({@link Dispatcher#superviseAtEvents(double)}): when it is next looked
 * at, whether it asks every period of the watch or again at releases, and its place in the dispatcher's lists of
 * such trains ({@link SupervisionAtEvents}). One per train, made by its {@link MovementAuthority} once the train is
 * first supervised at events.
 */
final class LooksAtEvents {

    /**
     * How far short of the end of its authority a train planned against the motion of the train ahead is looked at,
     * m: before its head gets there.
     */
    static final double FOLLOWING_LOOK_M = 1.0;

    private final MovementAuthority authority;
    /** When the train next asks for authority. */
    private final Event supervision;
    /** True while the train asks to be looked at every period. */
    private boolean periodic;
    /** True while it waits for track a reservation holds and asks again at releases. */
    private boolean waitingForRelease;
    /** The retry round this train's last release was noted for. */
    long releasedInRound = -1;
    /** Whether the dispatcher's lists of periodic trains and of trains waiting for a release hold this one. */
    private boolean inPeriodicList;
    private boolean inReleaseList;

    /** @param authority the train's movement authority */
    LooksAtEvents(MovementAuthority authority) {
        this.authority = authority;
        // A subclass, not a lambda: one object less a train.
        this.supervision = new Event(authority.dispatcher().simulation()) {
            @Override
            protected void actions() {
                LooksAtEvents.this.authority.superviseAtEvent();
            }
        };
    }

    /** @return the train's movement authority */
    MovementAuthority authority() {
        return authority;
    }

    /**
     * Finds when the train must next be looked at: where its head reaches the approach distance short of the end of
     * its authority (when its plan holds until then); never while it waits for track that a reservation holds (a
     * release asks it again) or while its authority runs to where it needs; every period of the watch while its
     * authority ends at another train's moving reservation, while dispatching's order holds it short, or while it
     * runs faster than its cruise speed (its approach distance then shrinks as it slows).
     */
    void schedule() {
        RunningTrain running = authority.running();
        if (!running.isOnNetwork()) {
            stop();
            return;
        }
        Dispatcher dispatcher = authority.dispatcher();
        double now = dispatcher.time();
        double authorityM = authority.distanceM();
        boolean waitingForRoute = authority.isWaitingForRoute();
        boolean shortOfNeed = authorityM < running.neededUpToM() - MovementAuthority.EPS_M;
        boolean fixed = authority.endsAtFixedPlace();
        if (shortOfNeed && !fixed && authority.followsAhead() && !authority.isRefusedByGate()) {
            // Planned against the motion of the train ahead, planned again when that changes: looked at only before
            // its head reaches the end of what is reserved (what the train ahead releases is taken over at once).
            setPeriodic(false);
            setWaitingForRelease(false);
            schedule(running.timeAtHead(authorityM - FOLLOWING_LOOK_M), now);
            return;
        }
        boolean every = shortOfNeed && (!fixed || authority.isRefusedByGate()
                || running.speedAt(now) > running.cruiseSpeedMps());
        // Behind the moving reservation of the train ahead, a train whose plan needs nothing more of its authority for
        // a while (a run well clear of the train ahead) is looked at once more before that run ends, on the watch's
        // grid, not every period: the trains behind it and the sources bring its records up to now when they need.
        double quiet = every && !fixed ? quietUntilS(running, dispatcher, now) : Double.NaN;
        boolean isQuiet = !Double.isNaN(quiet);
        every = every && !isQuiet;
        setPeriodic(every);
        setWaitingForRelease(waitingForRoute && !every && !isQuiet);
        double t = isQuiet ? quiet
                : every || !shortOfNeed || waitingForRoute ? Double.POSITIVE_INFINITY
                // The request is made once the horizon lies more than EPS_M beyond the authority's end.
                : running.timeAtHead(authorityM - running.approachDistanceM() + 2 * MovementAuthority.EPS_M);
        schedule(t, now);
    }

    /** Schedules the look at a time (+∞: none). */
    private void schedule(double time, double now) {
        double t = time;
        if (t <= now && authority.lastAskedS() == now) {
            // Asked at this instant already and nothing more was needed (the approach point found to within
            // rounding): asked again a period on.
            t = now + authority.dispatcher().atEvents().watchPeriodS();
        }
        if (Double.isFinite(t)) {
            t = Math.max(t, now);
            // A look due no later is kept: early, it finds nothing to ask and sets the next (a train calculated every
            // period gets a new motion each period, and the heap would otherwise move its event each time).
            if (!(supervision.isScheduled() && supervision.time() <= t)) {
                supervision.rescheduleAtUnlessDue(t);
            }
        } else {
            supervision.cancel();
        }
    }

    /**
     * When a train behind a moving reservation whose plan needs no look for a while is next looked at: on the watch's
     * grid before its plan needs one, if that is more than a period away.
     *
     * @return the time, s, or NaN if it is looked at every period
     */
    private double quietUntilS(RunningTrain running, Dispatcher dispatcher, double now) {
        double until = running.planHoldsWithoutLookUntilS();
        double period = dispatcher.atEvents().watchPeriodS();
        if (!(until > now + period) || authority.isRefusedByGate() || running.speedAt(now) > running.cruiseSpeedMps()) {
            return Double.NaN;
        }
        double t = Math.floor(until / period) * period;
        return t > now + period ? t : Double.NaN;
    }

    /** The train left the network, or is not on it: no look, in no list. */
    void stop() {
        supervision.cancel();
        setPeriodic(false);
        setWaitingForRelease(false);
    }

    private void setWaitingForRelease(boolean waits) {
        waitingForRelease = waits;
        if (waits && !inReleaseList) {
            inReleaseList = true;
            authority.dispatcher().atEvents().addWaitingForRelease(this);
        }
    }

    /** @return true while the train waits for a release to ask again */
    boolean isWaitingForRelease() {
        return waitingForRelease;
    }

    private void setPeriodic(boolean every) {
        periodic = every;
        if (every && !inPeriodicList) {
            inPeriodicList = true;
            authority.dispatcher().atEvents().addPeriodic(this);
        }
    }

    /** @return true while the train asks to be looked at every period */
    boolean isPeriodic() {
        return periodic;
    }

    /**
     * Called by the dispatcher as it drops the train from its list of periodic trains (it no longer is one), or of
     * those waiting for a release: the lists keep a train until they next walk past it, so that leaving costs nothing.
     */
    void leftPeriodicList() {
        inPeriodicList = false;
    }

    void leftReleaseList() {
        inReleaseList = false;
    }

    /** Whether the last refusal named a train that released track in a retry round, or named nobody. */
    boolean refusedByOneThatReleasedIn(long round) {
        Interlocking il = authority.dispatcher().interlocking();
        DispatchedTrain train = authority.train();
        int n = il.blockerCount(train);
        if (n == 0) {
            return true;
        }
        for (int i = 0; i < n; i++) {
            DispatchedTrain b = il.blocker(train, i);
            MovementAuthority other = b == null ? null : b.getMovementAuthority();
            LooksAtEvents otherLooks = other == null ? null : other.looksIfAny();
            if (otherLooks != null && otherLooks.releasedInRound == round) {
                return true;
            }
        }
        return false;
    }
}
