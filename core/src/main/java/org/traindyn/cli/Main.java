package org.traindyn.cli;

import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.util.Arrays;
import java.util.Set;
import org.traindyn.examples.casestudy.CaseStudy;
import org.traindyn.io.DataFormatException;

/** Entry point of {@code ./traindyn}: dispatches to the sub-commands. */
public final class Main {

    /** Exit code for bad input or bad usage. */
    public static final int EXIT_BAD_INPUT = 2;

    private Main() {
    }

    /**
     * Runs a command and exits with its status.
     *
     * @param args command-line arguments
     */
    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    /**
     * Runs a command.
     *
     * @param args command-line arguments
     * @param out standard output
     * @param err standard error
     * @return the exit status: 0 on success, 2 on bad input or usage
     */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (args.length > 0 && (args[0].equals("--help") || args[0].equals("-h") || args[0].equals("help"))) {
            usage(out);
            return 0;
        }
        String command = args.length == 0 ? "example" : args[0];
        String[] rest = args.length == 0 ? new String[0] : Arrays.copyOfRange(args, 1, args.length);
        try {
            switch (command) {
                case "runtime":
                    return RuntimeCommand.run(new Arguments(rest, Set.of("--json", "--help")), out, err);
                case "example":
                    return CaseStudy.run(rest, out, err);
                default:
                    throw new UsageException("unknown command '" + command + "'");
            }
        } catch (UsageException e) {
            err.println("traindyn: " + e.getMessage() + " (traindyn --help lists the options)");
            return EXIT_BAD_INPUT;
        } catch (DataFormatException | UncheckedIOException e) {
            err.println("traindyn: " + oneLine(e.getMessage()));
            return EXIT_BAD_INPUT;
        }
    }

    private static String oneLine(String message) {
        return message == null ? "error" : message.replaceAll("\\s*\\R\\s*", " ");
    }

    static void usage(PrintStream out) {
        out.println("usage: traindyn                      run the example topology, outputs under out/");
        out.println("       traindyn example [--scenario FILE] [--out DIR] [--seed N] [--duration S]");
        out.println("                                     the same with options (traindyn example --help)");
        out.println("       traindyn runtime --train FILE --path FILE [--json] [--out DIR]");
        out.println("                                     fastest running time of a train over a path");
        out.println("       traindyn --help               this text");
    }
}
