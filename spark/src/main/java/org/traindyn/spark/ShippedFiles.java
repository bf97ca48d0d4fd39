package org.traindyn.spark;

import java.io.IOException;
import java.io.InputStream;
import java.io.Serializable;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Arrays;
import java.util.Collections;
import java.util.Comparator;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.traindyn.io.DataFormatException;

/**
 * Data files read on the driver, shipped to the executors as bytes: the model objects that the library builds
 * from them (networks, trains, timetables, with their tractive-effort functions) are not {@link Serializable}, the
 * files are, and reading the same bytes gives every executor the same model as the driver. Each file is kept under
 * its absolute name on the driver and laid out again under a folder of the executor with the same relative places,
 * so that the names a file gives of others (a timetable's train files, "../trains/x.json") find them there too.
 * Immutable; {@link #digest()} names the contents.
 */
final class ShippedFiles implements Serializable {

    private static final long serialVersionUID = 1L;

    /** The most bytes shipped in all: each executor keeps them in memory once. */
    static final long MAX_TOTAL_BYTES = 512L * 1024 * 1024;
    /** The most bytes of one file; the library's readers refuse more (16 MiB) anyway. */
    static final long MAX_FILE_BYTES = 16L * 1024 * 1024;

    /** Absolute, normalised file name on the driver to its bytes. */
    private final TreeMap<String, byte[]> files;
    private final String digest;

    private ShippedFiles(TreeMap<String, byte[]> files) {
        this.files = files;
        this.digest = digestOf(files);
    }

    /** Collects the files to ship. */
    static final class Builder {
        private final TreeMap<String, byte[]> files = new TreeMap<>();
        private long total;

        /**
         * Adds a file, read now.
         *
         * @param file a regular file
         * @return this builder
         * @throws DataFormatException if it cannot be read, is no regular file, is too large or makes the whole
         *     too large
         */
        Builder add(Path file) {
            return files.containsKey(key(file)) ? this : put(file, read(file));
        }

        /**
         * Adds a file if it can be read and is within the limit of one file, as the library's readers pass over the
         * files of a rolling-stock folder that are no rolling stock.
         *
         * @param file a file
         * @return this builder
         * @throws DataFormatException if it makes the whole too large
         */
        Builder addIfReadable(Path file) {
            byte[] bytes;
            try {
                bytes = read(file);
            } catch (DataFormatException e) {
                return this;
            }
            return put(file, bytes);
        }

        private Builder put(Path file, byte[] bytes) {
            String key = key(file);
            if (files.containsKey(key)) {
                return this;
            }
            total += bytes.length;
            if (total > MAX_TOTAL_BYTES) {
                throw new DataFormatException(file, "", "the files to ship to the executors have more than "
                        + MAX_TOTAL_BYTES + " bytes (512 MiB) in all");
            }
            files.put(key, bytes);
            return this;
        }

        /** @return the files collected */
        ShippedFiles build() {
            return new ShippedFiles(new TreeMap<>(files));
        }
    }

    /** @return a builder with no file */
    static Builder builder() {
        return new Builder();
    }

    /**
     * The name a file is shipped under.
     *
     * @param file a file on the driver
     * @return its absolute, normalised name
     */
    static String key(Path file) {
        return file.toAbsolutePath().normalize().toString();
    }

    /** @return the absolute names of the files on the driver, sorted */
    Set<String> names() {
        return Collections.unmodifiableSet(files.keySet());
    }

    /** @return a SHA-256 of the names and contents, hexadecimal: equal digests, equal files */
    String digest() {
        return digest;
    }

    /**
     * Whether the files on the driver still hold what was shipped: a file changed between its reading for the
     * executors and its reading for the driver's own check would give them another model.
     *
     * @return the first file whose content differs now, or null
     */
    String changedOnDriver() {
        for (Map.Entry<String, byte[]> e : files.entrySet()) {
            Path p = Path.of(e.getKey());
            byte[] now;
            try {
                now = read(p);
            } catch (DataFormatException ex) {
                return e.getKey();
            }
            if (!Arrays.equals(now, e.getValue())) {
                return e.getKey();
            }
        }
        return null;
    }

    /**
     * Writes the files under a folder, each at the place of its absolute driver name below it.
     *
     * @param root an empty folder
     * @return the copies, by driver name
     * @throws UncheckedIOException if a file cannot be written
     */
    Placed place(Path root) {
        for (Map.Entry<String, byte[]> e : files.entrySet()) {
            Path target = placeOf(root, e.getKey());
            try {
                Files.createDirectories(target.getParent());
                Files.write(target, e.getValue());
            } catch (IOException ex) {
                throw new UncheckedIOException("cannot lay out the shipped file " + e.getKey() + " under " + root, ex);
            }
        }
        return new Placed(root);
    }

    private static Path placeOf(Path root, String driverName) {
        Path p = Path.of(driverName);
        Path out = root;
        for (Path part : p) {
            out = out.resolve(part.toString().replace(":", "_"));
        }
        return out;
    }

    /** Where the files were laid out on an executor. */
    static final class Placed {
        private final Path root;

        private Placed(Path root) {
            this.root = root;
        }

        /**
         * The copy of a driver file (or folder).
         *
         * @param driverName its name on the driver, as {@link #key} gives it
         * @return its copy here
         */
        Path local(String driverName) {
            return placeOf(root, driverName);
        }

        /** Removes the copies: the model read from them holds all it needs. */
        void remove() {
            try (Stream<Path> all = Files.walk(root)) {
                all.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
            } catch (IOException e) {
                // A copy left in the temporary folder does no harm; the run goes on.
            }
        }
    }

    private static byte[] read(Path file) {
        BasicFileAttributes a;
        try {
            a = Files.readAttributes(file, BasicFileAttributes.class);
        } catch (NoSuchFileException e) {
            throw new DataFormatException(file, "", "cannot read the file: it does not exist", e);
        } catch (IOException e) {
            throw new DataFormatException(file, "", "cannot read the file: " + e.getMessage(), e);
        }
        if (!a.isRegularFile()) {
            throw new DataFormatException(file, "", "cannot read the file: it is not a regular file");
        }
        if (a.size() > MAX_FILE_BYTES) {
            throw new DataFormatException(file, "", "the file has more than " + MAX_FILE_BYTES
                    + " bytes (16 MiB), the most a data file may have");
        }
        try (InputStream in = Files.newInputStream(file)) {
            byte[] b = in.readNBytes((int) MAX_FILE_BYTES + 1);
            if (b.length > MAX_FILE_BYTES) {
                throw new DataFormatException(file, "", "the file has more than " + MAX_FILE_BYTES
                        + " bytes (16 MiB), the most a data file may have");
            }
            return b;
        } catch (IOException e) {
            throw new DataFormatException(file, "", "cannot read the file: " + e.getMessage(), e);
        }
    }

    private static String digestOf(TreeMap<String, byte[]> files) {
        MessageDigest md;
        try {
            md = MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java platform has SHA-256", e);
        }
        for (Map.Entry<String, byte[]> e : files.entrySet()) {
            byte[] name = e.getKey().getBytes(StandardCharsets.UTF_8);
            md.update(longBytes(name.length));
            md.update(name);
            md.update(longBytes(e.getValue().length));
            md.update(e.getValue());
        }
        StringBuilder b = new StringBuilder();
        for (byte x : md.digest()) {
            b.append(String.format(java.util.Locale.ROOT, "%02x", x));
        }
        return b.toString();
    }

    private static byte[] longBytes(long v) {
        byte[] b = new byte[8];
        for (int i = 0; i < 8; i++) {
            b[i] = (byte) (v >>> (56 - 8 * i));
        }
        return b;
    }
}
