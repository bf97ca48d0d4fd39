package org.traindyn;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;
import org.traindyn.dispatch.Deadlock;
import org.traindyn.dispatch.DeadlockException;
import org.traindyn.dispatch.Dispatcher;
import org.traindyn.dispatch.Interlocking;
import org.traindyn.dispatch.NetworkOccupancy;
import org.traindyn.driving.Driver;
import org.traindyn.kernel.CyclicEvent;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.TrackRoute;
import org.traindyn.physics.integration.RungeKutta4Integrator;

/**
 * The rail part of one simulation: its network, who occupies it, the trains on it, and a cyclic
 * supervision that keeps the occupancy up to date and lets trains and blocks look again at the
 * track ahead. One per {@link Simulation}, attached to it.
 */
public final class RailModel {

    /** Distance kept to the tail of a train ahead when braking to stand behind it, m. */
    public static final double DEFAULT_SAFETY_MARGIN_M = 5.0;
    /** Time between two supervisions, s. */
    public static final double DEFAULT_SUPERVISION_PERIOD_S = 1.0;

    private final Simulation simulation;
    private final RailwayNetwork network;
    private final List<Train> trains = new ArrayList<>();
    /** Occupancy, interlocking, movement authorities, supervision and deadlocks. */
    private final Dispatcher dispatcher;
    /** The driver of the trains planned at constant rates, made when the first is. */
    private Driver constantRateDriving;
    private final CyclicEvent supervision;
    private final double supervisionPeriodS;
    /** The watch of the supervision at events, once {@link #superviseAtEvents()} has been called. */
    private CyclicEvent watch;

    private RailModel(Simulation simulation, RailwayNetwork network, double supervisionPeriodS) {
        this.simulation = simulation;
        this.network = network;
        this.dispatcher = new Dispatcher(simulation, network, trains, DEFAULT_SAFETY_MARGIN_M);
        this.supervision = simulation.scheduleCyclic(0.0, supervisionPeriodS, dispatcher::supervise);
        this.supervisionPeriodS = supervisionPeriodS;
    }

    /**
     * Creates the rail model of a simulation, supervised every second.
     *
     * @param simulation the simulation
     * @param network the network the trains run on
     * @return the new model, attached to the simulation
     * @throws IllegalStateException if the simulation already has one
     */
    public static RailModel create(Simulation simulation, RailwayNetwork network) {
        return create(simulation, network, DEFAULT_SUPERVISION_PERIOD_S);
    }

    /**
     * Creates the rail model of a simulation.
     *
     * @param simulation the simulation
     * @param network the network the trains run on
     * @param supervisionPeriodS time between supervisions, s, &gt; 0
     * @return the new model, attached to the simulation
     * @throws IllegalStateException if the simulation already has one
     */
    public static RailModel create(Simulation simulation, RailwayNetwork network, double supervisionPeriodS) {
        Objects.requireNonNull(simulation, "simulation");
        Objects.requireNonNull(network, "network");
        RailModel m = new RailModel(simulation, network, supervisionPeriodS);
        if (simulation.attachment(RailModel.class, () -> m) != m) {
            m.supervision.cancel();
            throw new IllegalStateException(simulation + " already has a rail model");
        }
        return m;
    }

    /**
     * The rail model of the simulation current on the calling thread.
     *
     * @return the model
     * @throws IllegalStateException if there is no current simulation or it has no rail model
     */
    public static RailModel current() {
        Simulation sim = Simulation.current();
        return sim.findAttachment(RailModel.class).orElseThrow(() ->
                new IllegalStateException(sim + " has no rail model; call RailModel.create first"));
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
        return dispatcher.occupancy();
    }

    /**
     * Brings up to now the records of the trains on and just ahead of a stretch of a route (where each is, the track it
     * holds behind its rear released), as the cyclic supervision has them every period. Supervised at events
     * ({@link #superviseAtEvents()}) a train is recorded where its last event left it: a block that
     * looks at a place every period and finds it taken, as a source looks at its entry, asks this and looks again.
     * Supervised every period it does nothing.
     *
     * @param route the route
     * @param fromM where the stretch begins, m along the route
     * @param toM where it ends, m along the route
     * @return true if a record moved or track was released
     */
    public boolean bringUpToNow(TrackRoute route, double fromM, double toM) {
        return dispatcher.bringUpToNow(route, fromM, toM);
    }

    /** @return the route reservations: which track is set for which train */
    public Interlocking interlocking() {
        return dispatcher.interlocking();
    }

    /**
     * Sets what happens when trains wait for each other in a cycle: by default a
     * {@link DeadlockException} naming the trains and the track each waits for stops the run.
     *
     * @param handler receives each deadlock once it has formed (all its trains standing)
     */
    public void onDeadlock(Consumer<Deadlock> handler) {
        dispatcher.onDeadlock(handler);
    }

    /** @return the trains on the network, in the order they entered */
    public List<Train> trains() {
        return Collections.unmodifiableList(trains);
    }

    /** @return the distance trains keep to the tail of the train ahead, m */
    public double safetyMarginM() {
        return dispatcher.safetyMarginM();
    }

    /**
     * @param metres the distance trains keep to the tail of the train ahead, m, &gt;= 0
     */
    public void setSafetyMarginM(double metres) {
        dispatcher.setSafetyMarginM(metres);
    }

    /**
     * Runs an action after every supervision (blocks use it to retry trains waiting for free track).
     *
     * @param hook the action
     */
    public void onSupervision(Runnable hook) {
        dispatcher.onSupervision(hook);
    }

    /**
     * Supervises the trains at events from now on rather than every one every period: a train asks for more of its
     * route when its head reaches its approach distance short of the end of its authority (as its motion says it
     * will), when its motion or its move changes, and, waiting for track, when some is released; the deadlock search
     * runs whenever a train standing waiting is refused again or halts. Every supervision period there remains a
     * watch: the trains whose authority ends at another train's moving reservation (moving block), those held back by
     * dispatching's order, those faster than their cruise speed, and the blocks' hooks (sources, moves waiting to
     * start). With trains
     * planned event-driven ({@link TrainDynamics#setClosedForm}, hosts re-planned) a train whose plan holds then
     * costs nothing between its events. Calling it again does nothing.
     */
    public void superviseAtEvents() {
        if (watch != null) {
            return;
        }
        supervision.cancel();
        dispatcher.superviseAtEvents(supervisionPeriodS);
        double now = simulation.time();
        double next = Math.ceil(now / supervisionPeriodS) * supervisionPeriodS;
        watch = simulation.scheduleCyclic(next - now, supervisionPeriodS, dispatcher::watch);
    }

    /** @return true once the trains are supervised at events ({@link #superviseAtEvents()}) */
    public boolean supervisesAtEvents() {
        return watch != null;
    }

    /** @return the dispatching of this model's trains: its rules, the trains' priorities */
    public Dispatcher dispatcher() {
        return dispatcher;
    }

    /**
     * The one driver of this model's trains that are planned at constant rates (a driving strategy written once:
     * each train keeping one of its own cost a kilobyte a train, and a train moved by the dynamics is planned so
     * only until it is registered).
     */
    Driver constantRateDriving() {
        if (constantRateDriving == null) {
            constantRateDriving = new Driver(new RungeKutta4Integrator());
        }
        return constantRateDriving;
    }

    void added(Train train) {
        trains.add(train);
    }

    void removed(Train train) {
        trains.remove(train);
    }

    @Override
    public String toString() {
        return "RailModel[" + network + ", " + trains.size() + " trains]";
    }
}
