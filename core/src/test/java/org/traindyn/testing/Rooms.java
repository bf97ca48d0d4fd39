package org.traindyn.testing;

import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

/**
 * The library's rooms (packages under {@code org.traindyn}) and the rooms each may use (DESIGN.md, docs/architecture.md):
 * arrows point down only. "" is the root package, the paper's API. Checked on the sources
 * ({@code DependencyDirectionTest}) and on the built JAR's bytecode ({@code LibraryJarIT}).
 */
public final class Rooms {

    /** Each room and the rooms it may use. */
    public static final Map<String, Set<String>> MAY_USE = new TreeMap<>(Map.ofEntries(
            Map.entry("units", Set.of()),
            Map.entry("physics", Set.of("units")),
            Map.entry("physics.motion", Set.of("physics", "units")),
            Map.entry("physics.integration", Set.of("physics", "physics.motion", "units")),
            Map.entry("kernel", Set.of()),
            Map.entry("network", Set.of("units")),
            Map.entry("driving", Set.of("physics", "physics.integration", "physics.motion", "units")),
            Map.entry("runtime", Set.of("driving", "physics", "physics.integration", "physics.motion", "units")),
            Map.entry("dispatch", Set.of("network", "kernel", "units")),
            Map.entry("host", Set.of("driving", "network", "physics", "physics.integration", "physics.motion",
                    "units")),
            Map.entry("", Set.of("host", "dispatch", "driving", "network", "kernel", "physics",
                    "physics.integration", "physics.motion", "units")),
            Map.entry("blocks", Set.of("", "host", "dispatch", "network", "kernel", "physics", "units")),
            Map.entry("operations", Set.of("", "blocks", "host", "dispatch", "runtime", "network", "kernel",
                    "physics", "units")),
            Map.entry("io", Set.of("", "operations", "blocks", "runtime", "dispatch", "network", "physics",
                    "physics.integration", "units")),
            Map.entry("cli", Set.of("", "io", "operations", "blocks", "runtime", "dispatch", "network", "kernel",
                    "physics", "physics.integration", "units"))));

    private Rooms() {
    }

    /**
     * @param from a room
     * @param to another
     * @return true if code in {@code from} may use {@code to}
     */
    public static boolean mayUse(String from, String to) {
        return from.equals(to) || MAY_USE.getOrDefault(from, Set.of()).contains(to);
    }

    /**
     * @param packageName a Java package of the library, e.g. {@code org.traindyn.physics.integration}
     * @return its room, e.g. {@code physics.integration} ("" for {@code org.traindyn})
     */
    public static String roomOf(String packageName) {
        return packageName.equals("org.traindyn") ? "" : packageName.substring("org.traindyn.".length());
    }
}
