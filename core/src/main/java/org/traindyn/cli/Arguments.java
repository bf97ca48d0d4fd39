package org.traindyn.cli;

import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Set;

/** Command-line options of the form {@code --name value} and {@code --flag}, checked for typos. */
final class Arguments {

    private final Map<String, String> values = new HashMap<>();
    private final Set<String> flags = new HashSet<>();
    private final Set<String> used = new HashSet<>();

    /**
     * @param args the arguments after the sub-command
     * @param flagNames options that take no value
     */
    Arguments(String[] args, Set<String> flagNames) {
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

    boolean flag(String name) {
        used.add(name);
        return flags.contains(name);
    }

    String optional(String name) {
        used.add(name);
        return values.get(name);
    }

    String required(String name) {
        String v = optional(name);
        if (v == null) {
            throw new UsageException(name + " is required");
        }
        return v;
    }

    void rejectUnused() {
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
