package org.traindyn.spark;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.traindyn.cli.Arguments;

/** Option values shared by the commands, checked as the library's command line checks its own. */
final class Options {

    private Options() {
    }

    /**
     * A whole-number option within bounds.
     *
     * @param args the arguments
     * @param option its name
     * @param min the least value
     * @param max the largest value
     * @param dflt its value when not given
     * @return its value
     * @throws BadUsageException if it is no whole number or out of bounds
     */
    static long integer(Arguments args, String option, long min, long max, long dflt) {
        String v = args.optional(option);
        if (v == null) {
            return dflt;
        }
        long n;
        try {
            n = Long.parseLong(v.trim());
        } catch (NumberFormatException e) {
            throw new BadUsageException(option + " must be a whole number, was '" + Arguments.abbreviated(v) + "'");
        }
        if (n < min || n > max) {
            throw new BadUsageException(String.format(Locale.ROOT, "%s must be between %d and %d, was %d", option, min,
                    max, n));
        }
        return n;
    }

    /**
     * An output folder: absent or a folder.
     *
     * @param args the arguments
     * @param option its name
     * @return the folder as given, or null if not given
     * @throws BadUsageException if it names something that is not a folder
     */
    static String outDir(Arguments args, String option) {
        String outDir = args.optional(option);
        if (outDir != null) {
            Path dir = Arguments.path(outDir, option);
            if (Files.exists(dir) && !Files.isDirectory(dir)) {
                throw new BadUsageException(option + " " + outDir + " is not a directory");
            }
        }
        return outDir;
    }
}
