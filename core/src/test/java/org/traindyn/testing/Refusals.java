package org.traindyn.testing;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.function.Executable;

/** Assertions on refused input: an {@link IllegalArgumentException} whose message names the field and the value. */
public final class Refusals {

    private Refusals() {
    }

    /**
     * Asserts that the action is refused with a message containing every fragment.
     *
     * @param action the construction or call that must fail
     * @param fragments pieces the message must contain: the field's name, the value, the range
     * @return the refusal, for further checks
     */
    public static IllegalArgumentException assertRefused(Executable action, String... fragments) {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, action);
        for (String f : fragments) {
            assertTrue(e.getMessage().contains(f), () -> "message '" + e.getMessage() + "' lacks '" + f + "'");
        }
        return e;
    }
}
