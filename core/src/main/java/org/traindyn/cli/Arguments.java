package org.traindyn.cli;

import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;

/**
 * Command-line options of the form {@code --name value} and {@code --flag}, checked for typos. Public for the
 * examples module, whose {@code ./traindyn example} parses its options the same way; errors are
 * {@link UsageException}s.
 */
public final class Arguments {

    private final Map<String, String> values = new HashMap<>();
    private final Set<String> flags = new HashSet<>();
    private final Set<String> used = new HashSet<>();

    /**
     * Reads the options (whether each is known is checked by {@link #rejectUnused}).
     *
     * @param args the arguments after the sub-command
     * @param flagNames options that take no value
     */
    public Arguments(String[] args, Set<String> flagNames) {
        for (int i = 0; i < args.length; i++) {
            String a = args[i];
            if (!a.startsWith("--")) {
                throw new UsageException("unexpected argument '" + a + "'");
            }
            if (flagNames.contains(a)) {
                flags.add(a);
            } else if (i + 1 < args.length && !args[i + 1].startsWith("--")) {
                if (values.put(a, args[++i]) != null) {
                    throw new UsageException(a + " is given twice");
                }
            } else {
                throw new UsageException(a + " needs a value");
            }
        }
    }

    /** Whether the flag {@code name} (with its {@code --}) was given. */
    public boolean flag(String name) {
        used.add(name);
        return flags.contains(name);
    }

    /** The value of the option {@code name}, or null if it was not given. */
    public String optional(String name) {
        used.add(name);
        return values.get(name);
    }

    /** The value of the option {@code name}; a {@link UsageException} if it was not given. */
    public String required(String name) {
        String v = optional(name);
        if (v == null) {
            throw new UsageException(name + " is required");
        }
        return v;
    }

    /** Refuses with a {@link UsageException} every option given but never read: call it after reading them all. */
    public void rejectUnused() {
        for (String k : values.keySet()) {
            if (!used.contains(k)) {
                throw new UsageException("unknown option " + k);
            }
        }
        for (String k : flags) {
            if (!used.contains(k)) {
                throw new UsageException("unknown option " + k);
            }
        }
    }
}
