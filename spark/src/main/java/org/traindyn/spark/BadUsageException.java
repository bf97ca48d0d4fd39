package org.traindyn.spark;

/** A command line of {@code traindyn-spark} that cannot be understood; the message says what is wrong. */
final class BadUsageException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    BadUsageException(String message) {
        super(message);
    }
}
