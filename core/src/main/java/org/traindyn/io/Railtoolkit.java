package org.traindyn.io;

/** Identifiers of the railtoolkit schemas (https://railtoolkit.org/schema), version 2022.05. */
final class Railtoolkit {

    /** The {@code schema} of a rolling-stock (train) file. */
    static final String ROLLING_STOCK = "https://railtoolkit.org/schema/rolling-stock.json";
    /** The {@code schema} of a running-path file. */
    static final String RUNNING_PATH = "https://railtoolkit.org/schema/running-path.json";
    /** The only {@code schema_version} read. */
    static final String VERSION = "2022.05";

    private Railtoolkit() {
    }

    /**
     * Refuses a file whose {@code schema} and {@code schema_version} are not the expected ones.
     *
     * @param root the file's root object
     * @param schema the expected schema
     */
    static void checkSchema(Node root, String schema) {
        Node s = root.get("schema");
        String found = s.text();
        if (!found.equals(schema)) {
            String other = found.equals(ROLLING_STOCK) ? " (a railtoolkit rolling-stock file, i.e. a train)"
                    : found.equals(RUNNING_PATH) ? " (a railtoolkit running-path file, i.e. a path)" : "";
            throw s.error("expected \"%s\", found \"%s\"%s", schema, found, other);
        }
        Node v = root.get("schema_version");
        // An unquoted 2022.05 is read as a number by YAML; its text is the same.
        if (!v.raw().equals(VERSION)) {
            throw v.error("only version \"%s\" is supported, found \"%s\"", VERSION, v.raw());
        }
    }
}
