package org.traindyn.dispatch;

import java.util.ArrayList;
import java.util.List;
import org.traindyn.kernel.Simulation;
import org.traindyn.kernel.TimeoutEvent;

/**
 * The dispatcher's side of the supervision at events ({@link Dispatcher#superviseAtEvents(double)}): the trains to be
 * looked at every period of the watch, those waiting for a release, the retry rounds after releases and the deadlock
 * search once a standing train is refused again. Each train finds its own next look
 * ({@link MovementAuthority#scheduleSupervision()}); this keeps what is shared between them. One per dispatcher.
 */
final class SupervisionAtEvents {

    private final Simulation simulation;
    /** The period of the watch, s. */
    private final double watchPeriodS;
    /** The trains that ask to be looked at every period, in the order they asked (a train leaves when walked past). */
    private final List<LooksAtEvents> periodic = new ArrayList<>();
    private LooksAtEvents[] periodicRound = new LooksAtEvents[16];
    /** The trains that wait for a release to ask again, in the order they began to wait (left as walked past). */
    private final List<LooksAtEvents> waitingForRelease = new ArrayList<>();
    private LooksAtEvents[] retryRoundTrains = new LooksAtEvents[16];
    /** Lets waiting trains ask again once the event that released track is over. */
    private final TimeoutEvent retryRound;
    /** The trains that released track since the last retry round, each once. */
    private final List<MovementAuthority> releasers = new ArrayList<>();
    /** The number of the retry round the releases now are noted for. */
    private long retryRoundNumber;
    /** Looks for a deadlock once the event in which a train stood refused is over. */
    private final TimeoutEvent deadlockCheck;

    /**
     * @param simulation the simulation whose events it uses
     * @param watchPeriodS the period of the watch, s
     * @param deadlockSearch the dispatcher's search for a deadlock, and its report
     */
    SupervisionAtEvents(Simulation simulation, double watchPeriodS, Runnable deadlockSearch) {
        this.simulation = simulation;
        this.watchPeriodS = watchPeriodS;
        this.retryRound = new TimeoutEvent(simulation, this::retryReleased);
        this.deadlockCheck = new TimeoutEvent(simulation, deadlockSearch);
    }

    /** @return the period of the watch, s */
    double watchPeriodS() {
        return watchPeriodS;
    }

    /**
     * The watch's look at the periodic trains: their records first, then each one's authority, as the cyclic
     * supervision does for all.
     */
    void lookAtPeriodicTrains() {
        compact(periodic, true);
        int n = periodic.size();
        if (periodicRound.length < n) {
            periodicRound = new LooksAtEvents[Math.max(n, 2 * periodicRound.length)];
        }
        periodic.toArray(periodicRound);
        for (int i = 0; i < n; i++) {
            periodicRound[i].authority().updateOccupancy();
            periodicRound[i].authority().releaseBehindRear();
        }
        for (int i = 0; i < n; i++) {
            LooksAtEvents l = periodicRound[i];
            periodicRound[i] = null;
            if (l.authority().isOnNetwork() && l.isPeriodic()) {
                l.authority().superviseAtEvent();
            }
        }
    }

    /** A train waits for a release to ask again; kept until a retry round finds it no longer does. */
    void addWaitingForRelease(LooksAtEvents a) {
        waitingForRelease.add(a);
    }

    /** A train asks to be looked at every period of the watch; kept until the watch finds it no longer does. */
    void addPeriodic(LooksAtEvents a) {
        periodic.add(a);
    }

    /** Drops from a list of trains those no longer in it by their own flag, keeping the order of the others. */
    private static void compact(List<LooksAtEvents> list, boolean periodicList) {
        int k = 0;
        for (int i = 0; i < list.size(); i++) {
            LooksAtEvents a = list.get(i);
            boolean stays = a.authority().isOnNetwork() && (periodicList ? a.isPeriodic() : a.isWaitingForRelease());
            if (stays) {
                list.set(k++, a);
            } else if (periodicList) {
                a.leftPeriodicList();
            } else {
                a.leftReleaseList();
            }
        }
        list.subList(k, list.size()).clear();
    }

    /**
     * A train released track at an event: once the event is over, the trains waiting for what it held ask again
     * (those whose refusal named nobody ask at every release).
     */
    void released(MovementAuthority releaser) {
        if (waitingForRelease.isEmpty()) {
            // Nobody waits for a release: nobody to ask again (the periodic trains are asked every period anyway).
            return;
        }
        if (!retryRound.isScheduled()) {
            retryRound.scheduleAt(simulation.time());
        }
        LooksAtEvents looks = releaser.looks();
        if (looks.releasedInRound != retryRoundNumber) {
            looks.releasedInRound = retryRoundNumber;
            releasers.add(releaser);
        }
    }

    /** The retry round: the waiting trains that a release may let on ask again. */
    private void retryReleased() {
        while (!releasers.isEmpty()) {
            // The releases noted so far are this round's; those its retries make are the next one's.
            long round = retryRoundNumber++;
            releasers.clear();
            // Only the trains waiting for a release (a train looked at every period is not asked in between, as on
            // the cyclic way), in the order they began to wait.
            compact(waitingForRelease, false);
            int n = waitingForRelease.size();
            if (retryRoundTrains.length < n) {
                retryRoundTrains = new LooksAtEvents[Math.max(n, 2 * retryRoundTrains.length)];
            }
            waitingForRelease.toArray(retryRoundTrains);
            for (int i = 0; i < n; i++) {
                LooksAtEvents a = retryRoundTrains[i];
                retryRoundTrains[i] = null;
                if (a.isWaitingForRelease() && a.refusedByOneThatReleasedIn(round)) {
                    a.authority().retry();
                }
            }
        }
    }

    /** A train stands waiting, refused again: the deadlock search runs once the event is over. */
    void standsWaiting() {
        if (!deadlockCheck.isScheduled()) {
            deadlockCheck.scheduleAt(simulation.time());
        }
    }
}
