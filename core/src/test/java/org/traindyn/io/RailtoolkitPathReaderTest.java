package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_KMH;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.runtime.Route;

class RailtoolkitPathReaderTest {

    @Test
    void everyReferencePathLoads() throws IOException {
        for (Path f : Reference.files("railtoolkit/paths")) {
            Route r = RailtoolkitPathReader.read(f);
            assertTrue(r.lengthM() > 0, f.toString());
            assertTrue(r.stops().isEmpty(), "only the implicit final stop: " + f);
        }
    }

    @Test
    void constPath() {
        Route r = RailtoolkitPathReader.read(Reference.file("railtoolkit/paths/const.yaml"));
        assertEquals(1, r.sections().size(), "two rows make one section");
        Route.Section s = r.sections().get(0);
        assertEquals(0.0, s.startM());
        assertEquals(10_000.0, s.endM());
        assertEquals(160.0, s.speedLimit().toKmh(), SPEED_ROUNDING_KMH);
        assertEquals(0.0, s.gradientPermille());
        List<Route.PointOfInterest> p = r.pointsOfInterest();
        assertEquals(7, p.size());
        assertEquals("point_3", p.get(2).name());
        assertEquals(3333.3, p.get(2).positionM(), POSITION_ROUNDING_M);
        assertEquals(Route.Measure.REAR, p.get(2).measuredAt());
        assertEquals(Route.Measure.FRONT, p.get(0).measuredAt());
    }

    @Test
    void slopeAndSpeedPaths() {
        Route slope = RailtoolkitPathReader.read(Reference.file("railtoolkit/paths/slope.yaml"));
        assertEquals(11, slope.sections().size(), "12 rows, the last only marks the end");
        assertEquals(-10.0, slope.sections().get(6).gradientPermille(), "row [6000, 160, -10]");
        assertEquals(6000.0, slope.sections().get(6).startM());
        assertEquals(7000.0, slope.sections().get(6).endM());
        assertEquals(20.0, slope.sections().get(9).gradientPermille(), "row [8500, 160, 20]");
        Route speed = RailtoolkitPathReader.read(Reference.file("railtoolkit/paths/speed.yaml"));
        assertEquals(60.0, speed.sections().get(1).speedLimit().toKmh(), SPEED_ROUNDING_KMH, "row [3000, 60, 0]");
        assertEquals(120.0, speed.sections().get(8).speedLimit().toKmh(), SPEED_ROUNDING_KMH, "row [7000, 120, 0]");
        assertEquals(10_000.0, speed.endM());
    }

    @Test
    void realWorldPath() {
        Route r = RailtoolkitPathReader.read(Reference.file("railtoolkit/paths/realworld.yaml"));
        assertEquals(0.0, r.startM());
        assertEquals(101_800.0, r.endM());
        assertEquals(40.0, r.sections().get(0).speedLimit().toKmh(), SPEED_ROUNDING_KMH);
        assertEquals(2.0, r.sections().get(1).gradientPermille(), "row [318, 40, 2.0]");
        assertTrue(r.pointsOfInterest().isEmpty());
    }
}
