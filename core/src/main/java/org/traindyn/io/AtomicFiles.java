package org.traindyn.io;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Writes a set of output files all or nothing: each is written beside its target under a temporary
 * name, and only when all are complete are they moved into place, so a failure leaves no partial file.
 */
public final class AtomicFiles {

    private final Map<Path, String> contents = new LinkedHashMap<>();

    /**
     * Queues a text file.
     *
     * @param target where it goes
     * @param text its content (UTF-8)
     * @return this set
     */
    public AtomicFiles add(Path target, String text) {
        contents.put(target, text);
        return this;
    }

    /** Temporary files are private to their owner; outputs should read like any file the user writes. */
    private static void readableByAll(Path file) throws IOException {
        try {
            Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("rw-r--r--"));
        } catch (UnsupportedOperationException notPosix) {
            // Windows: the default permissions already allow the user's own reading.
        }
    }

    /**
     * Writes every queued file; on failure removes what it wrote.
     *
     * @throws UncheckedIOException if a file cannot be written
     */
    public void commit() {
        List<Path> temps = new ArrayList<>();
        try {
            for (Map.Entry<Path, String> e : contents.entrySet()) {
                Path dir = e.getKey().toAbsolutePath().getParent();
                Files.createDirectories(dir);
                Path tmp = Files.createTempFile(dir, ".traindyn-", ".tmp");
                temps.add(tmp);
                Files.write(tmp, e.getValue().getBytes(StandardCharsets.UTF_8));
            }
            int i = 0;
            for (Path target : contents.keySet()) {
                Path tmp = temps.get(i++);
                readableByAll(tmp);
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (IOException e) {
            for (Path t : temps) {
                try {
                    Files.deleteIfExists(t);
                } catch (IOException ignored) {
                    // Best effort: the original failure is what the user needs to see.
                }
            }
            throw new UncheckedIOException("cannot write output: " + e.getMessage(), e);
        }
    }
}
