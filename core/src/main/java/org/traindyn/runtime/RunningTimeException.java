package org.traindyn.runtime;

/** A running time that cannot be computed: the route is impossible for the train (e.g. it stalls on a climb). */
public final class RunningTimeException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    /**
     * @param message what went wrong, with the position and speed concerned
     */
    public RunningTimeException(String message) {
        super(message);
    }
}
