package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link AtomicFiles} writes all of its files or none, whichever step fails, and leaves nothing behind. */
class AtomicFilesTest {

    @TempDir
    Path dir;

    private List<String> names(Path d) throws IOException {
        try (Stream<Path> s = Files.list(d)) {
            return s.map(p -> p.getFileName().toString()).sorted().collect(Collectors.toList());
        }
    }

    /** A rename that fails at its n-th call (counting from 1) and renames as the real one otherwise. */
    private static AtomicFiles.Rename failingAt(int n) {
        int[] calls = {0};
        return (from, to) -> {
            if (++calls[0] == n) {
                throw new IOException("disk full (test)");
            }
            Files.move(from, to, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        };
    }

    @Test
    void allFilesAreReplacedAndNoTemporaryOrBackupIsLeft() throws IOException {
        Files.writeString(dir.resolve("a.csv"), "old a");
        new AtomicFiles().add(dir.resolve("a.csv"), "new a").add(dir.resolve("b.svg"), "new b").commit();
        assertEquals("new a", Files.readString(dir.resolve("a.csv")));
        assertEquals("new b", Files.readString(dir.resolve("b.svg")));
        assertEquals(List.of("a.csv", "b.svg"), names(dir));
    }

    @Test
    void whenTheSecondRenameFailsTheFirstFileIsPutBack() throws IOException {
        Files.writeString(dir.resolve("a.csv"), "old a");
        Files.writeString(dir.resolve("b.svg"), "old b");
        AtomicFiles files = new AtomicFiles(failingAt(2)).add(dir.resolve("a.csv"), "new a")
                .add(dir.resolve("b.svg"), "new b");
        UncheckedIOException e = assertThrows(UncheckedIOException.class, files::commit);
        assertTrue(e.getMessage().contains("disk full (test)"), e.getMessage());
        assertEquals("old a", Files.readString(dir.resolve("a.csv")), "the first file, already renamed, is put back");
        assertEquals("old b", Files.readString(dir.resolve("b.svg")));
        assertEquals(List.of("a.csv", "b.svg"), names(dir), "no temporary or backup file left");
    }

    @Test
    void aFileThatDidNotExistIsRemovedAgain() throws IOException {
        AtomicFiles files = new AtomicFiles(failingAt(2)).add(dir.resolve("a.csv"), "new a")
                .add(dir.resolve("b.svg"), "new b");
        assertThrows(UncheckedIOException.class, files::commit);
        assertEquals(List.of(), names(dir));
    }

    @Test
    void aDirectoryMadeForTheOutputsIsRemovedAgain() throws IOException {
        Path out = dir.resolve("run/deeper");
        AtomicFiles files = new AtomicFiles(failingAt(1)).add(out.resolve("a.csv"), "a").add(out.resolve("b.svg"), "b");
        assertThrows(UncheckedIOException.class, files::commit);
        assertFalse(Files.exists(dir.resolve("run")), "run/ and run/deeper/ were made by the commit and are removed");
    }

    @Test
    void aTargetThatIsADirectoryFailsBeforeAnythingIsTouched() throws IOException {
        Files.writeString(dir.resolve("a.csv"), "old a");
        Files.createDirectories(dir.resolve("b.svg").resolve("inside"));
        AtomicFiles files = new AtomicFiles().add(dir.resolve("a.csv"), "new a").add(dir.resolve("b.svg"), "new b");
        UncheckedIOException e = assertThrows(UncheckedIOException.class, files::commit);
        assertTrue(e.getMessage().contains("is a directory"), e.getMessage());
        assertEquals("old a", Files.readString(dir.resolve("a.csv")));
        assertEquals(List.of("a.csv", "b.svg"), names(dir));
    }
}
