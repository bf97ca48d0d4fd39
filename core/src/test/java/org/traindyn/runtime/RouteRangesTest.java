package org.traindyn.runtime;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.traindyn.testing.Refusals.assertRefused;

import org.junit.jupiter.api.Test;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.TunnelType;
import org.traindyn.units.Speed;

/**
 * A route refuses sections, stops and points of interest outside the documented ranges ({@link PhysicalRange},
 * README "Ranges of the inputs") with an IllegalArgumentException that names the field, the value and the range,
 * and accepts the bounds themselves.
 */
class RouteRangesTest {

    @Test
    void routeValuesOutsideTheirRangesAreRefused() {
        assertRefused(() -> Route.Section.of(0, 1e17, Speed.ofKmh(100), 0), "section end (m)",
                "between -10000000 m and 10000000 m", "1.0E17");
        assertRefused(() -> Route.Section.of(0, 0.001, Speed.ofKmh(100), 0), "at least 0.01 m after its start");
        assertRefused(() -> Route.Section.of(0, 100, Speed.ofKmh(1e-9), 0), "section speed limit (km/h)",
                "between 1 km/h and 600 km/h");
        assertRefused(() -> Route.Section.of(0, 100, Speed.ofKmh(100), 151), "section gradient (permille)",
                "between -150 permille and 150 permille");
        assertRefused(() -> Route.Section.of(0, 100, Speed.ofKmh(100), 0, 0.5, TunnelType.NONE),
                "section curve radius");
        assertRefused(() -> Route.builder("r").section(-9e6, 0, Speed.ofKmh(100), 0).section(0, 9e6, Speed.ofKmh(100), 0)
                .build(), "route 'r': length (m)", "1.8E7");
        assertRefused(() -> Route.builder("r").stop("s", 50, 1e300), "stop dwell (s)", "between 0 s and 86400 s");
        assertRefused(() -> Route.builder("r").section(0, 100, Speed.ofKmh(100), 0).stop("a", 50, 10).stop("b", 50, 20)
                .build(), "stops 'a' and 'b' are both at 50.0 m");
        assertRefused(() -> Route.builder("r").section(0, 100, Speed.ofKmh(100), 0)
                .pointOfInterest("p", 150, Route.Measure.FRONT).build(), "point of interest 'p' at 150.0 m lies outside");
        Route.Builder many = Route.builder("r");
        for (int i = 0; i < PhysicalRange.MAX_SECTIONS; i++) {
            many.section(i, i + 1, Speed.ofKmh(100), 0);
        }
        assertRefused(() -> many.section(1e5, 1e5 + 1, Speed.ofKmh(100), 0), "more than 100000 sections");
        // a 1 cm section at 10,000 km, whose length is computed with a rounding error, is in range
        assertEquals(0.01, Route.Section.of(1e7 - 0.01, 1e7, Speed.ofKmh(100), 0).lengthM(), 1e-8);
    }
}
