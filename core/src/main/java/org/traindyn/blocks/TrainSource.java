package org.traindyn.blocks;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.Deque;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.function.Consumer;
import java.util.function.DoubleSupplier;
import java.util.function.Supplier;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.network.Direction;
import org.traindyn.network.TrackRoute;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackPosition;

/**
 * Creates trains and puts them on the network at an entry point: every interarrival time, at
 * scheduled times, or when {@link #inject()} is called. A train whose place is occupied waits and
 * enters in order once it is free. After entering, the <em>on exit</em> callback runs (the paper
 * calls {@code TrainDynamics.getInstance().addTrain(train)} there) and the train goes to the next block.
 *
 * @param <T> the kind of train made
 */
public final class TrainSource<T extends Train> extends TrainBlock<T> {

    private final Supplier<? extends T> factory;
    private final Deque<T> waiting = new ArrayDeque<>();
    private TrackPosition entry;
    /** The tracks under a train at its entry when they are more than the head's: the head at its end mark. */
    private TrackRoute entryRoute;
    /** The route along the entry track from the entry, for the checks of the place (made at the first). */
    private TrackRoute entryTrackRoute;
    private double initialSpeedMps;
    private Consumer<? super T> onExit = t -> { };
    private long maxArrivals = Long.MAX_VALUE;
    private long arrivals;
    private long entered;

    /**
     * @param model the rail model
     * @param name the block's name
     * @param factory makes each new train (a {@code DynTrain} or a subclass)
     */
    public TrainSource(RailModel model, String name, Supplier<? extends T> factory) {
        super(model, name);
        this.factory = Objects.requireNonNull(factory, "factory");
        model.onSupervision(this::enterWaiting);
    }

    /**
     * Where trains enter: the head's position and direction; the body lies behind it on the track.
     *
     * @param track the entry track
     * @param offsetM the head's offset, m from the track's START
     * @param direction the direction of travel
     * @return this
     */
    public TrainSource<T> entry(RailwayTrack track, double offsetM, Direction direction) {
        this.entry = TrackPosition.of(track, offsetM, direction);
        this.entryRoute = null;
        this.entryTrackRoute = null;
        return this;
    }

    /**
     * Where trains enter when the track of the head is too short behind it: the head at the route's end
     * mark, the body behind it along the route (over several tracks).
     *
     * @param route the route under the train, in its direction of travel, ending at the head
     * @return this
     */
    public TrainSource<T> entry(TrackRoute route) {
        this.entry = Objects.requireNonNull(route, "route").positionAt(route.endDistanceM());
        this.entryRoute = route;
        return this;
    }

    /**
     * @param speedMps speed of new trains, m/s, &gt;= 0 (0 by default)
     * @return this
     */
    public TrainSource<T> initialSpeedMps(double speedMps) {
        if (!(speedMps >= 0.0) || Double.isInfinite(speedMps)) {
            throw new IllegalArgumentException(this + ": initial speed must be finite and >= 0 m/s, was " + speedMps);
        }
        this.initialSpeedMps = speedMps;
        return this;
    }

    /**
     * @param callback runs for each train once it is on the network
     * @return this
     */
    public TrainSource<T> onExit(Consumer<? super T> callback) {
        this.onExit = Objects.requireNonNull(callback, "on exit");
        return this;
    }

    /**
     * @param count the most trains this source makes
     * @return this
     */
    public TrainSource<T> maxArrivals(long count) {
        this.maxArrivals = count;
        return this;
    }

    /**
     * Makes a train now and then every {@code seconds}.
     *
     * @param seconds interarrival time, s, &gt; 0
     * @return this
     */
    public TrainSource<T> interarrival(double seconds) {
        positive(seconds);
        return interarrival(() -> seconds);
    }

    /**
     * Makes a train now and then after each drawn interarrival time (draw from the simulation's random).
     *
     * @param seconds draws interarrival times, s, &gt;= 0
     * @return this
     */
    public TrainSource<T> interarrival(DoubleSupplier seconds) {
        Objects.requireNonNull(seconds, "interarrival");
        model().simulation().schedule(0.0, () -> arriveAndRepeat(seconds));
        return this;
    }

    /**
     * Makes a train at each given model time.
     *
     * @param timesS arrival times, s, not before now
     * @return this
     */
    public TrainSource<T> arrivalTimes(double... timesS) {
        double[] sorted = timesS.clone();
        Arrays.sort(sorted);
        for (double t : sorted) {
            model().simulation().scheduleAt(t, this::arrive);
        }
        return this;
    }

    private void arriveAndRepeat(DoubleSupplier seconds) {
        if (arrivals >= maxArrivals) {
            return;
        }
        arrive();
        double next = seconds.getAsDouble();
        if (!(next >= 0.0) || Double.isInfinite(next)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s: interarrival time must be finite and >= 0 s, was %s", this, next));
        }
        model().simulation().schedule(next, () -> arriveAndRepeat(seconds));
    }

    private void arrive() {
        if (arrivals < maxArrivals) {
            inject();
        }
    }

    /**
     * Makes one train now; it enters at once if its place is free, else it waits.
     *
     * @return the new train
     * @throws IllegalArgumentException if the train does not fit on the entry track behind its head
     * @throws IllegalStateException if no entry is set
     */
    public T inject() {
        if (entry == null) {
            throw new IllegalStateException(this + " has no entry: call entry(track, offset, direction)");
        }
        T train = Objects.requireNonNull(factory.get(), () -> "the factory of " + this + " made null");
        take(train);
        return train;
    }

    /**
     * Puts a train made elsewhere on the network here, as if this source had made it.
     *
     * @param train a train not on the network
     * @throws IllegalArgumentException if it does not fit on the entry track behind its head
     */
    @Override
    public void take(T train) {
        if (entry == null) {
            throw new IllegalStateException(this + " has no entry: call entry(track, offset, direction)");
        }
        double behind = entryRoute != null ? entryRoute.endDistanceM()
                : entry.direction() == Direction.FORWARD ? entry.offsetM() : entry.track().length() - entry.offsetM();
        if (train.getLengthM() > behind + 1e-6) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s: %s (length %s m) is longer than the %s m of %s behind the entry point at %s m",
                    this, train, train.getLengthM(), behind, entry.track(), entry.offsetM()));
        }
        arrivals++;
        waiting.add(train);
        enterWaiting();
    }

    private void enterWaiting() {
        while (!waiting.isEmpty() && placeIsFree(waiting.peek())) {
            T train = waiting.poll();
            if (entryRoute != null) {
                train.enter(entryRoute, entryRoute.endDistanceM(), initialSpeedMps);
            } else {
                train.enter(entry, initialSpeedMps);
            }
            entered++;
            onExit.accept(train);
            passOn(train);
        }
    }

    /**
     * No train on the place, none of it reserved for another train (or for one coming the other way), and none of it
     * locked by dispatching for a train coming the other way.
     */
    private boolean placeIsFree(T train) {
        TrackRoute r = entryRoute != null ? entryRoute : entryTrackRoute();
        double s = entryRoute != null ? entryRoute.endDistanceM() : entryDistanceM();
        // Nor in front of a train behind that could not stop short of it (moving block shares reservations).
        if (placeIsFreeByRecords(train)) {
            return !train.getMovementAuthority().trainBehindCouldNotStop(r, s);
        }
        // Supervised at events, the trains there may be recorded where their last event left them.
        return model().bringUpToNow(r, s - train.getLengthM(), s + model().safetyMarginM())
                && placeIsFreeByRecords(train) && !train.getMovementAuthority().trainBehindCouldNotStop(r, s);
    }

    /** The route along the entry track from the entry (made at the first use). */
    private TrackRoute entryTrackRoute() {
        if (entryTrackRoute == null) {
            entryTrackRoute = model().network().route(entry.direction(), List.of(entry.track()));
        }
        return entryTrackRoute;
    }

    /** The entry point's distance along {@link #entryTrackRoute()}, m. */
    private double entryDistanceM() {
        return entry.direction() == Direction.FORWARD ? entry.offsetM() : entry.track().length() - entry.offsetM();
    }

    /** {@link #placeIsFree} as the occupancy and the reservations record it. */
    private boolean placeIsFreeByRecords(T train) {
        if (entryRoute != null) {
            double s = entryRoute.endDistanceM();
            for (TrackRoute.Leg leg : entryRoute.legs()) {
                double from = Math.max(leg.startM(), s - train.getLengthM());
                double to = Math.min(leg.endM(), s);
                if (to > from) {
                    double a = leg.offsetAt(from);
                    double b = leg.offsetAt(to);
                    double margin = to == s ? model().safetyMarginM() : 0.0;
                    int sgn = leg.direction().sign();
                    if (!model().occupancy().isFree(leg.track(), Math.min(a, b + sgn * margin),
                            Math.max(a, b + sgn * margin), null)) {
                        return false;
                    }
                }
            }
            return model().interlocking().isFree(train, entryRoute, s - train.getLengthM(), s, false)
                    && model().interlocking().lockedAgainst(train, entryRoute, s - train.getLengthM(), s, null).isEmpty();
        }
        int sign = entry.direction().sign();
        double head = entry.offsetM() + sign * model().safetyMarginM();
        double tail = entry.offsetM() - sign * train.getLengthM();
        TrackRoute r = entryTrackRoute();
        double s = entryDistanceM();
        if (!model().occupancy().isFree(entry.track(), tail, head, null)) {
            return false;
        }
        // Nor locked for a train coming the other way (it heads for this track to end there).
        return model().interlocking().isFree(train, r, s - train.getLengthM(), s, false)
                && model().interlocking().lockedAgainst(train, r, s - train.getLengthM(), s, null).isEmpty();
    }

    /** @return trains made so far */
    public long arrivals() {
        return arrivals;
    }

    /** @return trains that have entered the network */
    public long entered() {
        return entered;
    }

    /** @return trains made but still waiting for free track */
    public int waiting() {
        return waiting.size();
    }

    private void positive(double seconds) {
        if (!(seconds > 0.0) || Double.isInfinite(seconds)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s: interarrival time must be finite and > 0 s, was %s", this, seconds));
        }
    }
}
