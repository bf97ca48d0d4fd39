package org.traindyn;

import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackRoute;

/**
 * What {@link TrainDynamics} needs of a train to move it by the dynamics: its characteristics, its
 * speed, where its head is, and a way to tell it the speed to run at. Our {@link DynTrain}
 * implements it; so can a train class of another tool (an AnyLogic {@code Train} subclass) that
 * does not extend ours.
 *
 * <p>At every calculation {@link TrainDynamics#calculateSpeeds(double)} reads the speed and the
 * head's location, computes the motion until the next calculation, and calls
 * {@link #setAcceleration(double)} then {@link #setSpeed(double)}: the host must change its speed
 * from the present one towards the set speed at that constant acceleration, then hold it. Moving at
 * the set speed at once (hosts that ignore the acceleration) is the paper's simpler behaviour.
 *
 * <p>Units: metres, seconds, m/s, m/s².
 */
public interface DynamicTrain {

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
     * Asks the host to call {@link TrainDynamics#recalculate(DynamicTrain, double)} for this train
     * after a delay, so that a change of driving mode inside a calculation period (a braking point,
     * reaching the required speed, the start of a curve) happens at its exact time.
     *
     * @param delayS delay, s, not negative (0: at once, after the event that asked)
     * @return true if the host will do so; false (the default) if it cannot
     */
    default boolean requestRecalculation(double delayS) {
        return false;
    }
}
