package org.traindyn;

import java.util.Locale;
import java.util.Objects;
import org.traindyn.host.HostCapabilities;
import org.traindyn.host.HostedTrain;
import org.traindyn.host.TrainHost;
import org.traindyn.kernel.Event;
import org.traindyn.network.TrackRoute;
import org.traindyn.physics.motion.MotionChain;
import org.traindyn.physics.motion.MotionPiece;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.ForceBreakdown;
import org.traindyn.units.Speed;

/**
 * A train moved by its dynamics (the paper's DynTrain): once registered with
 * {@link TrainDynamics#addTrain(TrainHost)}, each calculation sets it a constant acceleration
 * and the speed to reach with it, which it then holds. It stands where
 * {@link #stopDistanceM()} says: its stop target or a safety margin behind the train ahead.
 * While not registered it moves as a plain {@link Train}.
 */
public class DynTrain extends Train implements TrainHost {

    private TrainCharacteristics characteristics;
    /** The re-plan the dynamics asked for: one event, scheduled again for each request. */
    private final Event recalculation;
    /** Its state in the dynamics that moves it while registered there (see {@link TrainDynamics}), else null. */
    HostedTrain dynamicsState;

    /**
     * Creates a train as long as its characteristics say.
     *
     * @param model the rail model it will run in
     * @param name its name, for messages
     * @param characteristics masses, traction, resistance, braking and length
     */
    public DynTrain(RailModel model, String name, TrainCharacteristics characteristics) {
        super(model, name, Objects.requireNonNull(characteristics, "characteristics").lengthM());
        this.characteristics = characteristics;
        // A subclass, not a lambda: one object less a train.
        this.recalculation = new Event(model.simulation()) {
            @Override
            protected void actions() {
                recalculateNow();
            }
        };
    }

    /** @return the characteristics the dynamics moves the train with */
    public TrainCharacteristics getTrainCharacteristics() {
        return characteristics;
    }

    /**
     * @param tc new characteristics (the train's length on the network stays as it was)
     * @throws IllegalArgumentException if null
     */
    public void setTrainCharacteristics(TrainCharacteristics tc) {
        if (tc == null) {
            throw new IllegalArgumentException("setTrainCharacteristics: the characteristics of " + this
                    + " cannot be null; they stay " + characteristics.name());
        }
        this.characteristics = tc;
    }

    /** @return the train's maximum speed from its characteristics, m/s: moves run at it unless told otherwise */
    @Override
    protected double defaultCruiseSpeedMps() {
        return characteristics.maxSpeedMps();
    }

    /**
     * Sets the speed the dynamics accelerates or brakes the train to and then holds.
     *
     * @param speedMps required speed, m/s, finite and &gt;= 0
     * @throws IllegalArgumentException for a negative, infinite or NaN speed
     * @throws IllegalArgumentException if the train is not registered with TrainDynamics
     */
    public void accelerate(double speedMps) {
        if (!(speedMps >= 0.0) || Double.isInfinite(speedMps)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "accelerate(%s): the required speed of %s must be finite and >= 0 m/s", speedMps, this));
        }
        dynamics().accelerate(this, speedMps);
    }

    /**
     * Sets the required speed in explicit units.
     *
     * @param speed required speed
     */
    public void accelerate(Speed speed) {
        accelerate(Objects.requireNonNull(speed, "speed").toMps());
    }

    /** Brakes with the service brake until the train stands still. */
    public void stop() {
        dynamics().stop(this);
    }

    /** @return what the driver did at the last calculation */
    public DrivingMode getMode() {
        return dynamics().mode(this);
    }

    /** @return the forces at the last calculation, or null before the first */
    public ForceBreakdown getForces() {
        return dynamics().lastForces(this);
    }

    // ---------------------------------------------------------------- host side: what TrainDynamics drives

    /** @return the characteristics the dynamics moves the train with (as {@link #getTrainCharacteristics()}) */
    @Override
    public TrainCharacteristics trainCharacteristics() {
        return characteristics;
    }

    /**
     * A train of our kernel: 0 m/s at any time, re-planned within a period (it schedules the
     * re-plans the dynamics asks for), offsets in metres, no stop of its own, closed-form pieces run exactly.
     *
     * @return {@link HostCapabilities#kernelTrain()}
     */
    @Override
    public HostCapabilities hostCapabilities() {
        return HostCapabilities.kernelTrain();
    }

    /** @return the speed now, m/s (as {@link #getSpeedMps()}) */
    @Override
    public double speedMps() {
        return getSpeed();
    }

    /**
     * Runs a piece of constant acceleration from now until the speed is reached, then holds it (ignored off
     * the network).
     *
     * @param accelerationMps2 signed acceleration, m/s²
     * @param speedMps the speed to reach and hold, m/s, not negative
     */
    @Override
    public void driveMps(double accelerationMps2, double speedMps) {
        if (!isOnNetwork()) {
            return;
        }
        setMotion(accelerationMps2, speedMps);
    }

    /**
     * Runs a closed-form piece of the dynamics' plan exactly (ignored off the network).
     *
     * @param piece the motion from the present speed
     * @param durationS how long to run it, s
     */
    @Override
    public void drivePiece(MotionPiece piece, double durationS) {
        if (!isOnNetwork()) {
            return;
        }
        setExactMotion(piece, durationS);
    }

    /**
     * Runs a chain of closed-form pieces of the dynamics' plan exactly, to its end (ignored off the network).
     *
     * @param chain the motion from the present speed
     */
    @Override
    public void driveChain(MotionChain chain) {
        if (!isOnNetwork()) {
            return;
        }
        setExactChain(chain);
    }

    /** @return true while the train's authority ends at the moving reservation of the train ahead (moving block) */
    @Override
    public boolean stopFollowsTrainAhead() {
        return isOnNetwork() && !getMovementAuthority().endsAtFixedPlace();
    }

    /**
     * @param timeS a model time, s
     * @return how far the stop point at the rear of the train ahead moves on by then, m (see
     *     {@link TrainHost#stopAdvanceM}); NaN off the network or where it is not known
     */
    @Override
    public double stopAdvanceM(double timeS) {
        return isOnNetwork() ? getMovementAuthority().stopAdvanceM(timeS) : Double.NaN;
    }

    /**
     * @param fromS a model time, s
     * @param toS a later one, s
     * @return the speed of the stop point at the rear of the train ahead then, if it does not slow until {@code toS},
     *     m/s (see {@link TrainHost#stopSpeedIfNotSlowingMps}); NaN otherwise
     */
    @Override
    public double stopSpeedIfNotSlowingMps(double fromS, double toS) {
        return isOnNetwork() ? getMovementAuthority().stopSpeedIfNotSlowingMps(fromS, toS) : Double.NaN;
    }

    /**
     * @param on true to follow the train ahead by its motion, false to stop
     * @return true if the train now follows it so (see {@link TrainHost#followTrainAhead})
     */
    @Override
    public boolean followTrainAhead(boolean on) {
        return getMovementAuthority().followAhead(on && isOnNetwork());
    }

    @Override
    void trainAheadChangedMotion() {
        HostedTrain st = dynamicsState;
        if (st != null) {
            dynamics().trainAheadChanged(this, getModel().simulation().time());
        }
    }

    /** @return the polyline of the track under the head (what curves and gradients are registered on), or null off the network */
    @Override
    public Object trackKey() {
        return isOnNetwork() ? getTrack().shape() : null;
    }

    /** @return the head's offset from the START of its track, m (as {@link #getOffset()}) */
    @Override
    public double headOffsetM() {
        return getOffset();
    }

    /** @return true if the head runs from its track's START towards its END (as {@link #isMovingForward()}) */
    @Override
    public boolean headsTowardsTrackEnd() {
        return isMovingForward();
    }

    /** @return the route the train runs on, or null off the network (as {@link #getRoute()}) */
    @Override
    public TrackRoute wayRoute() {
        return getRoute();
    }

    /** @return the head's distance along the route, m (as {@link #getRouteDistance()}) */
    @Override
    public double wayDistanceM() {
        return getRouteDistance();
    }

    /** @return metres from the head to where it must stand: stop target or margin behind the train ahead */
    @Override
    public double stopDistanceM() {
        return distanceToStopM();
    }

    /** @return metres from the head to its stop target (a place that stays where it is), +∞ if none */
    @Override
    public double stopTargetDistanceM() {
        return distanceToStopTargetM();
    }

    /** @return true if the model is supervised at events: its looks and commands have the train planned again */
    @Override
    public boolean replansWhenStopNears() {
        return getModel().supervisesAtEvents();
    }

    /**
     * Schedules an exact re-plan by the dynamics of this train's simulation (one event, moved by each request).
     *
     * @param delayS delay, s, &gt;= 0
     * @return true
     */
    @Override
    public boolean requestReplanS(double delayS) {
        recalculation.reschedule(delayS);
        return true;
    }

    /** The event's action: it runs inside this train's simulation's main loop, so its dynamics is the current one. */
    private void recalculateNow() {
        dynamics().recalculate(this, getModel().simulation().time());
    }

    private void cancelRecalculation() {
        recalculation.cancel();
    }

    @Override
    void authorityGrew() {
        dynamics().authorityGrew(this, getModel().simulation().time());
    }

    @Override
    void lookedAtUnchanged() {
        dynamics().lookedAtUnchanged(this, getModel().simulation().time());
    }

    @Override
    double planHoldsWithoutLookUntilS() {
        double now = getModel().simulation().time();
        // Asked at every look at a follower's authority: most run no such piece, known from the state kept here.
        HostedTrain st = dynamicsState;
        return st == null || !st.runsFreeOfLead() ? now : dynamics().holdsWithoutLookUntilS(this, now);
    }

    @Override
    double maxSpeedMps() {
        return characteristics.maxSpeedMps();
    }

    @Override
    double nominalDecelerationMps2() {
        double other = -characteristics.vehicleResistance().forceN(0.0);
        return Math.max(0.05, -characteristics.braking().brakingAcceleration(other, characteristics.equivalentMassKg()));
    }

    @Override
    void left() {
        cancelRecalculation();
    }

    /** The dynamics of this train's own simulation, whatever thread or simulation is current. */
    TrainDynamics dynamics() {
        return getModel().simulation().attachment(TrainDynamics.class, TrainDynamics::new);
    }
}
