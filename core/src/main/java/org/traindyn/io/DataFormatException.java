package org.traindyn.io;

import java.nio.file.Path;

/**
 * Bad input data: a file that cannot be read, is not the kind of file expected, or holds a value
 * that is missing, of the wrong type or impossible. The message is one line that names the file,
 * the field (a path such as {@code vehicles[2].mass}) and the reason, so that a command-line tool
 * can print it as it is.
 */
public final class DataFormatException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    /** The file refused, as given. */
    private final String file;
    /** The path to the field at fault, empty for the whole file. */
    private final String field;
    /** Why it was refused. */
    private final String reason;

    /**
     * @param file the file read or written
     * @param field path of the offending field inside the file, or empty when the whole file is at fault
     * @param reason what is wrong, in words
     */
    public DataFormatException(Path file, String field, String reason) {
        this(file, field, reason, null);
    }

    /**
     * @param file the file read or written
     * @param field path of the offending field inside the file, or empty when the whole file is at fault
     * @param reason what is wrong, in words
     * @param cause the underlying exception, kept for debugging (its text is already in the reason)
     */
    public DataFormatException(Path file, String field, String reason, Throwable cause) {
        super(message(file, field, reason), cause);
        this.file = String.valueOf(file);
        this.field = field == null ? "" : field;
        this.reason = oneLine(reason);
    }

    private static String message(Path file, String field, String reason) {
        String where = field == null || field.isEmpty() ? "" : field + ": ";
        return file + ": " + where + oneLine(reason);
    }

    // A message spread over several lines would break the command line's one-line error contract.
    private static String oneLine(String text) {
        return text == null ? "invalid data" : text.replaceAll("\\s*[\\r\\n]+\\s*", " ").trim();
    }

    /** @return the file, as given */
    public String file() {
        return file;
    }

    /** @return the path of the offending field, empty when the whole file is at fault */
    public String field() {
        return field;
    }

    /** @return the reason alone, without file and field */
    public String reason() {
        return reason;
    }
}
