package org.traindyn.units;

import java.util.Locale;

/**
 * An immutable speed, stored in metres per second, created and read in the unit the caller names.
 *
 * <p>Speeds are never negative and never NaN: a train standing still has {@link #ZERO}.
 */
public final class Speed implements Comparable<Speed> {

    /** A train at rest. */
    public static final Speed ZERO = new Speed(0.0);

    private static final double KMH_PER_MPS = 3.6;

    private final double metresPerSecond;

    private Speed(double metresPerSecond) {
        this.metresPerSecond = metresPerSecond;
    }

    /**
     * A speed given in metres per second.
     *
     * @param metresPerSecond speed, m/s, finite and not negative
     * @return the speed
     * @throws IllegalArgumentException if the value is negative, NaN or infinite
     */
    public static Speed ofMps(double metresPerSecond) {
        if (!(metresPerSecond >= 0.0) || Double.isInfinite(metresPerSecond)) {
            throw new IllegalArgumentException("speed must be finite and >= 0 m/s, was " + metresPerSecond);
        }
        return metresPerSecond == 0.0 ? ZERO : new Speed(metresPerSecond);
    }

    /**
     * A speed given in kilometres per hour.
     *
     * @param kilometresPerHour speed, km/h, finite and not negative
     * @return the speed
     * @throws IllegalArgumentException if the value is negative, NaN or infinite
     */
    public static Speed ofKmh(double kilometresPerHour) {
        if (!(kilometresPerHour >= 0.0) || Double.isInfinite(kilometresPerHour)) {
            throw new IllegalArgumentException("speed must be finite and >= 0 km/h, was " + kilometresPerHour);
        }
        return ofMps(kilometresPerHour / KMH_PER_MPS);
    }

    /** @return this speed in metres per second */
    public double toMps() {
        return metresPerSecond;
    }

    /** @return this speed in kilometres per hour */
    public double toKmh() {
        return metresPerSecond * KMH_PER_MPS;
    }

    /**
     * The lower of two speeds.
     *
     * @param other the other speed
     * @return this or {@code other}, whichever is lower
     */
    public Speed min(Speed other) {
        return other.metresPerSecond < metresPerSecond ? other : this;
    }

    @Override
    public int compareTo(Speed other) {
        return Double.compare(metresPerSecond, other.metresPerSecond);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Speed && Double.compare(((Speed) o).metresPerSecond, metresPerSecond) == 0;
    }

    @Override
    public int hashCode() {
        return Double.hashCode(metresPerSecond);
    }

    /** @return a readable form in km/h and m/s, e.g. {@code "160.0 km/h (44.444 m/s)"} */
    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%.1f km/h (%.3f m/s)", toKmh(), metresPerSecond);
    }
}
