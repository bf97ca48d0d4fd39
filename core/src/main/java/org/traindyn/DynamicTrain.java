package org.traindyn;

import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackRoute;

/**
 * The first host interface, kept so that hosts written against it still compile and run: it is a
 * {@link TrainHost} whose methods are given here in terms of the older names. New hosts implement
 * {@link TrainHost}: the older names ({@code getSpeed}, {@code setSpeed}, {@code getOffset}) are ones
 * every AnyLogic agent already has, so an AnyLogic train type must not implement this interface.
 * Whether such a host can be planned again within a period is learnt from the answers of
 * {@link #requestRecalculation(double)}, as before; a host that knows may declare it by overriding
 * {@link #hostCapabilities()}.
 *
 * <p>At every calculation {@link TrainDynamics#calculateSpeeds(double)} reads the speed and the
 * head's location, computes the motion until the next calculation, and calls
 * {@link #setAcceleration(double)} then {@link #setSpeed(double)}: the host must change its speed
 * from the present one towards the set speed at that constant acceleration, then hold it. Moving at
 * the set speed at once (hosts that ignore the acceleration) is the paper's simpler behaviour.
 *
 * <p>Units: metres, seconds, m/s, m/s².
 */
public interface DynamicTrain extends TrainHost {

    /** @return the train's characteristics (masses, traction, resistance, braking) */
    TrainCharacteristics getTrainCharacteristics();

    /** @return the present speed, m/s, not negative */
    double getSpeed();

    /**
     * The speed to reach with the acceleration set just before, and then to hold until the next call.
     *
     * @param speedMps speed, m/s, not negative
     */
    void setSpeed(double speedMps);

    /**
     * The constant acceleration with which to change from the present speed to the next set speed.
     *
     * @param accelerationMps2 signed acceleration, m/s² (negative to slow down)
     */
    default void setAcceleration(double accelerationMps2) {
    }

    /**
     * @return the polyline of the track under the head (the shape given to {@code addArc} and the
     *     like), or null if the train is on no known track
     */
    ShapePolyLine getTrackShape();

    /**
     * The object curves, gradients and tunnels were registered on for the track under the head:
     * our {@link ShapePolyLine} by default, or any object of the host tool (in AnyLogic, the
     * railway track itself, registered with {@link TrainDynamics#addArc(Object, int)}).
     *
     * @return the registration key of the present track, or null
     */
    default Object getTrackKey() {
        return getTrackShape();
    }

    /** @return the head's distance from the first point of {@link #getTrackShape()}, m */
    double getOffset();

    /** @return true if the head moves towards the shape's last point (a gradient then counts as given) */
    default boolean isMovingForward() {
        return true;
    }

    /**
     * The way ahead, so that the dynamics sees curves, gradients and tunnels before the head reaches
     * them. Hosts without one are looked at only on their present track.
     *
     * @return the train's route, or null
     */
    default TrackRoute getRoute() {
        return null;
    }

    /** @return the head's distance along {@link #getRoute()}, m (NaN without a route) */
    default double getRouteDistance() {
        return Double.NaN;
    }

    /**
     * How far ahead the train must be standing still: its stop target or the end of the free track
     * ahead. The dynamics brakes so as to stand there.
     *
     * @return distance from the head, m; +∞ if the train need not stop
     */
    default double getDistanceToStop() {
        return Double.POSITIVE_INFINITY;
    }

    /**
     * How far ahead the train must stand at a place that stays where it is (its stop target, the
     * end of its movement authority), as opposed to one that may move (the rear of the train
     * ahead). The dynamics brakes for such a place along the exact braking curve of the train's
     * braking model, and for a place that moves with a deceleration its brakes can always give.
     *
     * @return distance from the head, m; at least {@link #getDistanceToStop()}; +∞ if none
     */
    default double getDistanceToStopTarget() {
        return getDistanceToStop();
    }

    /**
     * Asks the host to call {@link TrainDynamics#recalculate(TrainHost, double)} for this train
     * after a delay, so that a change of driving mode inside a calculation period (a braking point,
     * reaching the required speed, the start of a curve) happens at its exact time.
     *
     * @param delayS delay, s, not negative (0: at once, after the event that asked)
     * @return true if the host will do so; false (the default) if it cannot
     */
    default boolean requestRecalculation(double delayS) {
        return false;
    }

    // ---------------------------------------------------------------- TrainHost in terms of the older names

    /** {@inheritDoc} Here: {@link #getTrainCharacteristics()}. */
    @Override
    default TrainCharacteristics trainCharacteristics() {
        return getTrainCharacteristics();
    }

    /**
     * {@inheritDoc} Here: 0 m/s at any time, offsets in metres, no stop of its own, and re-planning
     * learnt from the answers of {@link #requestRecalculation(double)}.
     */
    @Override
    default HostCapabilities hostCapabilities() {
        return HostCapabilities.LEARNT_FROM_REQUESTS;
    }

    /** {@inheritDoc} Here: {@link #getSpeed()}. */
    @Override
    default double speedMps() {
        return getSpeed();
    }

    /** {@inheritDoc} Here: {@link #setAcceleration(double)}, then {@link #setSpeed(double)}. */
    @Override
    default void driveMps(double accelerationMps2, double speedMps) {
        setAcceleration(accelerationMps2);
        setSpeed(speedMps);
    }

    /** {@inheritDoc} Here: {@link #getTrackKey()}. */
    @Override
    default Object trackKey() {
        return getTrackKey();
    }

    /** {@inheritDoc} Here: {@link #getOffset()}. */
    @Override
    default double headOffsetM() {
        return getOffset();
    }

    /** {@inheritDoc} Here: {@link #isMovingForward()}. */
    @Override
    default boolean headsTowardsTrackEnd() {
        return isMovingForward();
    }

    /** {@inheritDoc} Here: {@link #getRoute()}. */
    @Override
    default TrackRoute wayRoute() {
        return getRoute();
    }

    /** {@inheritDoc} Here: {@link #getRouteDistance()}. */
    @Override
    default double wayDistanceM() {
        return getRouteDistance();
    }

    /** {@inheritDoc} Here: {@link #getDistanceToStop()}. */
    @Override
    default double stopDistanceM() {
        return getDistanceToStop();
    }

    /** {@inheritDoc} Here: {@link #getDistanceToStopTarget()}. */
    @Override
    default double stopTargetDistanceM() {
        return getDistanceToStopTarget();
    }

    /** {@inheritDoc} Here: {@link #requestRecalculation(double)}. */
    @Override
    default boolean requestReplanS(double delayS) {
        return requestRecalculation(delayS);
    }
}
