package org.traindyn.testing;

/**
 * The tolerances the tests compare with, each with its unit and why it is what it is. A tolerance stays close to what
 * the code achieves, so that a regression shows: where a comparison needs another, it is written where it is used,
 * with its reason. Those of the driving strategy itself are in {@code driving.DrivingTolerances}.
 */
public final class Tolerances {

    // ---------------------------------------------------------------- figures computed two ways

    /**
     * A figure the code computes exactly but for rounding (a factor, a deceleration, a speed in m/s, a point of a
     * polyline, an event's time of a closed form), in its own unit: a few ulps of figures up to 10^3, a few thousand
     * of figures of order 1.
     */
    public static final double EXACT = 1e-12;

    /**
     * A figure and the same figure computed in another order of the same arithmetic (a train read from a file and
     * built in Java, a sum of formulas), as a share of it: a few thousand ulps.
     */
    public static final double RELATIVE_ROUNDING = 1e-9;

    /**
     * Positions, lengths and offsets of track and trains, metres to tens of kilometres, computed two ways (a route's
     * distances against the sum of its tracks' lengths, an offset read back from a route distance, a file's figure
     * against what was read, a train standing exactly where it was sent), m: their rounding is 2e-12 m at 10 km; a
     * nanometre leaves room for sums of many terms and still shows any error of the code.
     */
    public static final double POSITION_ROUNDING_M = 1e-9;

    /**
     * Speeds computed two ways, or held by the driver (a limit, a required speed, the train's maximum), m/s: the
     * driver keeps to a speed it holds within 1e-9 m/s ({@code DrivingTolerances.SPEED_EPS_MPS}).
     */
    public static final double SPEED_ROUNDING_MPS = 1e-9;

    /** Speeds given in km/h and read back (a file's limit, a train's maximum times 3.6), km/h: rounding. */
    public static final double SPEED_ROUNDING_KMH = 1e-9;

    /**
     * Times computed two ways (an arrival as the sum of its phases, a departure as an arrival plus its dwell, the
     * same run on two mass models where they must agree), s: their rounding is a few 1e-13 s at an hour.
     */
    public static final double TIME_ROUNDING_S = 1e-9;

    /**
     * Forces read back from the figures they were given as (a table's point or a straight-line interpolation between
     * two, a sum of a formula's coefficients), where the test repeats the code's arithmetic, N: a few ulps of forces of
     * 10^3 to 10^6 N.
     */
    public static final double FORCE_ROUNDING_N = 1e-9;

    /**
     * Masses summed from a train's vehicles and loads, against the sum written in the test, kg: a few ulps of
     * 10^5 to 10^6 kg.
     */
    public static final double MASS_ROUNDING_KG = 1e-9;

    /**
     * Forces the library computes and the test computes independently (the curve, gradient and tunnel forces on a
     * train where it runs, an adhesion limit, a table interpolated by a reference implementation), N: a part in 10^11
     * of forces of 10^4 to 10^5 N, where the two orders of operations differ by rounding.
     */
    public static final double FORCE_N = 1e-6;

    // ---------------------------------------------------------------- what a run must keep to

    /**
     * A train at or below a speed limit along a calculated run (the running-time calculation at any step, mass model
     * and integrator; a DynTrain in a simulation), m/s: the tolerance on limits asked for in review of the
     * running-time calculation. The driver holds a limit to 1e-9 m/s; this allows the braking curve's accuracy and an
     * event located to 1e-10 s, and a trajectory written to 6 decimals.
     */
    public static final double LIMIT_MPS = 1e-6;

    /**
     * Where a train moved in a simulation stands, against its stop, its target or the train ahead's rear (the
     * safety margin behind it), m: its last calculation puts it there by an event, to far better than this (the
     * printed stop accuracies are 3.6e-12 m and less); a micrometre allows a host's own sums of its steps.
     */
    public static final double STOP_M = 1e-6;

    // ---------------------------------------------------------------- against published figures

    /**
     * A running time against a reference's (an exact solution, OSRD's published figure), as a share: DESIGN.md §8
     * asks for 0.05 % at default settings.
     */
    public static final double REFERENCE_TIME_SHARE = 5e-4;

    /**
     * A time printed to the millisecond (the command line's JSON, SUMO's exit-time files), or written so in a test,
     * against the double it stands for, s: half a millisecond.
     */
    public static final double PRINTED_TO_MS_S = 5e-4;

    private Tolerances() {
    }
}
