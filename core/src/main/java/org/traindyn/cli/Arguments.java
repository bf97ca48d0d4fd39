package org.traindyn.cli;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.nio.file.Paths;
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
     * @param args the arguments after the sub-command
     * @param flagNames options that take no value
     * @param valueNames options that take a value
     * @throws UsageException for an unknown option, a value option without its value, an option given twice
     *         or an argument that is no option
     */
    public Arguments(String[] args, Set<String> flagNames, Set<String> valueNames) {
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

    /**
     * An argument for a message: at most 60 characters of it.
     *
     * @param a the argument
     * @return it, abbreviated
     */
    public static String abbreviated(String a) {
        return a.length() > 60 ? a.substring(0, 60) + "..." : a;
    }

    /**
     * @param name the flag, with its {@code --}
     * @return whether it was given
     */
    public boolean flag(String name) {
        used.add(name);
        return flags.contains(name);
    }

    /**
     * @param name the option, with its {@code --}
     * @return its value, or null if it was not given
     */
    public String optional(String name) {
        used.add(name);
        return values.get(name);
    }

    /**
     * @param name the option, with its {@code --}
     * @return its value
     * @throws UsageException if it was not given
     */
    public String required(String name) {
        String v = optional(name);
        if (v == null) {
            throw new UsageException(name + " is required");
        }
        return v;
    }

    /**
     * A file or directory name given with an option; one the platform cannot express is a usage error.
     *
     * @param name the name as given
     * @param option the option it was given with, for the message
     * @return the path
     * @throws UsageException if the name is no valid file name here
     */
    public static Path path(String name, String option) {
        try {
            return Paths.get(name);
        } catch (InvalidPathException e) {
            throw new UsageException(option + " '" + abbreviated(name) + "' is no valid file name: " + e.getReason());
        }
    }

    /** Refuses an option that was understood but not asked for (a programming error if ever): call it after reading them all. */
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
