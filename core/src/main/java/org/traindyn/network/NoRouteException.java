package org.traindyn.network;

/** Thrown when the network holds no way between two places, or a given list of tracks is not a way. */
public class NoRouteException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    /**
     * Creates the exception.
     *
     * @param message says which tracks and why
     */
    public NoRouteException(String message) {
        super(message);
    }
}
