package org.traindyn.kernel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** The kernel and the network know nothing of the physics, and the physics nothing of them (DESIGN.md). */
class DependencyDirectionTest {

    private static final Path MAIN = Path.of("core", "src", "main", "java", "org", "traindyn");

    private static List<String> offending(String pkg, String... forbidden) throws IOException {
        List<String> bad = new ArrayList<>();
        try (Stream<Path> files = Files.walk(MAIN.resolve(pkg))) {
            for (Path f : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java"))::iterator) {
                for (String line : Files.readAllLines(f)) {
                    for (String pkgName : forbidden) {
                        if (line.startsWith("import org.traindyn." + pkgName + ".")
                                || line.startsWith("import static org.traindyn." + pkgName + ".")) {
                            bad.add(f + ": " + line);
                        }
                    }
                }
            }
        }
        return bad;
    }

    @Test
    void kernelAndNetworkDoNotImportThePhysicsNorTheOtherWayRound() throws IOException {
        assertTrue(Files.isDirectory(MAIN.resolve("kernel")), "run from the repository root");
        assertEquals(List.of(), offending("kernel", "physics", "network"));
        assertEquals(List.of(), offending("network", "physics", "kernel"));
        assertEquals(List.of(), offending("physics", "kernel", "network"));
    }
}
