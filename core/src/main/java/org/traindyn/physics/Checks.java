package org.traindyn.physics;

/** Argument checks whose messages name the field and the offending value. */
public final class Checks {

    private Checks() {
    }

    /**
     * Refuses NaN and infinite values.
     *
     * @param field name of the field, with its unit
     * @param value the value
     * @return the value
     */
    public static double finite(String field, double value) {
        if (!Double.isFinite(value)) {
            throw new IllegalArgumentException(field + " must be a finite number, was " + value);
        }
        return value;
    }

    /**
     * Refuses values that are not strictly positive (and NaN).
     *
     * @param field name of the field, with its unit
     * @param value the value
     * @return the value
     */
    public static double positive(String field, double value) {
        if (!(value > 0.0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(field + " must be > 0, was " + value);
        }
        return value;
    }

    /**
     * Refuses negative values (and NaN).
     *
     * @param field name of the field, with its unit
     * @param value the value
     * @return the value
     */
    public static double notNegative(String field, double value) {
        if (!(value >= 0.0) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(field + " must be >= 0, was " + value);
        }
        return value;
    }

    /**
     * Refuses values below a bound (and NaN).
     *
     * @param field name of the field, with its unit
     * @param value the value
     * @param min the smallest value allowed
     * @return the value
     */
    public static double atLeast(String field, double value, double min) {
        if (!(value >= min) || Double.isInfinite(value)) {
            throw new IllegalArgumentException(field + " must be >= " + min + ", was " + value);
        }
        return value;
    }

    /**
     * Refuses null references.
     *
     * @param field name of the field
     * @param value the value
     * @param <T> its type
     * @return the value
     */
    public static <T> T notNull(String field, T value) {
        if (value == null) {
            throw new IllegalArgumentException(field + " is required");
        }
        return value;
    }
}
