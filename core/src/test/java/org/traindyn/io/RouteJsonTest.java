package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.traindyn.testing.Tolerances.EXACT;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_KMH;

import java.io.IOException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.physics.TunnelType;
import org.traindyn.runtime.Route;

class RouteJsonTest {

    @TempDir
    Path dir;

    @Test
    void exampleFile() {
        Route r = RouteJson.read(Trains.example("route.json"));
        assertEquals("Example line", r.name());
        assertEquals(4, r.sections().size());
        assertEquals(10_000.0, r.lengthM());
        Route.Section climb = r.sections().get(1);
        assertEquals(120.0, climb.speedLimit().toKmh(), SPEED_ROUNDING_KMH);
        assertEquals(5.0, climb.gradientPermille());
        assertEquals(800.0, climb.curveRadiusM());
        assertEquals(TunnelType.DOUBLE_TRACK, r.sections().get(2).tunnel());
        assertEquals(0.0, r.sections().get(0).gradientPermille(), "gradient defaults to 0");
        assertEquals(1, r.stops().size());
        assertEquals(6000.0, r.stops().get(0).positionM());
        assertEquals(30.0, r.stops().get(0).dwellS());
        assertEquals(Route.Measure.REAR, r.pointsOfInterest().get(1).measuredAt());
    }

    @Test
    void roundTrips() throws IOException {
        assertRoundTrip(RouteJson.read(Trains.example("route.json")));
        for (Path src : Reference.files("railtoolkit/paths")) {
            assertRoundTrip(DataFiles.readRoute(src));
        }
    }

    private void assertRoundTrip(Route a) {
        Path f = dir.resolve("route.json");
        RouteJson.write(a, f);
        Route b = DataFiles.readRoute(f);
        assertEquals(a.name(), b.name());
        assertEquals(a.sections().size(), b.sections().size());
        for (int i = 0; i < a.sections().size(); i++) {
            Route.Section x = a.sections().get(i);
            Route.Section y = b.sections().get(i);
            assertEquals(x.startM(), y.startM());
            assertEquals(x.endM(), y.endM());
            assertEquals(x.speedLimit().toMps(), y.speedLimit().toMps(), EXACT);
            assertEquals(x.gradientPermille(), y.gradientPermille());
            assertEquals(x.curveRadiusM(), y.curveRadiusM());
            assertEquals(x.tunnel(), y.tunnel());
        }
        assertEquals(a.stops().size(), b.stops().size());
        for (int i = 0; i < a.stops().size(); i++) {
            assertEquals(a.stops().get(i).name(), b.stops().get(i).name());
            assertEquals(a.stops().get(i).positionM(), b.stops().get(i).positionM());
            assertEquals(a.stops().get(i).dwellS(), b.stops().get(i).dwellS());
        }
        assertEquals(a.pointsOfInterest().size(), b.pointsOfInterest().size());
        for (int i = 0; i < a.pointsOfInterest().size(); i++) {
            assertEquals(a.pointsOfInterest().get(i).name(), b.pointsOfInterest().get(i).name());
            assertEquals(a.pointsOfInterest().get(i).positionM(), b.pointsOfInterest().get(i).positionM());
            assertEquals(a.pointsOfInterest().get(i).measuredAt(), b.pointsOfInterest().get(i).measuredAt());
        }
    }
}
