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
     * @param valueNames options that take a value
     * @throws UsageException for an unknown option, a value option without its value, an option given twice
     *         or an argument that is no option
     */
    Arguments(String[] args, Set<String> flagNames, Set<String> valueNames) {
        for (int i = 0; i < args.length; i++) {
            String a = args[i];
            if (!a.startsWith("--")) {
                throw new UsageException("unexpected argument '" + abbreviated(a) + "'");
            }
            if (flagNames.contains(a)) {
                flags.add(a);
            } else if (!valueNames.contains(a)) {
                throw new UsageException("unknown option " + abbreviated(a));
            } else if (i + 1 < args.length && !args[i + 1].startsWith("--")) {
                if (values.put(a, args[++i]) != null) {
                    throw new UsageException(a + " is given twice");
                }
            } else {
                throw new UsageException(a + " needs a value");
            }
        }
    }

    /** An argument for a message: at most 60 characters of it. */
    static String abbreviated(String a) {
        return a.length() > 60 ? a.substring(0, 60) + "..." : a;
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

    /** Refuses an option that was understood but not asked for (a programming error if ever). */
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
