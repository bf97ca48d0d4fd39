package org.traindyn.host;

import org.traindyn.network.TrackRoute;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.motion.MotionChain;
import org.traindyn.physics.motion.MotionPiece;

/**
 * The host interface: what {@link org.traindyn.TrainDynamics} needs of whatever moves a train — our
 * {@link org.traindyn.DynTrain}, or a small adapter object beside each train of another tool (an AnyLogic train,
 * by composition: see {@code examples/anylogic/TrainDynAdapter.java}). Every name carries its unit
 * or is one no AnyLogic agent has, so that an adapter never overrides or collides with the agent's
 * own {@code getSpeed}/{@code setSpeed} overloads.
 *
 * <p>At each calculation {@link org.traindyn.TrainDynamics#calculateSpeeds(double)} reads the speed and where
 * the head is, plans the motion until the next calculation and calls {@link #driveMps(double, double)}
 * once. What else it does depends on the host's {@link #hostCapabilities()}: it asks a host that can be
 * planned again within a period for exact re-plans ({@link #requestReplanS}); it never tells a host
 * that cannot be set 0 m/s while moving to reach 0 m/s while it moves, and hands the stop at its
 * target to a host that can brake there by itself ({@link #brakeToStopTargetMps2}).
 *
 * <p>Units: metres, seconds, m/s, m/s²; offsets in metres or in pixels as the capabilities say.
 */
public interface TrainHost {

    /**
     * @return the train's characteristics (masses, traction, resistance, braking, length): usually an
     *     {@link org.traindyn.TrainCharacteristics}; read at every calculation, compared by identity
     */
    TrainModel trainCharacteristics();

    /** @return what this host can do; read once, when the train is added to the dynamics */
    HostCapabilities hostCapabilities();

    /** @return the present speed, m/s, not negative */
    double speedMps();

    /**
     * Changes the speed from the present one towards {@code speedMps} at the constant acceleration
     * given, then holds it until the next command. A host that changes its speed at once (the
     * paper's constant speed between calculations) may ignore the acceleration.
     *
     * @param accelerationMps2 signed acceleration, m/s² (negative to slow down; 0 with a speed equal to
     *                         the present one to hold it)
     * @param speedMps the speed to reach and hold, m/s, not negative; never 0 while the train moves if
     *                 {@link HostCapabilities#zeroSpeedWhileMoving()} is false
     */
    void driveMps(double accelerationMps2, double speedMps);

    /**
     * The object curves, gradients, tunnels and limits were registered on for the track under the
     * head: our {@link org.traindyn.network.ShapePolyLine}, or any object of the host tool (in
     * AnyLogic, the railway track itself).
     *
     * @return the registration key of the present track, or null if the train is on no known track
     */
    Object trackKey();

    /**
     * @return the head's distance from the start of its track, m (hosts that declare offsets in metres)
     * @throws UnsupportedOperationException if the host reports pixels
     */
    default double headOffsetM() {
        throw new UnsupportedOperationException(this + " reports offsets in pixels: read headOffsetPx()");
    }

    /**
     * @return the head's distance from the start of its track, pixels (hosts that declare offsets in pixels)
     * @throws UnsupportedOperationException if the host reports metres
     */
    default double headOffsetPx() {
        throw new UnsupportedOperationException(this + " reports offsets in metres: read headOffsetM()");
    }

    /** @return true if the head moves towards the end of its track (a registered gradient then counts as given) */
    default boolean headsTowardsTrackEnd() {
        return true;
    }

    /**
     * The way ahead as a route of our network, so that the dynamics sees curves, gradients, tunnels
     * and limits before the head reaches them. Hosts without one feel only the track under the head.
     *
     * @return the train's route, or null
     */
    default TrackRoute wayRoute() {
        return null;
    }

    /** @return the head's distance along {@link #wayRoute()}, m (NaN without a route) */
    default double wayDistanceM() {
        return Double.NaN;
    }

    /**
     * How far ahead the train must be standing still: its stop target or the end of the free track
     * ahead (the rear of the train in front, less a margin).
     *
     * @return distance from the head, m; +∞ if the train need not stop
     */
    default double stopDistanceM() {
        return Double.POSITIVE_INFINITY;
    }

    /**
     * How far ahead the train's stop target is: a place that stays where it is (the move's target,
     * the end of its movement authority), as opposed to one that may move (the rear of the train
     * ahead).
     *
     * @return distance from the head, m; at least {@link #stopDistanceM()}; +∞ if none
     */
    default double stopTargetDistanceM() {
        return stopDistanceM();
    }

    /**
     * Whether the host itself has the train planned again whenever its stop point or stop target may come nearer than
     * its plan counted on (a command, a shorter authority, a train ahead that changes its motion), as a network
     * supervised at events does: a calculation then leaves a train alone while its closed-form piece runs on, without
     * asking where it must stop. A host that does not say so (the default) is asked at every calculation.
     *
     * @return true if the host has the train planned again at every such change
     */
    default boolean replansWhenStopNears() {
        return false;
    }

    /**
     * Asks the host to call {@link org.traindyn.TrainDynamics#recalculate(TrainHost, double)} for this train after a
     * delay (a braking point, the required speed reached, a change of gradient inside the period).
     * Called only if {@link HostCapabilities#replanningWithinPeriod()} is true.
     *
     * @param delayS delay, s, not negative (0: at once, after the event that asked)
     * @return true if the host will do so
     */
    default boolean requestReplanS(double delayS) {
        return false;
    }

    /**
     * Hands the stop at the target to the host: from now on it keeps the last command until its
     * braking point, where braking at {@code decelerationMps2} from its speed then stands it exactly at
     * its stop target ({@link #stopTargetDistanceM()} ahead), and brakes there at that constant
     * deceleration (AnyLogic: TrainMoveTo's "decelerate and stop"). The dynamics gives the train no
     * further command until it stands still. Called only if
     * {@link HostCapabilities#stopAtTargetByDeceleration()} is true.
     *
     * @param decelerationMps2 the deceleration to brake with, m/s², &gt; 0: one the brakes guarantee all
     *                         the way to the target (or, if the braking point has passed, the one that
     *                         stands the train there from now on)
     */
    default void brakeToStopTargetMps2(double decelerationMps2) {
        throw new UnsupportedOperationException(this + " declares no stop of its own at the target");
    }

    /**
     * Runs a piece of the equation of motion in closed form from now for a time, then holds its end speed until the
     * next command: what the dynamics gives a host that declares {@link HostCapabilities#exactPieces()} instead of
     * a constant acceleration, so that its position and speed are the plan's at every instant, not only at the
     * piece's end. Called only if the host declares it.
     *
     * @param piece the motion from the present speed (time and distance from now)
     * @param durationS how long to run it, s, not negative
     */
    default void drivePiece(MotionPiece piece, double durationS) {
        throw new UnsupportedOperationException(this + " declares no exact pieces");
    }

    /**
     * Runs a chain of closed-form pieces from now to its end (full power through the segments of the tractive-effort
     * table and the changes of gradient it crosses), then holds its end speed until the next command: what the
     * dynamics gives a host that declares {@link HostCapabilities#exactPieces()}, so that one plan covers the whole
     * chain. Called only if the host declares it.
     *
     * @param chain the motion from the present speed (time and distance from now)
     */
    default void driveChain(MotionChain chain) {
        throw new UnsupportedOperationException(this + " declares no chains of exact pieces");
    }

    /**
     * Whether the train's authority ends at the moving reservation of the train ahead (moving block), so that its stop
     * point moves on with that train: the dynamics then plans it a period at a time even without a calculation
     * period. A host that does not know says false (the default).
     *
     * @return true while its stop point follows the train ahead
     */
    default boolean stopFollowsTrainAhead() {
        return false;
    }

    /**
     * How far the stop point, where it follows the train ahead ({@link #stopFollowsTrainAhead}), will have moved on
     * from where it is now by a later time, by the motion that train runs now: what a follower planned against the
     * motion of the train ahead is checked against. The answer counts only the track on which nothing else can come
     * between the two trains, and holds while that train's motion is the one it runs now; a host that says yes to
     * {@link #followTrainAhead} is told when it changes.
     *
     * @param timeS a model time, s, not before now
     * @return metres, &gt;= 0, nondecreasing in time; NaN if not known (the default)
     */
    default double stopAdvanceM(double timeS) {
        return Double.NaN;
    }

    /**
     * The speed of the stop point that follows the train ahead at a later time, if it never slows between that time
     * and another, by the motion that train runs now ({@link #stopAdvanceM}): with it a follower's plan is bounded
     * from below between two instants.
     *
     * @param fromS a model time, s, not before now
     * @param toS a later one, s
     * @return the speed at {@code fromS}, m/s; NaN if it may slow, or is not known (the default)
     */
    default double stopSpeedIfNotSlowingMps(double fromS, double toS) {
        return Double.NaN;
    }

    /**
     * Asks to be planned against the motion of the train ahead: to be asked for a re-plan
     * ({@link #requestReplanS}) whenever that train's motion changes, and to take over the track it releases behind
     * its rear at once. A host that cannot says false (the default).
     *
     * @param on true to follow the train ahead so, false to stop
     * @return true if the train now follows it so (always false for {@code on == false})
     */
    default boolean followTrainAhead(boolean on) {
        return false;
    }
}
