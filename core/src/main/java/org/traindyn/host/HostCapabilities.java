package org.traindyn.host;

import java.util.Locale;
import org.traindyn.physics.Checks;

/**
 * What a host (the object that moves a train for {@link org.traindyn.TrainDynamics}, see {@link TrainHost})
 * declares it can do; {@link org.traindyn.TrainDynamics} drives each train accordingly. Immutable; change a
 * setting with the {@code withX} copies.
 *
 * <ul>
 *   <li><b>zero speed while moving</b>: can the host be told to reach 0 m/s while it moves? Our
 *       kernel can; AnyLogic's older help says "You cannot manually stop the train while it is
 *       moving". A host that cannot is never told 0 m/s while it moves: it stands at its stop target
 *       by its own stop (below), or otherwise reaches its target at the crawl speed.</li>
 *   <li><b>re-planning within a period</b>: can the host call {@link org.traindyn.TrainDynamics#recalculate} at a
 *       time the dynamics asks for ({@link TrainHost#requestReplanS})? If so it gets exact pieces
 *       (a braking point, a change of gradient at its exact time); if not it gets one acceleration
 *       and target speed per calculation period, the paper's behaviour.</li>
 *   <li><b>offsets</b>: in metres ({@link TrainHost#headOffsetM}), or in pixels
 *       ({@link TrainHost#headOffsetPx}) with the scale of the host's drawing.</li>
 *   <li><b>stop at the target with a deceleration</b>: can the host brake by itself to stand at its
 *       stop target, given the deceleration ({@link TrainHost#brakeToStopTargetMps2}), as AnyLogic's
 *       TrainMoveTo does with its finish option "decelerate and stop"?</li>
 * </ul>
 */
public final class HostCapabilities {

    /** Speed at which a host that cannot be stopped reaches its target by default, m/s (1.8 km/h, walking pace). */
    public static final double DEFAULT_CRAWL_SPEED_MPS = 0.5;

    private static final HostCapabilities PAPER = new HostCapabilities(true, false, false, Double.NaN, false,
            DEFAULT_CRAWL_SPEED_MPS, false);
    /** What {@link #kernelTrain()} gives: one for all trains (every DynTrain asks for it as it is registered). */
    private static final HostCapabilities KERNEL = PAPER.withReplanningWithinPeriod(true).withExactPieces(true);

    private final boolean zeroSpeedWhileMoving;
    private final boolean replanningWithinPeriod;
    private final boolean offsetsInPixels;
    private final double pixelsPerMetre;
    private final boolean stopAtTargetByDeceleration;
    private final double crawlSpeedMps;
    private final boolean exactPieces;

    private HostCapabilities(boolean zeroSpeedWhileMoving, boolean replanningWithinPeriod, boolean offsetsInPixels,
                             double pixelsPerMetre, boolean stopAtTargetByDeceleration, double crawlSpeedMps, boolean exactPieces) {
        this.zeroSpeedWhileMoving = zeroSpeedWhileMoving;
        this.replanningWithinPeriod = replanningWithinPeriod;
        this.offsetsInPixels = offsetsInPixels;
        this.pixelsPerMetre = pixelsPerMetre;
        this.stopAtTargetByDeceleration = stopAtTargetByDeceleration;
        this.crawlSpeedMps = crawlSpeedMps;
        this.exactPieces = exactPieces;
    }

    /**
     * The paper's host: it can be given any speed including 0 m/s, keeps one acceleration and target
     * speed for a whole period, reports offsets in metres and has no stop of its own.
     *
     * @return the capabilities
     */
    public static HostCapabilities paperHost() {
        return PAPER;
    }

    /**
     * A train of our kernel ({@link org.traindyn.DynTrain}): 0 m/s at any time, re-planned within a period, metres.
     *
     * @return the capabilities
     */
    public static HostCapabilities kernelTrain() {
        return KERNEL;
    }

    /**
     * An AnyLogic train as far as its help and public models tell: no 0 m/s while it moves, one
     * command per calculation period, offsets in pixels, and TrainMoveTo's "decelerate and stop".
     *
     * @param pixelsPerMetre the scale of the agent's space (AnyLogic's Scale element), pixels per metre
     * @return the capabilities
     */
    public static HostCapabilities anyLogicTrain(double pixelsPerMetre) {
        return PAPER.withZeroSpeedWhileMoving(false).withOffsetsInPixels(pixelsPerMetre)
                .withStopAtTargetByDeceleration(true);
    }

    /**
     * @param can true if the host may be told to reach 0 m/s while it moves
     * @return a copy with this setting
     */
    public HostCapabilities withZeroSpeedWhileMoving(boolean can) {
        return new HostCapabilities(can, replanningWithinPeriod, offsetsInPixels, pixelsPerMetre,
                stopAtTargetByDeceleration, crawlSpeedMps, exactPieces);
    }

    /**
     * @param can true if the host calls {@link org.traindyn.TrainDynamics#recalculate} when {@link TrainHost#requestReplanS} asks
     * @return a copy with this setting
     */
    public HostCapabilities withReplanningWithinPeriod(boolean can) {
        return new HostCapabilities(zeroSpeedWhileMoving, can, offsetsInPixels, pixelsPerMetre,
                stopAtTargetByDeceleration, crawlSpeedMps, exactPieces);
    }

    /** @return a copy whose host reports offsets in metres, {@link TrainHost#headOffsetM()} */
    public HostCapabilities withOffsetsInMetres() {
        return new HostCapabilities(zeroSpeedWhileMoving, replanningWithinPeriod, false, Double.NaN,
                stopAtTargetByDeceleration, crawlSpeedMps, exactPieces);
    }

    /**
     * @param pixels pixels per metre of the host's drawing, &gt; 0
     * @return a copy whose host reports offsets in pixels, {@link TrainHost#headOffsetPx()}
     */
    public HostCapabilities withOffsetsInPixels(double pixels) {
        return new HostCapabilities(zeroSpeedWhileMoving, replanningWithinPeriod, true,
                Checks.positive("pixels per metre", pixels), stopAtTargetByDeceleration, crawlSpeedMps, exactPieces);
    }

    /**
     * @param can true if the host brakes by itself to stand at its stop target ({@link TrainHost#brakeToStopTargetMps2})
     * @return a copy with this setting
     */
    public HostCapabilities withStopAtTargetByDeceleration(boolean can) {
        return new HostCapabilities(zeroSpeedWhileMoving, replanningWithinPeriod, offsetsInPixels, pixelsPerMetre,
                can, crawlSpeedMps, exactPieces);
    }

    /**
     * @param speedMps the speed at which a host that cannot be told 0 m/s while moving, and cannot stop
     *                 by itself, reaches its stop point (where its own block stops it), m/s, &gt; 0
     * @return a copy with this setting
     */
    public HostCapabilities withCrawlSpeedMps(double speedMps) {
        return new HostCapabilities(zeroSpeedWhileMoving, replanningWithinPeriod, offsetsInPixels, pixelsPerMetre,
                stopAtTargetByDeceleration, Checks.positive("crawl speed (m/s)", speedMps), exactPieces);
    }

    /** @return true if the host may be told to reach 0 m/s while it moves */
    public boolean zeroSpeedWhileMoving() {
        return zeroSpeedWhileMoving;
    }

    /** @return true if the host can be planned again within a calculation period */
    public boolean replanningWithinPeriod() {
        return replanningWithinPeriod;
    }

    /** @return true if the host reports offsets in pixels */
    public boolean offsetsInPixels() {
        return offsetsInPixels;
    }

    /** @return pixels per metre of the host's drawing (NaN for a host that reports metres) */
    public double pixelsPerMetre() {
        return pixelsPerMetre;
    }

    /** @return true if the host brakes by itself to stand at its stop target */
    public boolean stopAtTargetByDeceleration() {
        return stopAtTargetByDeceleration;
    }

    /**
     * @param can true if the host runs a piece of the equation of motion in closed form, and a chain of them, as it is
     *            given ({@link TrainHost#drivePiece}, {@link TrainHost#driveChain}), rather than a constant
     *            acceleration to the piece's end
     * @return a copy with this setting
     */
    public HostCapabilities withExactPieces(boolean can) {
        return new HostCapabilities(zeroSpeedWhileMoving, replanningWithinPeriod, offsetsInPixels, pixelsPerMetre,
                stopAtTargetByDeceleration, crawlSpeedMps, can);
    }

    /**
     * @return true if the host runs closed-form pieces of motion and chains of them exactly ({@link TrainHost#drivePiece},
     *     {@link TrainHost#driveChain})
     */
    public boolean exactPieces() {
        return exactPieces;
    }

    /** @return the speed at which a host that cannot stop reaches its stop point, m/s */
    public double crawlSpeedMps() {
        return crawlSpeedMps;
    }

    /**
     * The head's offset on its track in metres, whichever unit the host reports in.
     *
     * @param host a host with these capabilities
     * @return the offset, m
     */
    public double headOffsetM(TrainHost host) {
        return offsetsInPixels ? host.headOffsetPx() / pixelsPerMetre : host.headOffsetM();
    }

    /**
     * @param hostUnits a length in the host's offset unit
     * @return the length in metres
     */
    public double toMetres(double hostUnits) {
        return offsetsInPixels ? hostUnits / pixelsPerMetre : hostUnits;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "HostCapabilities[zero speed while moving %s, re-planning within a period"
                + " %s, offsets in %s, stop at target by deceleration %s, crawl %.2f m/s, exact pieces %s]", zeroSpeedWhileMoving,
                replanningWithinPeriod, offsetsInPixels ? pixelsPerMetre + " px/m" : "metres",
                stopAtTargetByDeceleration, crawlSpeedMps, exactPieces);
    }
}
