package org.traindyn.spark;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.io.Serializable;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.traindyn.io.DataFiles;
import org.traindyn.io.DataFormatException;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableSimulation;

/**
 * A network and a timetable as shipped to the executors: the files they were read from on the driver (the network,
 * the timetable, the train files a TrainDyn timetable names, the OSRD rolling stock a schedule finds by name) and
 * which of them is which. An executor reads them once into the same {@link TimetableSimulation} as the driver's.
 * Immutable.
 */
final class TimetableScenario implements Serializable {

    private static final long serialVersionUID = 1L;

    /** The most rolling-stock files looked at, as the library's reader of OSRD schedules allows. */
    static final int MAX_ROLLING_STOCK_FILES = 10_000;

    private final ShippedFiles files;
    private final String network;
    private final String timetable;
    private final String rollingStock;

    private TimetableScenario(ShippedFiles files, String network, String timetable, String rollingStock) {
        this.files = files;
        this.network = network;
        this.timetable = timetable;
        this.rollingStock = rollingStock;
    }

    /** What the driver read: the timetable itself, and the scenario to ship. */
    static final class OnDriver {
        private final Timetable timetable;
        private final TimetableScenario shipped;

        private OnDriver(Timetable timetable, TimetableScenario shipped) {
            this.timetable = timetable;
            this.shipped = shipped;
        }

        /** @return the timetable, read and checked on the driver */
        Timetable timetable() {
            return timetable;
        }

        /** @return what goes to the executors */
        TimetableScenario shipped() {
            return shipped;
        }
    }

    /**
     * Reads a network and a timetable on the driver, as {@code traindyn simulate} does, with its checks and
     * errors, and collects the files to ship.
     *
     * @param networkFile the network
     * @param timetableFile the timetable
     * @param rollingStockDir where OSRD schedules find their rolling stock, or null for the timetable's folder
     * @return the timetable and the scenario to ship
     * @throws DataFormatException naming file, field and reason for any bad input
     */
    static OnDriver read(Path networkFile, Path timetableFile, Path rollingStockDir) {
        ShippedFiles files;
        try {
            ShippedFiles.Builder b = ShippedFiles.builder().add(networkFile).add(timetableFile);
            JsonNode tree = DataFiles.readJsonTree(timetableFile);
            if (isOsrdSchedules(tree)) {
                for (Path p : rollingStockFiles(timetableFile, rollingStockDir)) {
                    b.addIfReadable(p);
                }
            } else {
                for (Path p : trainFiles(timetableFile, tree)) {
                    b.add(p);
                }
            }
            files = b.build();
        } catch (DataFormatException e) {
            // A file that cannot be shipped is refused as traindyn simulate refuses it, where its readers refuse it.
            read(networkFile, timetableFile, rollingStockDir, true);
            throw e;
        }
        Timetable t = read(networkFile, timetableFile, rollingStockDir, false);
        String changed = files.changedOnDriver();
        if (changed != null) {
            throw new DataFormatException(Path.of(changed), "", "the file changed while it was being read; run again");
        }
        TimetableScenario s = new TimetableScenario(files, ShippedFiles.key(networkFile), ShippedFiles.key(timetableFile),
                rollingStockDir == null ? null : ShippedFiles.key(rollingStockDir));
        return new OnDriver(t, s);
    }

    /** Reads and checks the timetable as traindyn simulate does, with its errors. */
    private static Timetable read(Path networkFile, Path timetableFile, Path rollingStockDir, boolean readOnly) {
        Infrastructure infra = DataFiles.readInfrastructure(networkFile);
        Timetable t = DataFiles.readTimetable(timetableFile, infra, rollingStockDir);
        if (readOnly) {
            return t;
        }
        try {
            TimetableSimulation.of(t);
        } catch (IllegalStateException | IllegalArgumentException e) {
            throw new DataFormatException(timetableFile, "trains", e.getMessage(), e);
        }
        return t;
    }

    /** Whether a timetable file holds OSRD schedules, recognised as {@link DataFiles#readTimetable} does. */
    private static boolean isOsrdSchedules(JsonNode tree) {
        boolean ours = tree.isArray() && tree.size() > 0 && tree.get(0).isObject() && tree.get(0).has("format");
        return tree.isArray() && !ours || tree.isObject() && !tree.has("format") && tree.has("train_schedules");
    }

    /**
     * The files where OSRD schedules find their rolling stock by the {@code name} inside: the {@code .json} files of
     * the rolling-stock folder (not its subfolders), as the library's reader looks at them; those that cannot be
     * read it passes over, and so does the shipping. A folder that cannot be listed is left for the reader to refuse.
     */
    private static List<Path> rollingStockFiles(Path timetableFile, Path rollingStockDir) {
        Path stock = rollingStockDir != null ? rollingStockDir : timetableFile.toAbsolutePath().getParent();
        List<Path> out = new ArrayList<>();
        if (!Files.isDirectory(stock)) {
            return out;
        }
        try (DirectoryStream<Path> s = Files.newDirectoryStream(stock, "*.json")) {
            for (Path p : s) {
                if (out.size() >= MAX_ROLLING_STOCK_FILES) {
                    break; // the reader refuses such a folder with its own message
                }
                if (Files.isRegularFile(p)) {
                    out.add(p);
                }
            }
        } catch (IOException e) {
            return out;
        }
        out.sort(null);
        return out;
    }

    /**
     * The train files a TrainDyn timetable names, relative to its own folder; a name that is no file is left for the
     * reader to refuse.
     */
    private static List<Path> trainFiles(Path timetableFile, JsonNode tree) {
        Path dir = timetableFile.toAbsolutePath().getParent();
        List<Path> out = new ArrayList<>();
        JsonNode types = tree.isObject() ? tree.get("trainTypes") : null;
        if (types != null && types.isArray()) {
            for (JsonNode type : types) {
                JsonNode name = type.isObject() ? type.get("trainFile") : null;
                if (name != null && name.isTextual() && !name.textValue().isBlank()) {
                    try {
                        Path p = dir.resolve(name.textValue()).normalize();
                        if (Files.isRegularFile(p)) {
                            out.add(p);
                        }
                    } catch (java.nio.file.InvalidPathException e) {
                        // the reader refuses the name itself
                    }
                }
            }
        }
        return out;
    }

    /** @return the files shipped */
    ShippedFiles files() {
        return files;
    }

    /**
     * The simulation of this scenario in this JVM: read from the shipped files on first use, then kept.
     *
     * @return the simulation, ready to run replications
     */
    TimetableSimulation simulation() {
        return ExecutorCache.model(files, "timetable|" + network + "|" + timetable + "|" + rollingStock, placed -> {
            if (rollingStock != null) {
                // A rolling-stock folder that held no .json file is shipped as nothing: it must still be a folder.
                try {
                    Files.createDirectories(placed.local(rollingStock));
                } catch (IOException e) {
                    throw new java.io.UncheckedIOException(e);
                }
            }
            Infrastructure infra = DataFiles.readInfrastructure(placed.local(network));
            Timetable t = DataFiles.readTimetable(placed.local(timetable), infra,
                    rollingStock == null ? null : placed.local(rollingStock));
            return TimetableSimulation.of(t);
        });
    }
}
