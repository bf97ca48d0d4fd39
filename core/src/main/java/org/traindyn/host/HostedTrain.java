package org.traindyn.host;

import org.traindyn.driving.Course;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.motion.TrainMotionLaws;

/**
 * A train registered with a {@link DynamicsEngine}: the driver's command, the host's declared capabilities and the
 * way it is commanded, the train's course, what the last calculation found, and whether it holds its speed. Its
 * state belongs to the engine; a {@link org.traindyn.DynTrain} keeps its own so that the engine finds it without a
 * lookup.
 */
public final class HostedTrain {

    final TrainHost train;
    /** The engine that moves it. */
    final DynamicsEngine dynamics;
    /** What the host declared when it was added. */
    final HostCapabilities capabilities;
    /** How the host is commanded: chosen from its capabilities when added, coarser once it refuses a re-plan. */
    HostCommands commands;
    double requiredMps;
    DrivingMode mode = DrivingMode.STOPPED;
    double positionAtCalculation;
    double speedAtCalculation;
    double lastTimeS = Double.NaN;
    /** True while the host brakes to its stop target by itself ({@link TrainHost#brakeToStopTargetMps2}). */
    boolean handedOver;
    /** False once removed, so that a calculation under way skips it without looking it up. */
    boolean registered = true;

    // The course the train was last planned on, and what it was made for.
    Course course;
    Object courseKey;
    boolean courseForward;
    long courseVersion = -1;
    TrainModel courseCharacteristics;

    /** The course's track resistance as the point mass feels it (null for the strip): what closed-form pieces read. */
    TrackResistance courseTrack;
    /** The closed-form laws of the train last planned, and the train they are of. */
    TrainMotionLaws laws;
    TrainModel lawsOf;

    // The closed-form piece it was last given to run to its end (see DynamicsEngine#pieceHolds).
    /**
     * When that piece ends, s (NaN: none), and its first mode. It was given by the last plan, so what it was planned
     * from is what that plan was ({@code planned...} below).
     */
    double pieceUntilS = Double.NaN;
    DrivingMode pieceMode;
    /**
     * True if that piece is a follower's run clear of the curve of its lead, planned again at its end: it needs
     * nothing of the authority until then (see DynamicsEngine#holdsWithoutLookUntilS).
     */
    boolean pieceFreeOfLead;
    /** True while its piece was planned against the motion of the train ahead, which it follows so. */
    boolean followsAhead;
    /** True once the train ahead it follows so has been given a new motion since this train was planned. */
    boolean aheadChanged;
    /**
     * Whether the calculation of this instant, still to come, was left to plan the train (its authority grew at that
     * instant): it then asks where the train must stop even of a host that replans when its stop nears.
     */
    boolean leftToCalculation;

    // The cruise it holds (see CruiseHold).
    /** True while the train holds its speed on a cruise that nothing can end before {@link #holdUntilS}. */
    boolean holding;
    /** When the hold began and when its cruise could end at the earliest, s. */
    double holdSinceS;
    double holdUntilS;
    /** The speed held, m/s. */
    double holdSpeedMps;
    /** Where the hold began on the route, m (NaN for a host without a route). */
    double holdFromM;
    /** Distances to the stop point and the stop target when the hold began, m. */
    double holdStopM;
    double holdTargetM;
    long holdCourseVersion;
    /** True while the hold is a follower's on the curve of its lead. */
    boolean leadHold;

    // When the last plan was made (NaN: none to compare with), and from what.
    double plannedAtS = Double.NaN;
    Object plannedRoute;
    double plannedFromM;
    double plannedSpeedMps;
    double plannedRequiredMps;
    long plannedVersion;
    double plannedToStopM;
    double plannedToTargetM;
    TrainModel plannedCharacteristics;

    HostedTrain(TrainHost train, DynamicsEngine dynamics) {
        this.train = train;
        this.dynamics = dynamics;
        this.capabilities = train.hostCapabilities();
        this.commands = HostCommands.of(capabilities, capabilities.replanningWithinPeriod());
        this.requiredMps = Math.max(0.0, train.speedMps());
    }

    /**
     * Whether the train runs a follower's whole piece clear of the curve of its lead, or planned against the motion of
     * the train ahead, planned again at its end: only
     * then may its plan need no look at its authority for a while ({@link DynamicsEngine#holdsWithoutLookUntilS}).
     *
     * @return true if so
     */
    public boolean runsFreeOfLead() {
        return pieceFreeOfLead || followsAhead;
    }

    /**
     * @param engine an engine
     * @return true if that engine moves this train (and it is still registered there)
     */
    public boolean isMovedBy(DynamicsEngine engine) {
        return dynamics == engine;
    }

    /** @return the host */
    public TrainHost host() {
        return train;
    }

    @Override
    public String toString() {
        return "hosted " + train;
    }
}
