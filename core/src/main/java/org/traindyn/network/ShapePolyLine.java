package org.traindyn.network;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * An immutable line through two or more points, coordinates in metres (x, y, optionally z). Lengths
 * and offsets are measured along the line from its first point, in 3D when z is given.
 */
public final class ShapePolyLine {

    private final double[] x;
    private final double[] y;
    private final double[] z;
    private final boolean hasZ;
    // cumulative[i] = length from the first point to point i, in metres
    private final double[] cumulative;

    private ShapePolyLine(double[] x, double[] y, double[] z, boolean hasZ) {
        if (x.length < 2) {
            throw new IllegalArgumentException("a polyline needs at least 2 points, got " + x.length);
        }
        for (int i = 0; i < x.length; i++) {
            if (!Double.isFinite(x[i]) || !Double.isFinite(y[i]) || !Double.isFinite(z[i])) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "polyline coordinates must be finite numbers of metres: point %d is (%s, %s, %s)",
                        i, x[i], y[i], z[i]));
            }
        }
        this.x = x;
        this.y = y;
        this.z = z;
        this.hasZ = hasZ;
        this.cumulative = new double[x.length];
        for (int i = 1; i < x.length; i++) {
            cumulative[i] = cumulative[i - 1] + Math.sqrt(sq(x[i] - x[i - 1]) + sq(y[i] - y[i - 1]) + sq(z[i] - z[i - 1]));
        }
        if (!(length() > 0.0)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "a polyline must have a length > 0 m; all %d points are at (%s, %s, %s)", x.length, x[0], y[0], z[0]));
        }
    }

    private static double sq(double v) {
        return v * v;
    }

    /**
     * A polyline in the plane from coordinates {@code x0, y0, x1, y1, …} in metres.
     *
     * @param xy the coordinates in pairs
     * @return the polyline
     */
    public static ShapePolyLine of(double... xy) {
        Objects.requireNonNull(xy, "coordinates");
        if (xy.length % 2 != 0) {
            throw new IllegalArgumentException("x/y coordinates come in pairs, got " + xy.length + " numbers");
        }
        int n = xy.length / 2;
        double[] x = new double[n];
        double[] y = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = xy[2 * i];
            y[i] = xy[2 * i + 1];
        }
        return new ShapePolyLine(x, y, new double[n], false);
    }

    /**
     * A polyline in space from coordinates {@code x0, y0, z0, x1, y1, z1, …} in metres.
     *
     * @param xyz the coordinates in triples
     * @return the polyline
     */
    public static ShapePolyLine ofXYZ(double... xyz) {
        Objects.requireNonNull(xyz, "coordinates");
        if (xyz.length % 3 != 0) {
            throw new IllegalArgumentException("x/y/z coordinates come in triples, got " + xyz.length + " numbers");
        }
        int n = xyz.length / 3;
        double[] x = new double[n];
        double[] y = new double[n];
        double[] z = new double[n];
        for (int i = 0; i < n; i++) {
            x[i] = xyz[3 * i];
            y[i] = xyz[3 * i + 1];
            z[i] = xyz[3 * i + 2];
        }
        return new ShapePolyLine(x, y, z, true);
    }

    /**
     * A polyline through the given points.
     *
     * @param points the points, at least two
     * @return the polyline; it has z if any point has a z other than 0
     */
    public static ShapePolyLine of(List<Point> points) {
        Objects.requireNonNull(points, "points");
        int n = points.size();
        double[] x = new double[n];
        double[] y = new double[n];
        double[] z = new double[n];
        boolean anyZ = false;
        for (int i = 0; i < n; i++) {
            Point p = Objects.requireNonNull(points.get(i), "point " + i);
            x[i] = p.x;
            y[i] = p.y;
            z[i] = p.z;
            anyZ |= p.z != 0.0;
        }
        return new ShapePolyLine(x, y, z, anyZ);
    }

    /**
     * A polyline through the given points.
     *
     * @param points the points, at least two
     * @return the polyline
     */
    public static ShapePolyLine of(Point... points) {
        return of(List.of(points));
    }

    /**
     * The number of points.
     *
     * @return at least 2
     */
    public int pointCount() {
        return x.length;
    }

    /**
     * One of the points.
     *
     * @param i its index, 0 … {@link #pointCount()} − 1
     * @return the point
     */
    public Point point(int i) {
        return new Point(x[i], y[i], z[i]);
    }

    /**
     * All points, first to last.
     *
     * @return an unmodifiable list
     */
    public List<Point> points() {
        List<Point> list = new ArrayList<>(x.length);
        for (int i = 0; i < x.length; i++) {
            list.add(point(i));
        }
        return Collections.unmodifiableList(list);
    }

    /**
     * Whether the polyline was given z coordinates.
     *
     * @return true if 3D
     */
    public boolean hasZ() {
        return hasZ;
    }

    /**
     * The length along the line.
     *
     * @return the length in metres, &gt; 0
     */
    public double length() {
        return cumulative[cumulative.length - 1];
    }

    /**
     * The distance along the line from the first point to point {@code i}.
     *
     * @param i the point index
     * @return the offset in metres
     */
    public double offsetOfPoint(int i) {
        return cumulative[i];
    }

    /**
     * The point at a distance along the line from the first point.
     *
     * @param offsetM the offset in metres, 0 … {@link #length()}
     * @return the interpolated point
     */
    public Point pointAt(double offsetM) {
        double off = checkOffset(offsetM);
        int i = segmentAt(off);
        double seg = cumulative[i + 1] - cumulative[i];
        double f = seg > 0.0 ? (off - cumulative[i]) / seg : 0.0;
        return new Point(x[i] + f * (x[i + 1] - x[i]), y[i] + f * (y[i + 1] - y[i]), z[i] + f * (z[i + 1] - z[i]));
    }

    /**
     * The direction of the line at an offset, in the x-y plane, towards increasing offsets.
     *
     * @param offsetM the offset in metres, 0 … {@link #length()}
     * @return the angle in radians from the x axis, as {@link Math#atan2(double, double)}
     */
    public double headingAt(double offsetM) {
        int i = segmentAt(checkOffset(offsetM));
        // Repeated points make zero-length segments that have no direction: use a neighbour.
        int j = i;
        while (j < x.length - 2 && cumulative[j + 1] == cumulative[j]) {
            j++;
        }
        while (j > 0 && cumulative[j + 1] == cumulative[j]) {
            j--;
        }
        return Math.atan2(y[j + 1] - y[j], x[j + 1] - x[j]);
    }

    /**
     * The same line walked from its last point to its first.
     *
     * @return the reversed polyline
     */
    public ShapePolyLine reversed() {
        int n = x.length;
        double[] rx = new double[n];
        double[] ry = new double[n];
        double[] rz = new double[n];
        for (int i = 0; i < n; i++) {
            rx[i] = x[n - 1 - i];
            ry[i] = y[n - 1 - i];
            rz[i] = z[n - 1 - i];
        }
        return new ShapePolyLine(rx, ry, rz, hasZ);
    }

    private double checkOffset(double offsetM) {
        double len = length();
        // Offsets computed as length − something may miss the ends by a rounding error.
        double tol = 1e-9 * Math.max(1.0, len);
        if (!(offsetM >= -tol && offsetM <= len + tol)) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "offset %s m is outside the polyline [0, %s m]", offsetM, len));
        }
        return Math.min(Math.max(offsetM, 0.0), len);
    }

    /** Index i of the segment [i, i+1] holding the offset: the largest i with cumulative[i] <= offset. */
    private int segmentAt(double offsetM) {
        int lo = 0;
        int hi = x.length - 2;
        while (lo < hi) {
            int mid = (lo + hi + 1) >>> 1;
            if (cumulative[mid] <= offsetM) {
                lo = mid;
            } else {
                hi = mid - 1;
            }
        }
        return lo;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "ShapePolyLine[%d points, %.3f m, (%s, %s) → (%s, %s)]",
                x.length, length(), x[0], y[0], x[x.length - 1], y[y.length - 1]);
    }

    /** An immutable point, coordinates in metres. */
    public static final class Point {

        private final double x;
        private final double y;
        private final double z;

        private Point(double x, double y, double z) {
            this.x = x;
            this.y = y;
            this.z = z;
        }

        /**
         * A point in the plane (z = 0).
         *
         * @param xM x in metres
         * @param yM y in metres
         * @return the point
         */
        public static Point of(double xM, double yM) {
            return new Point(xM, yM, 0.0);
        }

        /**
         * A point in space.
         *
         * @param xM x in metres
         * @param yM y in metres
         * @param zM z in metres
         * @return the point
         */
        public static Point of(double xM, double yM, double zM) {
            return new Point(xM, yM, zM);
        }

        /** @return x in metres */
        public double x() {
            return x;
        }

        /** @return y in metres */
        public double y() {
            return y;
        }

        /** @return z in metres (0 in the plane) */
        public double z() {
            return z;
        }

        /**
         * The straight-line distance to another point.
         *
         * @param other the other point
         * @return the distance in metres
         */
        public double distanceTo(Point other) {
            return Math.sqrt(sq(x - other.x) + sq(y - other.y) + sq(z - other.z));
        }

        @Override
        public boolean equals(Object o) {
            if (!(o instanceof Point)) {
                return false;
            }
            Point p = (Point) o;
            return Double.compare(x, p.x) == 0 && Double.compare(y, p.y) == 0 && Double.compare(z, p.z) == 0;
        }

        @Override
        public int hashCode() {
            return Objects.hash(x, y, z);
        }

        @Override
        public String toString() {
            return z == 0.0 ? "(" + x + ", " + y + ")" : "(" + x + ", " + y + ", " + z + ")";
        }
    }
}
