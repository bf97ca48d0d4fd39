package org.traindyn.spark;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.traindyn.cli.Arguments;
import org.traindyn.dispatch.DispatchingRules;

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
     * Whether {@code --supervision} asks for the supervision at events, refused as {@code traindyn simulate} refuses it.
     *
     * @param args the arguments
     * @return true for {@code at-events}; false for {@code every-period} or none
     * @throws BadUsageException for another value
     */
    static boolean supervisionAtEvents(Arguments args) {
        return twoWay(args, "--supervision", "every-period", "at-events");
    }

    /**
     * Whether {@code --motion} asks for the motion planned in closed form, refused as {@code traindyn simulate} refuses
     * it.
     *
     * @param args the arguments
     * @return true for {@code closed-form}; false for {@code rk4} or none
     * @throws BadUsageException for another value
     */
    static boolean motionInClosedForm(Arguments args) {
        return twoWay(args, "--motion", "rk4", "closed-form");
    }

    /** An option of two values: false for the first (or none), true for the second; another refused naming both. */
    private static boolean twoWay(Arguments args, String option, String off, String on) {
        String value = args.optional(option);
        if (value == null || value.trim().equals(off)) {
            return false;
        }
        if (value.trim().equals(on)) {
            return true;
        }
        throw new BadUsageException(option + " must be " + off + " or " + on + ", was '" + Arguments.abbreviated(value)
                + "'");
    }

    /**
     * The dispatching rules of {@code --dispatching} and {@code --hold}, refused as {@code traindyn simulate} refuses
     * them.
     *
     * @param args the arguments
     * @return the rules (first come, first served when neither is given)
     * @throws BadUsageException for an unknown name, a hold time that is no finite number of seconds &gt;= 0, or a
     *     hold time without {@code --dispatching priorities}
     */
    static DispatchingRules dispatching(Arguments args) {
        String name = args.optional("--dispatching");
        String hold = args.optional("--hold");
        DispatchingRules rules = DispatchingRules.firstComeFirstServed();
        if (name != null) {
            try {
                rules = DispatchingRules.named(name.trim());
            } catch (IllegalArgumentException e) {
                throw new BadUsageException("--dispatching must be first-come-first-served, priorities or"
                        + " reservation-only, was '" + Arguments.abbreviated(name) + "'");
            }
        }
        if (hold == null) {
            return rules;
        }
        if (!rules.dispatches() || rules.order() != DispatchingRules.Order.PRIORITIES) {
            throw new BadUsageException("--hold goes with --dispatching priorities only (the dispatching is "
                    + rules.name() + ")");
        }
        double s;
        try {
            s = Double.parseDouble(hold.trim());
        } catch (NumberFormatException e) {
            throw new BadUsageException("--hold must be a number of seconds, was '" + Arguments.abbreviated(hold) + "'");
        }
        if (!(s >= 0.0) || Double.isInfinite(s)) {
            throw new BadUsageException(String.format(Locale.ROOT,
                    "--hold must be a finite number of seconds >= 0, was %s", s));
        }
        return rules.withHoldS(s);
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
