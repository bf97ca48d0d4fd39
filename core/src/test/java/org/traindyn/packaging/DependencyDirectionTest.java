package org.traindyn.packaging;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.traindyn.testing.Rooms;

/**
 * The library's rooms and who may use whom (DESIGN.md, docs/architecture.md): arrows point down only. The physics
 * knows nothing of the kernel, the network or dispatching, the kernel knows no physics, the library knows no
 * example. Checked on every reference to another package of ours in the main code (imports and names written in
 * full, outside comments).
 */
class DependencyDirectionTest {

    private static final Path MAIN = Path.of("core", "src", "main", "java", "org", "traindyn");
    private static final Pattern REFERENCE = Pattern.compile("\\borg\\.traindyn\\.((?:[a-z]\\w*\\.)*)[A-Z]");

    private static final Map<String, Set<String>> MAY_USE = Rooms.MAY_USE;

    private static String roomOf(Path file) {
        Path dir = MAIN.relativize(file.getParent());
        return dir.toString().replace(java.io.File.separatorChar, '.');
    }

    /** The source without comments and string literals, so that only code references count. */
    private static String code(String source) {
        return source.replaceAll("(?s)/\\*.*?\\*/", " ").replaceAll("//[^\\n]*", " ")
                .replaceAll("\"(?:[^\"\\\\\\n]|\\\\.)*\"", "\"\"");
    }

    private static List<Path> sources() throws IOException {
        try (Stream<Path> files = Files.walk(MAIN)) {
            return files.filter(p -> p.toString().endsWith(".java")).sorted().collect(Collectors.toList());
        }
    }

    @Test
    void everyRoomUsesOnlyTheRoomsBelowIt() throws IOException {
        assertTrue(Files.isDirectory(MAIN.resolve("kernel")), "run from the repository root");
        List<String> bad = new ArrayList<>();
        for (Path f : sources()) {
            String room = roomOf(f);
            Set<String> allowed = MAY_USE.get(room);
            if (allowed == null) {
                bad.add(f + ": room '" + room + "' is not in the map of rooms (add it, with what it may use)");
                continue;
            }
            Matcher m = REFERENCE.matcher(code(Files.readString(f)));
            while (m.find()) {
                String used = m.group(1).isEmpty() ? "" : m.group(1).substring(0, m.group(1).length() - 1);
                if (!used.equals(room) && !allowed.contains(used)) {
                    bad.add(f + ": uses org.traindyn." + (used.isEmpty() ? "" : used + ".") + "…");
                }
            }
        }
        assertEquals(List.of(), bad);
    }

    @Test
    void theMapOfRoomsHasNoCycle() {
        for (String room : MAY_USE.keySet()) {
            assertTrue(!reaches(room, room, new java.util.HashSet<>()), room + " reaches itself");
        }
    }

    private static boolean reaches(String from, String to, Set<String> seen) {
        for (String next : MAY_USE.getOrDefault(from, Set.of())) {
            if (next.equals(to) || (seen.add(next) && reaches(next, to, seen))) {
                return true;
            }
        }
        return false;
    }

    @Test
    void theLibraryKnowsNoExample() throws IOException {
        List<String> bad = new ArrayList<>();
        for (Path f : sources()) {
            if (code(Files.readString(f)).contains("org.traindyn.examples")) {
                bad.add(f.toString());
            }
        }
        assertEquals(List.of(), bad);
    }
}
