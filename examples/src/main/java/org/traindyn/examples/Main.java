package org.traindyn.examples;

import java.io.PrintStream;
import java.util.Arrays;
import org.traindyn.examples.casestudy.CaseStudy;

/**
 * Entry point of {@code ./traindyn}: no command or {@code example} runs the case study, everything else goes to
 * the library's command line ({@link org.traindyn.cli.Main}), which does not know the examples.
 */
public final class Main {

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
        if (args.length == 0) {
            return CaseStudy.run(args, out, err);
        }
        switch (args[0]) {
            case "example":
                return CaseStudy.run(Arrays.copyOfRange(args, 1, args.length), out, err);
            case "--help":
            case "-h":
            case "help":
                if (args.length > 1 && args[1].equals("example")) {
                    return CaseStudy.run(new String[] {"--help"}, out, err);
                }
                if (args.length > 1) {
                    return org.traindyn.cli.Main.run(args, out, err);
                }
                usage(out);
                return 0;
            default:
                return org.traindyn.cli.Main.run(args, out, err);
        }
    }

    private static void usage(PrintStream out) {
        out.println("usage: traindyn [COMMAND [OPTIONS]]");
        out.println("commands:");
        out.println("  example    the paper's case study (three stations, one direction) with the dynamics and at");
        out.println("             constant rates; writes its outputs under out/. The command run when none is given.");
        out.println("             Options: traindyn example --help");
        org.traindyn.cli.Main.printCommands(out);
    }
}
