package org.traindyn.dispatch;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.function.Consumer;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackRoute;

/**
 * The dispatching of one simulation: who occupies which track, the route reservations, the trains' movement
 * authorities, the cyclic supervision that keeps them up to date, and the search for deadlocks after each.
 * The rail model of the simulation makes one and runs its {@link #supervise()} on a cyclic event.
 */
public final class Dispatcher {

    private final Simulation simulation;
    private final RailwayNetwork network;
    private final NetworkOccupancy occupancy;
    private final Interlocking interlocking;
    private final DeadlockSearch deadlocks;
    private final Disposition disposition;
    /** The trains behind a train entering that planned through where it enters (see MovementAuthority#enter). */
    final List<MovementAuthority> behindOnEntry = new java.util.ArrayList<>(2);
    /** The trains recorded on the track a train enters on (see MovementAuthority#enter). */
    final List<DispatchedTrain> onEntryTrack = new java.util.ArrayList<>(4);
    /** The tracks behind an entry that {@link MovementAuthority#enter} looks at, reused. */
    final List<RailwayTrack> tracksBehindEntry = new java.util.ArrayList<>(4);
    /** The trains on the network, in the order they entered: the rail model's own list, read here. */
    private final List<? extends DispatchedTrain> trains;
    private Consumer<Deadlock> deadlockHandler = d -> {
        throw new DeadlockException(d);
    };
    private boolean retrying;
    private boolean retryAgain;
    /** The trains of the supervision under way. */
    private DispatchedTrain[] round = new DispatchedTrain[16];
    private final List<Runnable> supervisionHooks = new ArrayList<>();
    private double safetyMarginM;
    /** The supervision at events ({@link #superviseAtEvents(double)}), or null while it is cyclic. */
    private SupervisionAtEvents atEvents;
    private long looks;

    /**
     * @param simulation the simulation whose clock and events the dispatching uses
     * @param network the network
     * @param trains the trains on the network in the order they entered (a live list, kept by the caller)
     * @param safetyMarginM the distance trains keep to the tail of the train ahead, m, &gt;= 0
     */
    public Dispatcher(Simulation simulation, RailwayNetwork network, List<? extends DispatchedTrain> trains,
                      double safetyMarginM) {
        this.simulation = Objects.requireNonNull(simulation, "simulation");
        this.network = Objects.requireNonNull(network, "network");
        this.trains = Objects.requireNonNull(trains, "trains");
        this.occupancy = new NetworkOccupancy(network);
        occupancy.refreshBeforeReporting(o -> {
            MovementAuthority a = o.getMovementAuthority();
            return a != null && a.updateOccupancy();
        });
        this.interlocking = new Interlocking(network, occupancy);
        this.deadlocks = new DeadlockSearch(interlocking);
        this.disposition = new Disposition(this);
        setSafetyMarginM(safetyMarginM);
    }

    /** @return the simulation */
    public Simulation simulation() {
        return simulation;
    }

    /** @return the model time now, s */
    public double time() {
        return simulation.time();
    }

    /** @return the network */
    public RailwayNetwork network() {
        return network;
    }

    /** @return who occupies which track */
    public NetworkOccupancy occupancy() {
        return occupancy;
    }

    /** @return the route reservations */
    public Interlocking interlocking() {
        return interlocking;
    }

    /** @return the answers to trains asking for single line (direction locks, passing places, order) */
    Disposition disposition() {
        return disposition;
    }

    /** @return the trains on the network, in the order they entered */
    List<? extends DispatchedTrain> trains() {
        return trains;
    }

    /** @param rules the order in which trains wanting the same single line get it (first come, first served by default) */
    public void setRules(DispatchingRules rules) {
        disposition.setRules(Objects.requireNonNull(rules, "rules"));
    }

    /** @return the order in which trains wanting the same single line get it */
    public DispatchingRules rules() {
        return disposition.rules();
    }

    /**
     * Sets a train's priority and planned time, which {@link DispatchingRules.Order#PRIORITIES} orders trains by.
     *
     * @param train the train
     * @param priority its priority, higher first (0 unless set)
     * @param plannedS its planned time at the single line it asks for next, model time s (NaN: none; the timetable's
     *     order among trains of equal priority)
     */
    public void setPriority(DispatchedTrain train, int priority, double plannedS) {
        disposition.setPriority(Objects.requireNonNull(train, "train"), priority);
        disposition.setPlannedS(train, plannedS);
    }

    /**
     * Tells dispatching where a train will run after its present move, where that is known before the move ends (a
     * stop at a passing place, then on): it then foresees that the train will need the way on, and gives no train
     * coming the other way the track it would have to pass it on. Forgotten once the next move runs on it.
     *
     * @param train the train
     * @param onward the route of its next move, from the track its present move ends on; null to forget it
     */
    public void setOnwardRoute(DispatchedTrain train, TrackRoute onward) {
        disposition.setOnward(Objects.requireNonNull(train, "train"), onward);
    }

    /** @return the distance trains keep to the tail of the train ahead, m */
    public double safetyMarginM() {
        return safetyMarginM;
    }

    /** @param metres the distance trains keep to the tail of the train ahead, m, &gt;= 0 */
    public void setSafetyMarginM(double metres) {
        if (!(metres >= 0.0) || Double.isInfinite(metres)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "safety margin must be a finite number of metres >= 0, was %s", metres));
        }
        this.safetyMarginM = metres;
    }

    /** @param handler receives each deadlock once it has formed (by default a {@link DeadlockException} is thrown) */
    public void onDeadlock(Consumer<Deadlock> handler) {
        this.deadlockHandler = Objects.requireNonNull(handler, "handler");
    }

    /** @param hook run after every supervision (blocks use it to retry trains waiting for free track) */
    public void onSupervision(Runnable hook) {
        supervisionHooks.add(Objects.requireNonNull(hook, "hook"));
    }

    /**
     * Supervises the trains at events rather than every one every period: a train's authority is looked at when its
     * head reaches the point where it must ask for more (its approach distance short of the authority's end), when its
     * motion changes, and, waiting for track, when some is released; only a train whose authority ends at another
     * train's moving reservation (moving block), one refused by dispatching's order, and one running faster than its
     * cruise speed are looked at every period; the deadlock search runs whenever a train standing waiting is refused
     * again or halts; the blocks' hooks run every period. Call {@link #watch()} every period from then on instead of
     * {@link #supervise()}.
     *
     * @param periodS the period of the watch, s, &gt; 0
     */
    public void superviseAtEvents(double periodS) {
        if (!(periodS > 0.0) || Double.isInfinite(periodS)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "watch period must be a finite number of seconds > 0, was %s", periodS));
        }
        atEvents = new SupervisionAtEvents(simulation, periodS, this::lookForDeadlock);
        for (int i = 0; i < trains.size(); i++) {
            authorityOf(trains.get(i)).scheduleSupervision();
        }
    }

    /** @return how many times a train's authority has been looked at (a request for more of its route) so far */
    public long authorityLooks() {
        return looks;
    }

    void countLook() {
        looks++;
    }

    /** @return true if the trains are supervised at events ({@link #superviseAtEvents(double)}) */
    public boolean supervisesAtEvents() {
        return atEvents != null;
    }

    /** @return the supervision at events, or null while the supervision is cyclic */
    SupervisionAtEvents atEvents() {
        return atEvents;
    }

    /**
     * The watch every period of the supervision at events: the trains that asked to be looked at every period (their
     * records first, then each one's authority, as the cyclic supervision does for all), then the blocks' hooks.
     */
    public void watch() {
        if (atEvents != null) {
            atEvents.lookAtPeriodicTrains();
        }
        for (int i = 0; i < supervisionHooks.size(); i++) {
            supervisionHooks.get(i).run();
        }
    }

    /** Track was released at an event: supervised at events, the trains waiting for it ask again; else nothing. */
    void released(DispatchedTrain releaser) {
        if (atEvents != null) {
            atEvents.released(authorityOf(releaser));
        }
    }

    /** A train stands waiting, refused again: supervised at events, the deadlock search runs once the event is over. */
    void standsWaiting() {
        if (atEvents != null) {
            atEvents.standsWaiting();
        }
    }

    private void lookForDeadlock() {
        Deadlock d = deadlocks.find(simulation.time(), trains);
        if (d != null) {
            deadlockHandler.accept(d);
        }
    }

    /** Lets every train waiting for a route ask again: some were released just now. */
    void routesReleased() {
        if (retrying) {
            retryAgain = true;
            return;
        }
        retrying = true;
        try {
            do {
                retryAgain = false;
                for (int i = 0; i < trains.size(); i++) {
                    authorityOf(trains.get(i)).retry();
                }
            } while (retryAgain);
        } finally {
            retrying = false;
        }
    }

    /** The cyclic supervision: occupancy and releases of all trains, then each train's authority, then deadlocks. */
    public void supervise() {
        // A copy, so that a train leaving in its supervision skips nobody; kept, so that this allocates nothing.
        int n = trains.size();
        if (round.length < n) {
            round = new DispatchedTrain[Math.max(n, 2 * round.length)];
        }
        trains.toArray(round);
        // Each pass over the trains is a method of its own: the JIT compiles a loop that has run long while it runs
        // (on stack), and with everything after it; three loops in one method were compiled three times over, each
        // time with all that the trains do inlined (50 kB of code and 0.4 s of the compiler a time, in a run of 3 s).
        occupyAndRelease(n);
        superviseEach(n);
        for (int i = 0; i < supervisionHooks.size(); i++) {
            supervisionHooks.get(i).run();
        }
        Deadlock d = deadlocks.find(simulation.time(), trains);
        if (d != null) {
            deadlockHandler.accept(d);
        }
    }

    /**
     * Every occupancy and every release behind a rear first, so that each train then sees the others where they
     * are now, and what one train releases is free for all in this round, whatever their order. The two touch
     * different records (the occupancy, the reservations), so each train does both while its own data is at hand:
     * with ten thousand trains a second pass over them found none of it in the caches.
     */
    private void occupyAndRelease(int n) {
        for (int i = 0; i < n; i++) {
            MovementAuthority a = authorityOf(round[i]);
            a.updateOccupancy();
            a.releaseBehindRear();
        }
    }

    /** Then each train's own supervision, in turn. */
    private void superviseEach(int n) {
        for (int i = 0; i < n; i++) {
            MovementAuthority a = authorityOf(round[i]);
            round[i] = null;
            if (a.isOnNetwork()) {
                a.supervise();
            }
        }
    }

    /**
     * Supervised at events, brings up to now the records of the trains on and just ahead of a stretch of a route:
     * where each is, and the track it holds behind its rear released, as the cyclic supervision has them every period.
     * A train's records otherwise move at its own events only, and a block that looks at a place every period (a
     * source's entry) would see the place as the train ahead left it then.
     *
     * @param route the route
     * @param fromM where the stretch begins, m along the route
     * @param toM where it ends, m along the route
     * @return true if a record moved or track was released
     */
    public boolean bringUpToNow(TrackRoute route, double fromM, double toM) {
        if (atEvents == null || !(toM >= fromM)) {
            return false;
        }
        boolean any = false;
        // The nearest train ahead of the stretch's start, on it or beyond (its reservation may reach back onto it);
        // once its records are of now, the next one, if it is on the stretch.
        for (int guard = 0; guard < 16; guard++) {
            double free = occupancy.freeDistanceAhead(route, fromM, Double.POSITIVE_INFINITY, null);
            DispatchedTrain t = occupancy.lastOccupantAhead();
            MovementAuthority a = t == null ? null : authorityOf(t);
            if (a == null || !a.bringRecordsUpToNow()) {
                return any;
            }
            any = true;
            if (free > toM - fromM) {
                return any;
            }
        }
        return any;
    }

    private static MovementAuthority authorityOf(DispatchedTrain t) {
        return t.getMovementAuthority();
    }

    @Override
    public String toString() {
        return "Dispatcher[" + network + ", " + trains.size() + " trains]";
    }
}
