package org.traindyn.cli;

import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.util.Arrays;
import java.util.Set;
import org.traindyn.io.DataFormatException;

/**
 * Entry point of the library's command line ({@code java -jar traindyn.jar}, {@code traindyn-standalone.jar}):
 * dispatches to the sub-commands. {@code ./traindyn} starts the examples module's main class, which runs the
 * example itself and hands every other command to {@link #run}; the library holds no example.
 */
public final class Main {

    /** Exit code for bad input or bad usage. */
    public static final int EXIT_BAD_INPUT = 2;
    /** What the library says when asked for the example (no command, or {@code example}). */
    static final String NO_EXAMPLE = "the example topology is not part of this JAR, which holds the library only:"
            + " ./traindyn in the repository runs it (module examples); traindyn --help lists the commands here";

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
                    err.println("traindyn: " + NO_EXAMPLE);
                    return EXIT_BAD_INPUT;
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
        out.println("usage: traindyn COMMAND [OPTIONS]");
        printCommands(out);
        out.println("The example topology (traindyn alone, traindyn example) is run by ./traindyn in the repository;");
        out.println("it is not part of the library.");
    }

    /**
     * Prints the library's commands as lines of a usage text, each indented to follow a first {@code usage:}
     * line; the examples module's {@code --help} lists its own commands first, then these.
     *
     * @param out where the lines go
     */
    public static void printCommands(PrintStream out) {
        out.println("       traindyn runtime --train FILE --path FILE [--json] [--out DIR]");
        out.println("                                     fastest running time of a train over a path");
        out.println("       traindyn --help               this text");
    }
}
