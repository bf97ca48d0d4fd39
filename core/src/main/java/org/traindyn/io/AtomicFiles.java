package org.traindyn.io;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Writes a set of output files all or nothing. Each is written beside its target under a temporary
 * name; only when all are complete are they renamed into place, each rename atomic. Every file that
 * is replaced is first kept under a backup name (a hard link, so no copy is made), and a rename that
 * fails puts back the files already replaced: after a failure every target holds what it held before
 * (or is absent, as before), no temporary file is left and a directory made for the outputs is removed.
 */
public final class AtomicFiles {

    /** One rename, replaced in tests to make the n-th rename fail. */
    interface Rename {
        /**
         * @param from the file to rename
         * @param to its new name, replaced if it exists
         * @throws IOException when the rename fails
         */
        void rename(Path from, Path to) throws IOException;
    }

    private final Map<Path, String> contents = new LinkedHashMap<>();
    private final Rename rename;

    /** A set of files that {@link #commit()} writes together. */
    public AtomicFiles() {
        this((from, to) -> Files.move(from, to, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING));
    }

    AtomicFiles(Rename rename) {
        this.rename = rename;
    }

    /**
     * Queues a text file.
     *
     * @param target where it goes
     * @param text its content (UTF-8)
     * @return this set
     */
    public AtomicFiles add(Path target, String text) {
        contents.put(target.toAbsolutePath().normalize(), text);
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
     * Writes every queued file, or none.
     *
     * @throws UncheckedIOException if a file cannot be written; every target is then as it was
     */
    public void commit() {
        List<Path> targets = new ArrayList<>(contents.keySet());
        List<Path> createdDirs = new ArrayList<>();
        List<Path> temps = new ArrayList<>();
        List<Path> backups = new ArrayList<>();
        int renamed = 0;
        try {
            for (Path target : targets) {
                if (Files.isDirectory(target, LinkOption.NOFOLLOW_LINKS)) {
                    throw new IOException(target + " is a directory");
                }
            }
            for (Path target : targets) {
                Path dir = target.getParent();
                createDirectories(dir, createdDirs);
                Path tmp = Files.createTempFile(dir, ".traindyn-", ".tmp");
                temps.add(tmp);
                Files.write(tmp, contents.get(target).getBytes(StandardCharsets.UTF_8));
                readableByAll(tmp);
            }
            for (Path target : targets) {
                backups.add(Files.exists(target, LinkOption.NOFOLLOW_LINKS) ? backup(target) : null);
            }
            for (int i = 0; i < targets.size(); i++) {
                rename.rename(temps.get(i), targets.get(i));
                renamed++;
            }
        } catch (IOException | RuntimeException e) {
            rollBack(targets, temps, backups, renamed, createdDirs);
            throw new UncheckedIOException("cannot write output: " + e.getMessage(), e instanceof IOException
                    ? (IOException) e : new IOException(e));
        }
        for (Path b : backups) {
            deleteQuietly(b);
        }
    }

    /** Keeps the old content of a target under a new name in its directory: a hard link, else a copy. */
    private static Path backup(Path target) throws IOException {
        Path name = Files.createTempFile(target.getParent(), ".traindyn-", ".bak");
        Files.delete(name);
        try {
            Files.createLink(name, target);
        } catch (IOException | UnsupportedOperationException noLinks) {
            Files.copy(target, name, StandardCopyOption.COPY_ATTRIBUTES, LinkOption.NOFOLLOW_LINKS);
        }
        return name;
    }

    private static void createDirectories(Path dir, List<Path> created) throws IOException {
        List<Path> missing = new ArrayList<>();
        for (Path d = dir; d != null && !Files.exists(d); d = d.getParent()) {
            missing.add(0, d);
        }
        for (Path d : missing) {
            Files.createDirectory(d);
            created.add(d);
        }
    }

    private static void rollBack(List<Path> targets, List<Path> temps, List<Path> backups, int renamed, List<Path> createdDirs) {
        for (int i = 0; i < renamed; i++) {
            Path backup = i < backups.size() ? backups.get(i) : null;
            try {
                if (backup != null) {
                    Files.move(backup, targets.get(i), StandardCopyOption.ATOMIC_MOVE,
                            StandardCopyOption.REPLACE_EXISTING);
                    backups.set(i, null);
                } else {
                    Files.deleteIfExists(targets.get(i));
                }
            } catch (IOException | RuntimeException ignored) {
                // Best effort: the original failure is what the user needs to see.
            }
        }
        for (Path t : temps) {
            deleteQuietly(t);
        }
        for (Path b : backups) {
            deleteQuietly(b);
        }
        for (int i = createdDirs.size() - 1; i >= 0; i--) {
            deleteQuietly(createdDirs.get(i));
        }
    }

    private static void deleteQuietly(Path p) {
        if (p == null) {
            return;
        }
        try {
            Files.deleteIfExists(p);
        } catch (IOException ignored) {
            // A directory that is not empty, or a file already gone: nothing more to undo.
        }
    }
}
