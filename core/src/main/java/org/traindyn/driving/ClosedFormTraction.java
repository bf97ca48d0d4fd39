package org.traindyn.driving;

import static org.traindyn.driving.DrivingTolerances.BALANCE;
import static org.traindyn.driving.DrivingTolerances.CRAWL_MPS;

import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.motion.MotionLaw;
import org.traindyn.physics.motion.MotionPiece;
import org.traindyn.physics.motion.TractionWork;

/**
 * Full traction in closed form, where the forces have one (a tabulated tractive effort, a quadratic resistance, a
 * track resistance the same along each stretch between breakpoints): the piece is a chain of {@link MotionPiece}s,
 * one per segment of the effort's table and per stretch of track it runs through, and it ends at the first of the
 * closed-form times of its events, each found directly rather than by stepping: the limit, t(v); a breakpoint where
 * more than the track changes (a limit, a stop, a point of interest), t(s); the braking envelope met
 * ({@link ClosedFormEvents}); a halt, or a fall below {@link DrivingTolerances#CRAWL_MPS} (a stall); the time
 * allowed. A change of gradient alone is run through: the next stretch's law from the speed there. A whole segment
 * crossed from one table point to the next is a {@link ClosedFormLaws.Run} kept for its track resistance. A train
 * balanced at a table point (slowing above it, accelerating below) holds that speed.
 */
final class ClosedFormTraction {

    /** Relative difference up to which a law's acceleration is the equation's: rounding of the forces. */
    private static final double AGREEMENT = 1e-9;
    /** More parts than any piece of a line in range has (a table's segments on each of its stretches). */
    private static final int MAX_PARTS = 1_000_000;

    private final Cab cab;
    private final Cruise cruise;
    /** The time to the speed a part ends at, found with its distance. */
    private final double[] reachS = new double[1];
    /** The speed at a breakpoint, found with its time (and a scratch element). */
    private final double[] atBreakpoint = new double[2];

    /**
     * @param drivenWith the driver's cab
     * @param atConstantSpeed cruising at the balancing speed
     */
    ClosedFormTraction(Cab drivenWith, Cruise atConstantSpeed) {
        this.cab = drivenWith;
        this.cruise = atConstantSpeed;
    }

    /**
     * Full traction from the state until the limit, a breakpoint that is more than a change of gradient, the braking
     * envelope, a stall or the time allowed, in closed form.
     *
     * @param y state, advanced in place
     * @param limit the speed to accelerate to, m/s
     * @param maxDurationS the longest the piece may last, s
     * @param h the integration step, s: the piece's length where nothing ends it
     * @return the piece, or null where the forces have no closed form here (then integrate)
     */
    Piece fullPower(double[] y, double limit, double maxDurationS, double h) {
        Course course = cab.course;
        ClosedFormLaws laws = course.closedFormLaws();
        if (laws == null || !laws.tractionInClosedForm() || watchesLead(course)) {
            return null;
        }
        double s = y[MotionIntegrator.POSITION];
        double v = y[MotionIntegrator.SPEED];
        double nextM = cab.nextM;
        double permille = course.constantPermilleOver(s, nextM);
        if (Double.isNaN(permille)) {
            return null;
        }
        MotionEquation eq = course.equation();
        double a;
        course.limitTrackTo(nextM);
        try {
            a = eq.acceleration(DrivingMode.ACCELERATING, s, v);
            if (Traction.crawls(eq, s, v, a)) {
                return cab.finish(y, DrivingMode.ACCELERATING, 0.0, Piece.Ending.STALL);
            }
        } finally {
            course.limitTrackTo(Double.POSITIVE_INFINITY);
        }
        ClosedFormLaws.Segment segment = laws.segment(permille, laws.segmentAt(permille, v));
        MotionLaw law = segment.law;
        // The law must be the equation's at the state: a force model the laws do not know of (a subclass) shows here.
        if (!(Math.abs(law.accelerationMps2(v) - a) <= AGREEMENT * Math.max(1e-3, Math.abs(a)))) {
            return null;
        }
        double rate = 2.0 * law.halfSlopePerS(v);
        if (rate < 0.0 && v > 0.0 && Math.abs(a) <= -rate * BALANCE * v) {
            // At the balancing speed, within a billionth: on at it, exactly, as the integrated drive does.
            Piece p = cruise.fullPowerCruise(y, v, maxDurationS, rate, h);
            if (p != null) {
                return p;
            }
        }
        return chain(y, laws, permille, segment, limit, maxDurationS, h);
    }

    /** The chain of pieces through the table's segments and the track's stretches, until an event ends it. */
    private Piece chain(double[] y, ClosedFormLaws laws, double firstPermille, ClosedFormLaws.Segment first,
                        double limit, double maxDurationS, double h) {
        Course course = cab.course;
        Piece piece = cab.piece;
        double nextM = cab.nextM;
        double permille = firstPermille;
        double x = y[MotionIntegrator.POSITION];
        double u = y[MotionIntegrator.SPEED];
        double elapsed = 0.0;
        double work = 0.0;
        ClosedFormLaws.Segment segment = first;
        MotionLaw law = first.law;
        double force = first.forceN;
        double slope = first.slopeNsPerM;
        // Held at a table point where the train slows above it and accelerates below: the effort there, no slope.
        boolean balancedAtPoint = false;
        Piece.Ending ending = Piece.Ending.TIME;
        // Where every braking curve is one of the deceleration b, the train is on or above the envelope exactly where
        // s + v²/(2b) reaches the envelope's reach: no square root per part.
        double reach = course.brakingReachM();
        double twoB = 2.0 * course.constantDecelerationMps2();
        for (int parts = 0; parts < MAX_PARTS; parts++) {
            // From a table point the run through the whole segment is the stretch's own, kept.
            boolean atPoint = !balancedAtPoint && (u == law.lowSpeedMps() || u == law.highSpeedMps());
            boolean upwards = u == law.lowSpeedMps();
            // The piece's own f(v0), to the bit.
            double f0 = law.accelerationMps2(u);
            // The end the speed allows (a table point, the limit, the crawl speed, the halt), its distance first:
            // where the next breakpoint comes sooner, its time is the one solved for.
            double uEnd;
            Piece.Ending end;
            if (f0 > 0.0) {
                uEnd = law.highSpeedMps();
                end = Piece.Ending.EFFORT_CORNER;
                if (limit <= uEnd) {
                    uEnd = limit;
                    end = Piece.Ending.LIMIT_REACHED;
                }
            } else if (f0 < 0.0) {
                uEnd = law.lowSpeedMps();
                end = uEnd == 0.0 ? Piece.Ending.STALL : Piece.Ending.EFFORT_CORNER;
                if (u >= CRAWL_MPS && uEnd < CRAWL_MPS) {
                    // Slowing at full power below the crawl speed, towards a halt or a balance no railway runs at:
                    // a stall, where the integrated drive finds it at its next step.
                    uEnd = CRAWL_MPS;
                    end = Piece.Ending.STALL;
                }
            } else {
                uEnd = u;
                end = Piece.Ending.TIME;
            }
            boolean unreached = f0 == 0.0 || uEnd == Double.POSITIVE_INFINITY;
            double toBreakpoint = nextM - x;
            boolean run = false;
            boolean whole = false;
            MotionPiece m = null;
            double d = Double.POSITIVE_INFINITY;
            double tb = Double.POSITIVE_INFINITY;
            if (!unreached && toBreakpoint < shorterThanRunM(law, u, f0, uEnd)) {
                // The breakpoint comes first whatever the distance to the end speed is: that distance is not needed.
                m = law.from(u);
                tb = m.timeToDistanceS(toBreakpoint, atBreakpoint);
            }
            if (tb == Double.POSITIVE_INFINITY) {
                run = atPoint && segment.runs(upwards);
                m = run ? segment.runPiece(upwards) : m != null ? m : law.from(u);
                whole = run && end == Piece.Ending.EFFORT_CORNER;
                d = whole ? segment.runM(upwards)
                        : unreached ? Double.POSITIVE_INFINITY : m.distanceToSpeedM(uEnd, reachS);
                tb = d >= toBreakpoint && toBreakpoint < Double.POSITIVE_INFINITY
                        ? m.timeToDistanceS(toBreakpoint, atBreakpoint) : Double.POSITIVE_INFINITY;
            }
            double t;
            if (tb < Double.POSITIVE_INFINITY) {
                t = tb;
                d = toBreakpoint;
                uEnd = atBreakpoint[0];
                end = Piece.Ending.BREAKPOINT;
                whole = false;
            } else {
                t = whole ? segment.runS(upwards) : unreached ? Double.POSITIVE_INFINITY : reachS[0];
            }
            double left = maxDurationS - elapsed;
            if (t > left || t == Double.POSITIVE_INFINITY) {
                // The time allowed, or, where nothing ends the piece (a balance approached with no breakpoint
                // ahead), one step.
                t = Math.min(left, t == Double.POSITIVE_INFINITY ? Math.max(h - elapsed, 0.0) : t);
                uEnd = m.speedAtMps(t);
                d = m.distanceAtM(t);
                end = Piece.Ending.TIME;
                whole = false;
            }
            boolean met = Double.isNaN(reach) ? uEnd >= course.envelopeAt(x + d) : x + d + uEnd * uEnd / twoB >= reach;
            if (t > 0.0 && met) {
                double meet = ClosedFormEvents.brakingPointS(course, m, x, t);
                if (meet < t) {
                    t = meet;
                    uEnd = m.speedAtMps(meet);
                    d = m.distanceAtM(meet);
                    end = Piece.Ending.BRAKING_POINT;
                    whole = false;
                }
            }
            if (t > 0.0) {
                work += whole ? segment.runJ(upwards) : TractionWork.workJ(m, t, d, uEnd, force, slope);
                piece.addPart(m, elapsed, x, t);
                elapsed += t;
            }
            x = end == Piece.Ending.BREAKPOINT ? nextM : x + d;
            u = uEnd;
            ending = end;
            if (end == Piece.Ending.BREAKPOINT) {
                // Through a change of gradient alone, on the next stretch's law from the speed there.
                if (!course.passesThrough(nextM)) {
                    break;
                }
                double after = course.nextBreakpointAfter(x);
                double p = course.constantPermilleOver(x, after);
                if (Double.isNaN(p)) {
                    break;
                }
                course.locate(x);
                reach = course.brakingReachM();
                nextM = after;
                permille = p;
                segment = laws.segment(permille, laws.segmentAt(permille, u));
                law = segment.law;
                force = segment.forceN;
                slope = segment.slopeNsPerM;
                balancedAtPoint = false;
                continue;
            }
            if (end != Piece.Ending.EFFORT_CORNER) {
                break;
            }
            // On into the next segment, unless the effort there would turn the train back: balanced at the point.
            ClosedFormLaws.Segment next = laws.segment(permille, segment.index() + (f0 > 0.0 ? 1 : -1));
            if (next.law.accelerationMps2(u) * f0 > 0.0) {
                segment = next;
                law = next.law;
                force = next.forceN;
                slope = next.slopeNsPerM;
            } else {
                // The effort at the point itself, the reference of the segment above it.
                force = (f0 > 0.0 ? next : segment).forceN;
                slope = 0.0;
                law = MotionLaw.holding();
                balancedAtPoint = true;
            }
        }
        y[MotionIntegrator.POSITION] = x;
        y[MotionIntegrator.SPEED] = u;
        y[MotionIntegrator.WORK] += work;
        if (ending == Piece.Ending.STALL && u == 0.0) {
            cab.haltedInClosedForm(true);
        }
        return cab.finish(y, DrivingMode.ACCELERATING, elapsed, ending);
    }

    /**
     * A distance the run from a speed to another under a law is surely longer than: (v1² − v0²)/(2·max|f|), the
     * largest |f| on the band at its ends or its vertex, less a millionth for the rounding of the closed form.
     * Where the law has a root between them the run never ends, which this bound does not contradict.
     *
     * @return the distance, m (0 where no bound is found)
     */
    private static double shorterThanRunM(MotionLaw law, double fromMps, double f0, double toMps) {
        double lo = Math.min(fromMps, toMps);
        double hi = Math.max(fromMps, toMps);
        double largest = Math.max(Math.abs(f0), Math.abs(law.accelerationMps2(toMps)));
        double gamma = law.gammaPerM();
        if (gamma != 0.0) {
            // The vertex of f: where f' = 0, on the band's own axis (f is a quadratic in v).
            double vertex = law.referenceSpeedMps() - law.halfSlopePerS(law.referenceSpeedMps()) / gamma;
            if (vertex > lo && vertex < hi) {
                largest = Math.max(largest, Math.abs(law.accelerationMps2(vertex)));
            }
        }
        double bound = (hi - lo) * (hi + lo) / (2.0 * largest);
        return bound > 0.0 && bound < Double.POSITIVE_INFINITY ? bound * (1.0 - 1e-6) : 0.0;
    }

    /** A moving-block follower's lead braking point has no closed form here: such a drive is integrated. */
    private static boolean watchesLead(Course course) {
        return course.stopKind() == Course.StopKind.MOVING && !Double.isNaN(course.movingLeadS());
    }
}
