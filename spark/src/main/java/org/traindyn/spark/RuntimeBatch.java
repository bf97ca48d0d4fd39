package org.traindyn.spark;

import java.io.Serializable;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.traindyn.TrainCharacteristics;
import org.traindyn.io.DataFiles;
import org.traindyn.io.DataFormatException;
import org.traindyn.io.TrainCatalogue;
import org.traindyn.runtime.Route;

/**
 * A batch of running-time calculations: the (train, path) pairs listed in a CSV file, one a line, as read and
 * checked on the driver, with the files they name to ship to the executors. The file:
 * <pre>
 * # comment lines start with #; blank lines are skipped
 * train,path
 * trains/local.yaml,paths/const.yaml
 * ICE1,"paths/a, b.json"
 * </pre>
 * The first line that is neither blank nor a comment is the header {@code train,path}; each line after it holds
 * two fields, separated by a comma, each trimmed and optionally in double quotes (a quote inside doubled). A train
 * is a file of any train format the library reads (TrainDyn JSON, railtoolkit YAML, OSRD rolling stock), relative
 * to the batch file's folder, or a name of the train catalogue: a file that exists wins, and what has a folder or
 * an extension in it is a file, as {@code traindyn runtime --train} has it. A path is a TrainDyn route JSON or a
 * railtoolkit running-path YAML file. Immutable.
 */
final class RuntimeBatch implements Serializable {

    private static final long serialVersionUID = 1L;

    /** The most pairs of one batch: the results of all come back to the driver. */
    static final int MAX_PAIRS = 1_000_000;
    /** The most bytes of a batch file. */
    static final long MAX_FILE_BYTES = 64L * 1024 * 1024;

    /** One pair as listed. */
    static final class Pair implements Serializable {
        private static final long serialVersionUID = 1L;

        final int line;
        final String train;
        final String path;
        /** The train's file on the driver ({@link ShippedFiles#key}), or null for a catalogue train. */
        final String trainFile;
        final String pathFile;

        Pair(int line, String train, String path, String trainFile, String pathFile) {
            this.line = line;
            this.train = train;
            this.path = path;
            this.trainFile = trainFile;
            this.pathFile = pathFile;
        }

        /** @return what its train is kept under: its file, or its catalogue name */
        String trainKey() {
            return trainFile != null ? trainFile : "catalogue:" + train;
        }
    }

    private final List<Pair> pairs;
    private final ShippedFiles files;

    private RuntimeBatch(List<Pair> pairs, ShippedFiles files) {
        this.pairs = Collections.unmodifiableList(new ArrayList<>(pairs));
        this.files = files;
    }

    /** @return the pairs, in the file's order */
    List<Pair> pairs() {
        return pairs;
    }

    /** @return the files the pairs name */
    ShippedFiles files() {
        return files;
    }

    /**
     * Reads a batch file and every file it names (each once), on the driver.
     *
     * @param file the batch file
     * @return the batch
     * @throws DataFormatException naming the file, the line and the reason for any bad line or file it names
     */
    static RuntimeBatch read(Path file) {
        String text = text(file);
        Path dir = file.toAbsolutePath().getParent();
        List<Pair> pairs = new ArrayList<>();
        Set<String> trainFiles = new LinkedHashSet<>();
        Set<String> pathFiles = new LinkedHashSet<>();
        Map<String, Path> byKey = new HashMap<>();
        boolean header = false;
        String[] lines = text.split("\\r?\\n", -1);
        for (int n = 1; n <= lines.length; n++) {
            String l = lines[n - 1].trim();
            if (l.isEmpty() || l.startsWith("#")) {
                continue;
            }
            String where = "line " + n;
            List<String> fields = fields(file, where, l);
            if (!header) {
                if (fields.size() != 2 || !fields.get(0).equals("train") || !fields.get(1).equals("path")) {
                    throw new DataFormatException(file, where, "the header must be 'train,path', was '"
                            + abbreviated(l) + "'");
                }
                header = true;
                continue;
            }
            if (fields.size() != 2) {
                throw new DataFormatException(file, where, "a pair has two fields, train and path; this line has "
                        + fields.size());
            }
            if (pairs.size() >= MAX_PAIRS) {
                throw new DataFormatException(file, where, "a batch has at most " + MAX_PAIRS + " pairs");
            }
            String train = fields.get(0);
            String path = fields.get(1);
            if (train.isEmpty() || path.isEmpty()) {
                throw new DataFormatException(file, where, "the " + (train.isEmpty() ? "train" : "path")
                        + " is empty");
            }
            Path trainFile = trainFile(file, where, dir, train);
            Path pathFile = resolve(file, where, dir, path, "path");
            String trainKey = trainFile == null ? null : ShippedFiles.key(trainFile);
            String pathKey = ShippedFiles.key(pathFile);
            if (trainKey != null && trainFiles.add(trainKey)) {
                byKey.put(trainKey, trainFile);
                check(file, where, "train", () -> DataFiles.readTrain(trainFile));
            }
            if (pathFiles.add(pathKey)) {
                byKey.put(pathKey, pathFile);
                check(file, where, "path", () -> DataFiles.readRoute(pathFile));
            }
            pairs.add(new Pair(n, train, path, trainKey, pathKey));
        }
        if (!header) {
            throw new DataFormatException(file, "", "no header 'train,path' and no pair: the file lists nothing");
        }
        if (pairs.isEmpty()) {
            throw new DataFormatException(file, "", "no pair after the header: the file lists nothing");
        }
        ShippedFiles.Builder b = ShippedFiles.builder();
        for (Path p : byKey.values()) {
            b.add(p);
        }
        ShippedFiles files = b.build();
        String changed = files.changedOnDriver();
        if (changed != null) {
            throw new DataFormatException(Path.of(changed), "", "the file changed while it was being read; run again");
        }
        return new RuntimeBatch(pairs, files);
    }

    /** The trains and paths of a batch as read on an executor, by driver file name (catalogue trains by name). */
    static final class Models {
        private final Map<String, TrainCharacteristics> trains;
        private final Map<String, Route> routes;

        private Models(Map<String, TrainCharacteristics> trains, Map<String, Route> routes) {
            this.trains = trains;
            this.routes = routes;
        }

        /**
         * @param p a pair of the batch
         * @return its train
         */
        TrainCharacteristics train(Pair p) {
            return trains.get(p.trainKey());
        }

        /**
         * @param p a pair of the batch
         * @return its path
         */
        Route route(Pair p) {
            return routes.get(p.pathFile);
        }
    }

    /**
     * The trains and paths in this JVM: read from the shipped files on first use (each file once), then kept.
     *
     * @return them
     */
    Models models() {
        return ExecutorCache.model(files, "runtimes", placed -> {
            Map<String, TrainCharacteristics> trains = new HashMap<>();
            Map<String, Route> routes = new HashMap<>();
            for (Pair p : pairs) {
                if (!trains.containsKey(p.trainKey())) {
                    trains.put(p.trainKey(), p.trainFile != null ? DataFiles.readTrain(placed.local(p.trainFile))
                            : TrainCatalogue.find(p.train).orElseThrow(
                                () -> new IllegalStateException("no train " + p.train + " in the catalogue")));
                }
                if (!routes.containsKey(p.pathFile)) {
                    routes.put(p.pathFile, DataFiles.readRoute(placed.local(p.pathFile)));
                }
            }
            return new Models(trains, routes);
        });
    }

    /** The train's file, or null for a name of the catalogue (checked here). */
    private static Path trainFile(Path file, String where, Path dir, String train) {
        Path f = resolve(file, where, dir, train, "train");
        if (Files.exists(f) || train.contains("/") || train.contains("\\") || train.contains(".")) {
            return f;
        }
        if (TrainCatalogue.find(train).isEmpty()) {
            List<String> names = new ArrayList<>();
            for (TrainCatalogue.Entry e : TrainCatalogue.entries()) {
                names.add(e.name());
            }
            throw new DataFormatException(file, where, "'" + abbreviated(train) + "' is no file beside the batch file"
                    + " and no train of the catalogue; the catalogue has " + String.join(", ", names));
        }
        return null;
    }

    private static Path resolve(Path file, String where, Path dir, String name, String what) {
        try {
            return dir.resolve(name).normalize();
        } catch (InvalidPathException e) {
            throw new DataFormatException(file, where, "the " + what + " '" + abbreviated(name) + "' is no valid file"
                    + " name: " + e.getReason());
        }
    }

    private static void check(Path file, String where, String what, Runnable read) {
        try {
            read.run();
        } catch (DataFormatException e) {
            throw new DataFormatException(file, where, "cannot use the " + what + " file: " + e.getMessage(), e);
        }
    }

    /** The fields of a line: split at commas outside double quotes, each trimmed and unquoted. */
    static List<String> fields(Path file, String where, String line) {
        List<String> out = new ArrayList<>();
        StringBuilder f = new StringBuilder();
        int i = 0;
        while (true) {
            while (i < line.length() && line.charAt(i) == ' ') {
                i++;
            }
            if (i < line.length() && line.charAt(i) == '"') {
                i++;
                while (true) {
                    if (i >= line.length()) {
                        throw new DataFormatException(file, where, "a quoted field is not closed");
                    }
                    char c = line.charAt(i++);
                    if (c == '"') {
                        if (i < line.length() && line.charAt(i) == '"') {
                            f.append('"');
                            i++;
                        } else {
                            break;
                        }
                    } else {
                        f.append(c);
                    }
                }
                while (i < line.length() && line.charAt(i) == ' ') {
                    i++;
                }
                if (i < line.length() && line.charAt(i) != ',') {
                    throw new DataFormatException(file, where, "text after a quoted field; quote the whole field");
                }
                out.add(f.toString());
            } else {
                int end = line.indexOf(',', i);
                String raw = end < 0 ? line.substring(i) : line.substring(i, end);
                if (raw.contains("\"")) {
                    throw new DataFormatException(file, where, "a quote inside a field that does not start with one;"
                            + " quote the whole field");
                }
                out.add(raw.trim());
                i = end < 0 ? line.length() : end;
            }
            f.setLength(0);
            if (i >= line.length()) {
                return out;
            }
            i++; // the comma
        }
    }

    private static String text(Path file) {
        byte[] bytes;
        try {
            if (!Files.isRegularFile(file)) {
                throw new DataFormatException(file, "", Files.exists(file) ? "cannot read the file: it is not a"
                        + " regular file" : "cannot read the file: it does not exist");
            }
            if (Files.size(file) > MAX_FILE_BYTES) {
                throw new DataFormatException(file, "", "the file has more than " + MAX_FILE_BYTES
                        + " bytes (64 MiB), the most a batch file may have");
            }
            try (java.io.InputStream in = Files.newInputStream(file)) {
                bytes = in.readNBytes((int) MAX_FILE_BYTES + 1);
            }
            if (bytes.length > MAX_FILE_BYTES) {
                throw new DataFormatException(file, "", "the file has more than " + MAX_FILE_BYTES
                        + " bytes (64 MiB), the most a batch file may have");
            }
        } catch (java.io.IOException e) {
            throw new DataFormatException(file, "", "cannot read the file: " + e.getMessage(), e);
        }
        try {
            String t = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(java.nio.ByteBuffer.wrap(bytes)).toString();
            return t.startsWith("\uFEFF") ? t.substring(1) : t;
        } catch (CharacterCodingException e) {
            throw new DataFormatException(file, "", "the file is not UTF-8 text", e);
        }
    }

    private static String abbreviated(String s) {
        return s.length() > 60 ? s.substring(0, 60) + "..." : s;
    }
}
