package org.traindyn.physics;

import java.math.BigDecimal;
import java.math.MathContext;

/**
 * The range of physically sensible values of one input quantity, in the unit it names, and the check
 * that refuses a value outside it. The constants are the library's documented input ranges (docs/formats.md,
 * "Ranges of the inputs", which gives the reason for each bound): wide enough for every real railway
 * vehicle and line, narrow enough that no value in range overflows the arithmetic or makes the work
 * of a calculation explode. Every file reader, the command line and the builders of
 * {@code TrainCharacteristics}, {@code Vehicle} and {@code Route} check against the same constants.
 */
public final class PhysicalRange {

    /** Empty mass of one vehicle, kg: a track trolley (0.1 t) up to a whole train given as one vehicle. */
    public static final PhysicalRange VEHICLE_MASS_KG = new PhysicalRange("kg", 100.0, 1.0e8);
    /** Load carried by one vehicle, kg. */
    public static final PhysicalRange LOAD_KG = new PhysicalRange("kg", 0.0, 1.0e8);
    /** A part of a mass (the driven or carrying mass of a traction unit, the mass a resistance applies to), kg. */
    public static final PhysicalRange PART_MASS_KG = new PhysicalRange("kg", 0.0, 1.0e8);
    /** Total (loaded) mass of a train, kg: up to 100,000 t (the heaviest train ever run, 2001: 99,734 t). */
    public static final PhysicalRange TRAIN_MASS_KG = new PhysicalRange("kg", 100.0, 1.0e8);
    /** Rotating-mass factor ρ: 1 (no rotating masses) to 2 (real vehicles: 1.02 to about 1.3). */
    public static final PhysicalRange ROTATING_MASS_FACTOR = new PhysicalRange("", 1.0, 2.0);
    /** Length of a vehicle or a train, m: up to 10 km (the longest trains ever run: 7.3 km). */
    public static final PhysicalRange LENGTH_M = new PhysicalRange("m", 1.0, 1.0e4);
    /** A speed limit or maximum speed, km/h: walking pace down to 1 km/h, up to 600 km/h (record 574.8 km/h). */
    public static final PhysicalRange SPEED_LIMIT_KMH = new PhysicalRange("km/h", 1.0, 600.0);
    /** A speed of a tractive-effort table, km/h. */
    public static final PhysicalRange TABLE_SPEED_KMH = new PhysicalRange("km/h", 0.0, 600.0);
    /** A tractive effort, N: up to 10 MN (eight heavy-haul locomotives together give about 6 MN). */
    public static final PhysicalRange TRACTIVE_EFFORT_N = new PhysicalRange("N", 0.0, 1.0e7);
    /** Braking deceleration, m/s²: 0.01 (a freight train's weakest service braking is about 0.1) to 5 (emergency braking with track brakes reaches about 3). */
    public static final PhysicalRange BRAKING_DECELERATION_MPS2 = new PhysicalRange("m/s^2", 0.01, 5.0);
    /** Constant braking force, N: what gives 0.01 to 5 m/s² to the lightest and heaviest trains in range. */
    public static final PhysicalRange BRAKING_FORCE_N = new PhysicalRange("N", 1.0, 5.0e8);
    /** Davis A, N: up to 20 ‰ of the heaviest train's weight. */
    public static final PhysicalRange DAVIS_A_N = new PhysicalRange("N", 0.0, 2.0e7);
    /** Davis B, N·s/m: ±0.1 ‰ per km/h of the heaviest train's weight (some fits give a small negative B). */
    public static final PhysicalRange DAVIS_B_NS_PER_M = new PhysicalRange("N s/m", -4.0e5, 4.0e5);
    /** Davis C, N·s²/m²: real trains 5 to about 100; a hundredfold margin. */
    public static final PhysicalRange DAVIS_C_NS2_PER_M2 = new PhysicalRange("N s^2/m^2", 0.0, 1.0e4);
    /** A specific base or rolling resistance, ‰ (N/kN): real vehicles 0.5 to 5, starting freight trains up to 10. */
    public static final PhysicalRange BASE_RESISTANCE_PERMILLE = new PhysicalRange("permille", 0.0, 20.0);
    /** A specific air-resistance coefficient, ‰ at the formula's reference speed: real vehicles 0.2 to 10. */
    public static final PhysicalRange AIR_RESISTANCE_PERMILLE = new PhysicalRange("permille", 0.0, 100.0);
    /** The linear coefficient of a specific resistance, ‰ per km/h. */
    public static final PhysicalRange LINEAR_RESISTANCE_PERMILLE_PER_KMH = new PhysicalRange("permille per km/h", -0.1, 0.1);
    /** The quadratic coefficient of a specific resistance, ‰ per (km/h)²: real trains 0.0002 to 0.0015. */
    public static final PhysicalRange QUADRATIC_RESISTANCE_PERMILLE_PER_KMH2 = new PhysicalRange("permille per (km/h)^2", 0.0, 0.01);
    /** A position along a line (chainage), m: ±10,000 km (the Trans-Siberian's chainage ends at 9,289 km). */
    public static final PhysicalRange POSITION_M = new PhysicalRange("m", -1.0e7, 1.0e7);
    /** Length of a route, m: up to 10,000 km. */
    public static final PhysicalRange ROUTE_LENGTH_M = new PhysicalRange("m", 0.01, 1.0e7);
    /** Length of one section of a route, m: from 1 cm (below any survey's precision). */
    public static final PhysicalRange SECTION_LENGTH_M = new PhysicalRange("m", 0.01, 1.0e7);
    /** Gradient, ‰, uphill positive: steeper than any adhesion line (Lisbon's tram line 28: 135 ‰). */
    public static final PhysicalRange GRADIENT_PERMILLE = new PhysicalRange("permille", -150.0, 150.0);
    /** Curve radius, m (0, straight track, is allowed besides): a radius over 1,000 km is no curve. */
    public static final PhysicalRange CURVE_RADIUS_M = new PhysicalRange("m", 1.0, 1.0e6);
    /** Dwell time at a stop, s: up to a day. */
    public static final PhysicalRange DWELL_S = new PhysicalRange("s", 0.0, 86_400.0);
    /** Longest integration step of a running-time calculation, s: the work grows as 1/step, and 2 s is already within 0.05 %. */
    public static final PhysicalRange STEP_S = new PhysicalRange("s", 0.01, 60.0);

    /** Most vehicles in a train (the longest trains ever run had 682 wagons and 8 locomotives). */
    public static final int MAX_VEHICLES = 1_000;
    /** Most points of a tractive-effort table (a 0.1 km/h grid up to 600 km/h has 6,001). */
    public static final int MAX_TABLE_POINTS = 10_000;
    /** Most sections of a route (10,000 km with a change of limit or gradient every 100 m). */
    public static final int MAX_SECTIONS = 100_000;
    /** Most stops of a route. */
    public static final int MAX_STOPS = 100_000;
    /** Most points of interest of a route. */
    public static final int MAX_POINTS_OF_INTEREST = 100_000;

    /**
     * Bounds are compared with this relative slack, so that a bound converted between units, or a section length
     * computed from two positions near 10,000 km (whose spacing is 2e-9 m), still passes.
     */
    private static final double SLACK = 1e-6;

    private final String unit;
    private final double min;
    private final double max;

    private PhysicalRange(String unit, double min, double max) {
        this.unit = unit;
        this.min = min;
        this.max = max;
    }

    /**
     * A range of another quantity than the library's own (an application's settings), checked and
     * described the same way.
     *
     * @param unit the unit of the bounds ("" for a pure number)
     * @param min the smallest value allowed
     * @param max the largest value allowed, not below min
     * @return the range
     */
    public static PhysicalRange of(String unit, double min, double max) {
        if (!(min <= max) || !Double.isFinite(min) || !Double.isFinite(max)) {
            throw new IllegalArgumentException("a range needs finite bounds min <= max, was " + min + ", " + max);
        }
        return new PhysicalRange(unit == null ? "" : unit, min, max);
    }

    /** @return the smallest value allowed, in {@link #unit()} */
    public double min() {
        return min;
    }

    /** @return the largest value allowed, in {@link #unit()} */
    public double max() {
        return max;
    }

    /** @return the unit of the bounds ("" for a pure number) */
    public String unit() {
        return unit;
    }

    /**
     * Whether a value lies in the range (NaN and infinities never do).
     *
     * @param value the value, in {@link #unit()}
     * @return whether it is allowed
     */
    public boolean contains(double value) {
        return value >= min - SLACK * Math.abs(min) && value <= max + SLACK * Math.abs(max);
    }

    /**
     * Refuses a value outside the range.
     *
     * @param field what the value is, for the message (with the unit, e.g. {@code "vehicle 'loco' mass (kg)"})
     * @param value the value, in {@link #unit()}
     * @return the value
     * @throws IllegalArgumentException naming the field, the value and the range
     */
    public double check(String field, double value) {
        if (!contains(value)) {
            throw new IllegalArgumentException(field + " " + refusal(value, 1.0, unit));
        }
        return value;
    }

    /**
     * The reason a value is refused, in another unit than the range's (a file's field in t when the
     * range is in kg): {@code "must be between 0.1 t and 100000 t, was 1.0E30 t"}.
     *
     * @param value the value as given, in {@code givenUnit}
     * @param rangeUnitsPerGivenUnit how many of the range's units one given unit is (1000 for t against kg)
     * @param givenUnit the unit of the value as given ("" for a pure number)
     * @return the reason, without the field
     */
    public String refusal(double value, double rangeUnitsPerGivenUnit, String givenUnit) {
        return "must be " + describe(rangeUnitsPerGivenUnit, givenUnit) + ", was " + value + suffix(givenUnit);
    }

    /**
     * The range in words: {@code "between 1 km/h and 600 km/h"}.
     *
     * @param rangeUnitsPerGivenUnit how many of the range's units one unit of the description is
     * @param givenUnit the unit of the description
     * @return the words
     */
    public String describe(double rangeUnitsPerGivenUnit, String givenUnit) {
        return "between " + format(min / rangeUnitsPerGivenUnit) + suffix(givenUnit) + " and "
                + format(max / rangeUnitsPerGivenUnit) + suffix(givenUnit);
    }

    @Override
    public String toString() {
        return describe(1.0, unit);
    }

    private static String suffix(String unit) {
        return unit.isEmpty() ? "" : " " + unit;
    }

    /** A bound without rounding noise: 166.666666667 for 600 km/h in m/s, 100000000 for 1e8. */
    static String format(double x) {
        if (x == 0.0) {
            return "0";
        }
        BigDecimal d = new BigDecimal(x).round(new MathContext(12)).stripTrailingZeros();
        return Math.abs(x) >= 1e-6 && Math.abs(x) < 1e15 ? d.toPlainString() : d.toString();
    }
}
