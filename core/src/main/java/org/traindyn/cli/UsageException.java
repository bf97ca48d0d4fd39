package org.traindyn.cli;

/** A command line that cannot be understood; the message says what is wrong. */
public final class UsageException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    UsageException(String message) {
        super(message);
    }
}
