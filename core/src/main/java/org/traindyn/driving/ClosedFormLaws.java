package org.traindyn.driving;

import java.util.Arrays;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.motion.MotionLaw;
import org.traindyn.physics.motion.MotionPiece;
import org.traindyn.physics.motion.TractionWork;
import org.traindyn.physics.motion.TrainMotionLaws;

/**
 * The closed forms of one train's motion ({@link TrainMotionLaws}) kept for the stretches of its course, per track
 * resistance: the law of full power on each segment of the tractive-effort table, the law of braking, and the runs of
 * full power across a whole segment from one table point to the next (time, distance, work), which a train
 * accelerating or slowing through the table repeats on every stretch of that resistance. Filled as the course is
 * driven; one per {@link Course}; not thread-safe.
 */
final class ClosedFormLaws {

    private final TrainMotionLaws laws;
    private final boolean traction;
    private final boolean braking;
    /** Braking at a constant deceleration: the same law on every track. */
    private final boolean brakingIndependentOfTrack;
    private final double[] speedsMps;
    private final double[] forcesN;
    /** Open addressing on the resistance's bits and the segment: the segments a run goes through on each gradient. */
    private long[] keyBits;
    private int[] keySegment;
    private Segment[] entries;
    private int count;
    /** Braking on the stretch last asked about, and its resistance. */
    private double brakingPermille = Double.NaN;
    private MotionLaw brakingLaw;
    /** The time of a run, found with its distance. */
    private final double[] reachS = new double[1];

    private ClosedFormLaws(TrainMotionLaws laws) {
        this.laws = laws;
        this.traction = laws.tractionInClosedForm();
        this.braking = laws.braking(0.0) != null;
        MotionLaw level = braking ? laws.braking(0.0) : null;
        MotionLaw climb = braking ? laws.braking(1.0) : null;
        this.brakingIndependentOfTrack = braking && level.alphaMps2() == climb.alphaMps2()
                && level.betaPerS() == climb.betaPerS() && level.gammaPerM() == climb.gammaPerM();
        this.speedsMps = laws.tableSpeedsMps();
        this.forcesN = laws.tableForcesN();
        // Room for each segment on a few gradients before the table grows (it doubles as the run needs).
        int capacity = Integer.highestOneBit(Math.max(64, 8 * speedsMps.length) - 1) << 1;
        this.keyBits = new long[capacity];
        this.keySegment = new int[capacity];
        this.entries = new Segment[capacity];
    }

    /**
     * The closed forms of a train, on its tractive-effort table with the points that lie on the line through their
     * neighbours merged ({@link TrainMotionLaws#mergingCollinearPoints}).
     *
     * @param train the train
     * @return its closed forms, or null if neither full power nor braking has one
     */
    static ClosedFormLaws of(TrainModel train) {
        TrainMotionLaws l = TrainMotionLaws.of(train);
        boolean any = l.tractionInClosedForm() || l.braking(0.0) != null;
        return any ? new ClosedFormLaws(l.mergingCollinearPoints()) : null;
    }

    /** @return the number of points of the (merged) tractive-effort table */
    int tablePoints() {
        return speedsMps.length;
    }

    /** @return whether full power has closed forms */
    boolean tractionInClosedForm() {
        return traction;
    }

    /** @return whether full braking has closed forms */
    boolean brakingInClosedForm() {
        return braking;
    }

    /** @return whether full braking is the same whatever the track (a constant deceleration) */
    boolean brakingIndependentOfTrack() {
        return brakingIndependentOfTrack;
    }

    /** @return the last segment's index (above the table's last point) */
    int lastSegment() {
        return speedsMps.length - 1;
    }

    /**
     * The segment a speed lies in under full power; at a point of the table, the one the motion goes into (above it
     * if the train accelerates there, below if it slows), as {@link TrainMotionLaws#fullPower} says.
     *
     * @param trackPermille specific track resistance, N/kN
     * @param speedMps speed, m/s
     * @return the segment, −1 (below the first point) to {@link #lastSegment}
     */
    int segmentAt(double trackPermille, double speedMps) {
        int k = Arrays.binarySearch(speedsMps, speedMps);
        if (k < 0) {
            return -k - 2;
        }
        return segment(trackPermille, k).law.accelerationMps2(speedMps) < 0.0 ? k - 1 : k;
    }

    /**
     * @param trackPermille specific track resistance, N/kN
     * @param segment −1 to {@link #lastSegment}
     * @return full power on that segment of the table there
     */
    Segment segment(double trackPermille, int segment) {
        long bits = Double.doubleToLongBits(trackPermille);
        int mask = keyBits.length - 1;
        int i = hash(bits, segment) & mask;
        while (entries[i] != null) {
            if (keyBits[i] == bits && keySegment[i] == segment) {
                return entries[i];
            }
            i = (i + 1) & mask;
        }
        Segment made = new Segment(trackPermille, segment);
        keyBits[i] = bits;
        keySegment[i] = segment;
        entries[i] = made;
        if (++count * 4 > 3 * keyBits.length) {
            grow();
        }
        return made;
    }

    /**
     * @param trackPermille specific track resistance, N/kN
     * @return full service braking there, or null if it has no closed form
     */
    MotionLaw braking(double trackPermille) {
        if (!braking) {
            return null;
        }
        if (Double.compare(trackPermille, brakingPermille) != 0) {
            brakingLaw = laws.braking(trackPermille);
            brakingPermille = trackPermille;
        }
        return brakingLaw;
    }

    /** SplitMix64's finaliser of the key: a gradient of 2.0 ‰ has 51 zero bits, which must not all collide. */
    private static int hash(long bits, int segment) {
        long h = bits ^ (segment * 0x9E3779B97F4A7C15L);
        h = (h ^ (h >>> 30)) * 0xBF58476D1CE4E5B9L;
        h = (h ^ (h >>> 27)) * 0x94D049BB133111EBL;
        return (int) (h ^ (h >>> 31));
    }

    private void grow() {
        long[] oldBits = keyBits;
        int[] oldSegment = keySegment;
        Segment[] old = entries;
        keyBits = new long[2 * old.length];
        keySegment = new int[2 * old.length];
        entries = new Segment[2 * old.length];
        int mask = entries.length - 1;
        for (int k = 0; k < old.length; k++) {
            if (old[k] != null) {
                int i = hash(oldBits[k], oldSegment[k]) & mask;
                while (entries[i] != null) {
                    i = (i + 1) & mask;
                }
                keyBits[i] = oldBits[k];
                keySegment[i] = oldSegment[k];
                entries[i] = old[k];
            }
        }
    }

    /** Full power on one segment of the table, on a stretch of one track resistance. */
    final class Segment {
        /** The law. */
        final MotionLaw law;
        /** The tractive effort at the law's reference speed, N. */
        final double forceN;
        /** The slope of the tractive effort with speed on the segment, N·s/m. */
        final double slopeNsPerM;
        private final int index;
        /** The run through the whole segment upwards (from its lower point) and downwards, found when first asked. */
        private MotionPiece upPiece;
        private double upS = Double.NaN;
        private double upM;
        private double upJ = Double.NaN;
        private MotionPiece downPiece;
        private double downS = Double.NaN;
        private double downM;
        private double downJ = Double.NaN;

        private Segment(double permille, int segment) {
            this.index = segment;
            this.law = laws.fullPowerOnSegment(permille, segment);
            this.forceN = forcesN[Math.max(0, segment)];
            this.slopeNsPerM = segment < 0 || segment >= speedsMps.length - 1 ? 0.0
                    : (forcesN[segment + 1] - forcesN[segment]) / (speedsMps[segment + 1] - speedsMps[segment]);
        }

        /** @return the segment's index, −1 to {@link #lastSegment} */
        int index() {
            return index;
        }

        /**
         * The run at full power through the whole segment in a direction, from the point it enters at to the other.
         *
         * @param upwards from the lower point up (else from the upper point down)
         * @return whether the train gets through (not where a balancing speed lies in the band, there is no other
         *         point, or the lower one is at rest)
         */
        boolean runs(boolean upwards) {
            if (Double.isNaN(upwards ? upS : downS)) {
                find(upwards);
            }
            return (upwards ? upPiece : downPiece) != null;
        }

        /** @return the motion of the run in a direction ({@link #runs} first) */
        MotionPiece runPiece(boolean upwards) {
            return upwards ? upPiece : downPiece;
        }

        /** @return how long the run in a direction lasts, s */
        double runS(boolean upwards) {
            return upwards ? upS : downS;
        }

        /** @return how far it goes, m */
        double runM(boolean upwards) {
            return upwards ? upM : downM;
        }

        /** @return the traction work done on it, J (found when first asked: a run cut short by a breakpoint needs none) */
        double runJ(boolean upwards) {
            double w = upwards ? upJ : downJ;
            if (Double.isNaN(w)) {
                double to = upwards ? law.highSpeedMps() : law.lowSpeedMps();
                w = TractionWork.workJ(runPiece(upwards), runS(upwards), runM(upwards), to, forceN, slopeNsPerM);
                if (upwards) {
                    upJ = w;
                } else {
                    downJ = w;
                }
            }
            return w;
        }

        private void find(boolean upwards) {
            double from = upwards ? law.lowSpeedMps() : law.highSpeedMps();
            double to = upwards ? law.highSpeedMps() : law.lowSpeedMps();
            MotionPiece piece = null;
            double t = Double.POSITIVE_INFINITY;
            double d = Double.NaN;
            if (Double.isFinite(from) && Double.isFinite(to) && to != from && (upwards || to > 0.0)) {
                MotionPiece p = law.from(from);
                if ((upwards ? 1.0 : -1.0) * p.initialAccelerationMps2() > 0.0) {
                    double dd = p.distanceToSpeedM(to, reachS);
                    if (reachS[0] < Double.POSITIVE_INFINITY) {
                        t = reachS[0];
                        piece = p;
                        d = dd;
                    }
                }
            }
            if (upwards) {
                upPiece = piece;
                upS = t;
                upM = d;
            } else {
                downPiece = piece;
                downS = t;
                downM = d;
            }
        }
    }
}
