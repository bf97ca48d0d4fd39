package org.traindyn.spark;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.Function;

/**
 * What an executor's JVM builds once from shipped files and keeps for the tasks that follow: the model read from
 * the files (and, for a timetable, the runs of each train alone that every replication needs). Keyed by the files'
 * digest and the kind of model; the few last used are kept.
 */
final class ExecutorCache {

    /** Models kept at once: one job needs one; a few cover jobs that follow each other in one JVM (tests). */
    static final int KEPT = 4;

    private static final Map<String, Object> MODELS = new LinkedHashMap<>(8, 0.75f, true) {
        private static final long serialVersionUID = 1L;

        @Override
        protected boolean removeEldestEntry(Map.Entry<String, Object> eldest) {
            return size() > KEPT;
        }
    };

    private ExecutorCache() {
    }

    /**
     * The model of some files, built on first use in this JVM: the files are laid out in a temporary folder, read,
     * and removed. Tasks running at once wait for the one that builds it (it is built once).
     *
     * @param files the shipped files
     * @param kind what is built from them (its part of the key)
     * @param build reads the model from the files laid out
     * @param <T> the model's type
     * @return the model
     */
    @SuppressWarnings("unchecked")
    static synchronized <T> T model(ShippedFiles files, String kind, Function<ShippedFiles.Placed, T> build) {
        String key = kind + "|" + files.digest();
        Object known = MODELS.get(key);
        if (known != null) {
            return (T) known;
        }
        ShippedFiles.Placed placed;
        try {
            placed = files.place(Files.createTempDirectory("traindyn-spark-"));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot make a temporary folder for the shipped files", e);
        }
        T model;
        try {
            model = build.apply(placed);
        } finally {
            placed.remove();
        }
        MODELS.put(key, model);
        return model;
    }
}
