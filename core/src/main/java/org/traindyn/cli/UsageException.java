package org.traindyn.cli;

/** A command line that cannot be understood; the message says what is wrong (thrown by {@link Arguments}). */
public final class UsageException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    /**
     * Makes one.
     *
     * @param message what is wrong, one line
     */
    public UsageException(String message) {
        super(message);
    }
}
