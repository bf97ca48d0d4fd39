package org.traindyn.blocks;

import java.util.ArrayList;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Set;
import java.util.Locale;
import java.util.Objects;
import java.util.function.Consumer;
import java.util.function.Function;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainDynamics;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackRoute;

/**
 * Moves a train to a target track and offset, along a route found automatically or given as a list
 * of tracks. A {@link DynTrain} moved by the dynamics is told {@code accelerate(cruise)} at the
 * start (unless <em>on enter</em> set its required speed itself) and stands where
 * {@link DynTrain#stopDistanceM()} says; a plain {@link Train} runs at its
 * constant rates. Callbacks: <em>on enter</em> (before the move starts), <em>on arrival</em> (standing
 * at the target, or reaching it at speed), <em>on exit</em> (just before the next block).
 *
 * @param <T> the kind of train
 */
public final class TrainMoveTo<T extends Train> extends TrainBlock<T> {

    /** How a move begins. */
    public enum Start {
        /** Accelerate to the cruise speed. */
        ACCELERATE,
        /** Go on at the present speed (or the cruise speed if standing). */
        KEEP_SPEED
    }

    /** How a move ends. */
    public enum Finish {
        /** Decelerate and stand at the target. */
        STOP_AT_TARGET,
        /** Run on at speed into the next block. */
        DO_NOT_STOP
    }

    private Function<? super T, RailwayTrack> target;
    private double targetOffsetM = Double.NaN;
    private List<RailwayTrack> givenRoute;
    private double cruiseMps = Double.NaN;
    private Start start = Start.ACCELERATE;
    private Finish finish = Finish.STOP_AT_TARGET;
    private boolean checkFreeSpace;
    private Consumer<? super T> onEnter = t -> { };
    private Consumer<? super T> onArrival = t -> { };
    private Consumer<? super T> onExit = t -> { };
    private final List<T> waiting = new ArrayList<>();
    private final List<RailwayTrack> waitingTargets = new ArrayList<>();
    private final List<T> moving = new ArrayList<>();
    private final List<RailwayTrack> movingTargets = new ArrayList<>();
    /** Trains whose on enter set their own required speed: the move keeps it. */
    private final Set<T> speedSetOnEnter = Collections.newSetFromMap(new IdentityHashMap<>());

    /**
     * @param model the rail model
     * @param name the block's name
     */
    public TrainMoveTo(RailModel model, String name) {
        super(model, name);
        model.onSupervision(this::startWaiting);
    }

    /**
     * @param track target track; the train goes to its far end
     * @return this
     */
    public TrainMoveTo<T> target(RailwayTrack track) {
        return target(track, Double.NaN);
    }

    /**
     * @param track target track
     * @param offsetM target offset, m from the track's START (NaN: its far end)
     * @return this
     */
    public TrainMoveTo<T> target(RailwayTrack track, double offsetM) {
        Objects.requireNonNull(track, "target track");
        this.target = t -> track;
        this.targetOffsetM = offsetM;
        return this;
    }

    /**
     * @param chooser picks each train's target track (its far end), e.g. at random
     * @return this
     */
    public TrainMoveTo<T> target(Function<? super T, RailwayTrack> chooser) {
        this.target = Objects.requireNonNull(chooser, "target chooser");
        this.targetOffsetM = Double.NaN;
        return this;
    }

    /**
     * @param tracks the route to run on, ending on the target track (not found automatically)
     * @return this
     */
    public TrainMoveTo<T> route(List<RailwayTrack> tracks) {
        this.givenRoute = List.copyOf(tracks);
        RailwayTrack last = givenRoute.get(givenRoute.size() - 1);
        double offset = targetOffsetM;
        this.target = t -> last;
        this.targetOffsetM = offset;
        return this;
    }

    /**
     * @param speedMps cruise speed, m/s, &gt; 0; without it every move runs at the train's own cruise
     *                 speed ({@link Train#getCruiseSpeedMps()}: a dynamic train's maximum unless set),
     *                 never at a previous move's. Line limits apply either way.
     * @return this
     */
    public TrainMoveTo<T> cruiseSpeedMps(double speedMps) {
        if (!(speedMps > 0.0) || Double.isInfinite(speedMps)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s: cruise speed must be finite and > 0 m/s, was %s", this, speedMps));
        }
        this.cruiseMps = speedMps;
        return this;
    }

    /**
     * @param option how moves begin
     * @return this
     */
    public TrainMoveTo<T> start(Start option) {
        this.start = Objects.requireNonNull(option, "start option");
        return this;
    }

    /**
     * @param option how moves end
     * @return this
     */
    public TrainMoveTo<T> finish(Finish option) {
        this.finish = Objects.requireNonNull(option, "finish option");
        return this;
    }

    /**
     * @param check true: a train waits until no other train is on its target track or moving to it
     *              in this block (so two trains never head for one free platform at once)
     * @return this
     */
    public TrainMoveTo<T> checkFreeSpaceOnTarget(boolean check) {
        this.checkFreeSpace = check;
        return this;
    }

    /**
     * @param callback runs when a train enters, before its move starts
     * @return this
     */
    public TrainMoveTo<T> onEnter(Consumer<? super T> callback) {
        this.onEnter = Objects.requireNonNull(callback, "on enter");
        return this;
    }

    /**
     * @param callback runs when a train has arrived at the target
     * @return this
     */
    public TrainMoveTo<T> onArrival(Consumer<? super T> callback) {
        this.onArrival = Objects.requireNonNull(callback, "on arrival");
        return this;
    }

    /**
     * @param callback runs when a train leaves for the next block
     * @return this
     */
    public TrainMoveTo<T> onExit(Consumer<? super T> callback) {
        this.onExit = Objects.requireNonNull(callback, "on exit");
        return this;
    }

    /**
     * A train enters: its route is checked at once (a target it cannot reach is refused before it
     * is taken in), then on enter runs and the move starts, or waits for a free target track.
     *
     * @param train a train on the network
     * @throws org.traindyn.network.NoRouteException if the target cannot be reached
     */
    @Override
    public void take(T train) {
        if (target == null) {
            throw new IllegalStateException(this + " has no target: call target(...) or route(...)");
        }
        RailwayTrack to = Objects.requireNonNull(target.apply(train), () -> "target track chosen by " + this);
        TrackRoute planned = routeFor(train, to); // refuses an impossible move before the train is taken in
        if (finish == Finish.STOP_AT_TARGET) {
            try {
                train.checkFitsOnTargetTrack(planned);
            } catch (IllegalArgumentException e) {
                throw new IllegalArgumentException(this + ": " + e.getMessage(), e);
            }
        }
        double before = requiredSpeed(train);
        onEnter.accept(train);
        double after = requiredSpeed(train);
        if (Double.compare(before, after) != 0) {
            speedSetOnEnter.add(train);
        }
        if (checkFreeSpace && !isFree(to, train)) {
            waiting.add(train);
            waitingTargets.add(to);
        } else {
            begin(train, to);
        }
    }

    private TrackRoute routeFor(T train, RailwayTrack to) {
        return givenRoute != null ? train.routeAlong(givenRoute, targetOffsetM) : train.routeTo(to, targetOffsetM);
    }

    private boolean isFree(RailwayTrack track, T train) {
        return !movingTargets.contains(track) && model().occupancy().isFree(track, 0.0, track.length(), train);
    }

    private void startWaiting() {
        for (int i = 0; i < waiting.size(); ) {
            if (isFree(waitingTargets.get(i), waiting.get(i))) {
                T train = waiting.remove(i);
                begin(train, waitingTargets.remove(i));
            } else {
                i++;
            }
        }
    }

    private void begin(T train, RailwayTrack to) {
        double cruise = Double.isNaN(cruiseMps) ? train.getCruiseSpeedMps() : cruiseMps;
        if (start == Start.KEEP_SPEED && train.getSpeed() > 0.0) {
            cruise = train.getSpeed();
        }
        TrackRoute r = routeFor(train, to);
        moving.add(train);
        movingTargets.add(to);
        train.startMove(r, cruise, finish == Finish.STOP_AT_TARGET, () -> arrived(train));
        boolean own = speedSetOnEnter.remove(train);
        if (!own && train.isMoving() && train instanceof DynTrain && train.isDrivenByDynamics()) {
            ((DynTrain) train).accelerate(cruise);
        }
    }

    private double requiredSpeed(T train) {
        if (train instanceof DynTrain && train.isDrivenByDynamics()) {
            TrainDynamics td = model().simulation().attachment(TrainDynamics.class, TrainDynamics::new);
            return td.requiredSpeed((DynTrain) train);
        }
        return Double.NaN;
    }

    private void arrived(T train) {
        onArrival.accept(train);
        int i = moving.indexOf(train);
        moving.remove(i);
        movingTargets.remove(i);
        onExit.accept(train);
        passOn(train);
    }

    /** @return trains moving in this block now */
    public int moving() {
        return moving.size();
    }

    /** @return trains waiting for their target track to be free */
    public int waiting() {
        return waiting.size();
    }
}
