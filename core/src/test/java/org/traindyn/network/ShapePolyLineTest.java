package org.traindyn.network;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.EXACT;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.network.ShapePolyLine.Point;

class ShapePolyLineTest {

    @Test
    void lengthIsTheSumOfSegments() {
        ShapePolyLine p = ShapePolyLine.of(0, 0, 3, 4, 3, 10);
        assertEquals(3, p.pointCount());
        assertEquals(11.0, p.length(), EXACT);
        assertEquals(5.0, p.offsetOfPoint(1), EXACT);
        assertFalse(p.hasZ());
    }

    @Test
    void pointAtInterpolatesAlongSegments() {
        ShapePolyLine p = ShapePolyLine.of(0, 0, 3, 4, 3, 10);
        assertEquals(Point.of(0, 0), p.pointAt(0));
        assertEquals(1.5, p.pointAt(2.5).x(), EXACT);
        assertEquals(2.0, p.pointAt(2.5).y(), EXACT);
        assertEquals(Point.of(3, 4), p.pointAt(5));
        assertEquals(3.0, p.pointAt(8).x(), EXACT);
        assertEquals(7.0, p.pointAt(8).y(), EXACT);
        assertEquals(Point.of(3, 10), p.pointAt(11));
        assertEquals(Math.PI / 2, p.headingAt(8), EXACT);
        assertEquals(Math.atan2(4, 3), p.headingAt(1), EXACT);
    }

    @Test
    void offsetsOutsideTheLineAreRefused() {
        ShapePolyLine p = ShapePolyLine.of(0, 0, 10, 0);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> p.pointAt(10.5));
        assertTrue(e.getMessage().contains("10.5"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> p.pointAt(-1));
        assertThrows(IllegalArgumentException.class, () -> p.pointAt(Double.NaN));
        // a rounding error at the end is tolerated
        assertEquals(Point.of(10, 0), p.pointAt(10 + 1e-12));
    }

    @Test
    void zCountsInTheLength() {
        ShapePolyLine p = ShapePolyLine.ofXYZ(0, 0, 0, 3, 0, 4);
        assertTrue(p.hasZ());
        assertEquals(5.0, p.length(), EXACT);
        assertEquals(2.0, p.pointAt(2.5).z(), EXACT);
    }

    @Test
    void fromPointListAndReversed() {
        ShapePolyLine p = ShapePolyLine.of(List.of(Point.of(0, 0), Point.of(10, 0), Point.of(10, 5)));
        ShapePolyLine r = p.reversed();
        assertEquals(p.length(), r.length(), EXACT);
        assertEquals(Point.of(10, 5), r.point(0));
        assertEquals(p.pointAt(3), r.pointAt(12));
        assertEquals(List.of(Point.of(0, 0), Point.of(10, 0), Point.of(10, 5)), p.points());
    }

    @Test
    void repeatedPointsAreHarmless() {
        ShapePolyLine p = ShapePolyLine.of(0, 0, 5, 0, 5, 0, 5, 5);
        assertEquals(10.0, p.length(), EXACT);
        assertEquals(Point.of(5, 0), p.pointAt(5));
        assertEquals(5.0, p.pointAt(7).x(), EXACT);
        assertEquals(0.0, p.headingAt(2), EXACT);
    }

    @Test
    void badInputIsRefusedWithAReason() {
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ShapePolyLine.of(1, 2))
                .getMessage().contains("at least 2 points"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ShapePolyLine.of(0, 0, 1))
                .getMessage().contains("pairs"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ShapePolyLine.of(0, 0, Double.NaN, 1))
                .getMessage().contains("point 1"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> ShapePolyLine.of(2, 3, 2, 3, 2, 3))
                .getMessage().contains("length > 0"));
        assertThrows(IllegalArgumentException.class, () -> ShapePolyLine.ofXYZ(0, 0, 0, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> ShapePolyLine.of(0, 0, Double.POSITIVE_INFINITY, 0));
    }

    @Test
    void coordinatesAreCopied() {
        double[] xy = {0, 0, 10, 0};
        ShapePolyLine p = ShapePolyLine.of(xy);
        xy[2] = 99;
        assertEquals(10.0, p.length(), EXACT);
    }
}
