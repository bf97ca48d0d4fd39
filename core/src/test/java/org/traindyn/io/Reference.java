package org.traindyn.io;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;

/** The shared reference data next to the project ({@code ../shared/reference}); tests skip when it is absent. */
final class Reference {

    private Reference() {
    }

    static Path dir(String sub) {
        Path d = Paths.get("").toAbsolutePath().getParent().resolve("shared/reference").resolve(sub);
        assumeTrue(Files.isDirectory(d), "reference data absent: " + d);
        return d;
    }

    static Path file(String sub) {
        Path f = Paths.get("").toAbsolutePath().getParent().resolve("shared/reference").resolve(sub);
        assumeTrue(Files.isRegularFile(f), "reference data absent: " + f);
        return f;
    }

    static List<Path> files(String sub) throws IOException {
        try (Stream<Path> s = Files.list(dir(sub))) {
            return s.filter(Files::isRegularFile).sorted().collect(Collectors.toList());
        }
    }
}
