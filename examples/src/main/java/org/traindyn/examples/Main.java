package org.traindyn.examples;

import java.io.PrintStream;
import java.util.Arrays;
import java.util.List;
import org.traindyn.cli.Arguments;
import org.traindyn.examples.casestudy.CaseStudy;
import org.traindyn.examples.passingloop.PassingLoop;
import org.traindyn.examples.peers.PeerComparison;

/**
 * Entry point of {@code ./traindyn}: no command or {@code example} runs the case study, {@code example NAME}
 * runs the example of that name, everything else goes to the library's command line
 * ({@link org.traindyn.cli.Main}), which does not know the examples.
 */
public final class Main {

    /** The name of the case study on the command line. */
    public static final String CASE_STUDY = "case-study";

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
                return example(Arrays.copyOfRange(args, 1, args.length), out, err);
            case "--help":
            case "-h":
            case "help":
                if (args.length > 1 && args[1].equals("example")) {
                    exampleUsage(out);
                    return 0;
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

    /** {@code example [NAME] [OPTIONS]}: options alone (or nothing) are the case study's, as before there were two. */
    private static int example(String[] args, PrintStream out, PrintStream err) {
        if (args.length == 0 || args[0].startsWith("-")) {
            if (List.of(args).contains("--help") || List.of(args).contains("-h")) {
                exampleUsage(out);
                return 0;
            }
            return CaseStudy.run(args, out, err);
        }
        String[] rest = Arrays.copyOfRange(args, 1, args.length);
        switch (args[0]) {
            case CASE_STUDY:
                return CaseStudy.run(rest, out, err);
            case PassingLoop.NAME:
                return PassingLoop.run(rest, out, err);
            case PeerComparison.NAME:
                return PeerComparison.run(rest, out, err);
            default:
                err.println("traindyn example: unknown example '" + Arguments.abbreviated(args[0]) + "' (the examples are "
                        + CASE_STUDY + ", " + PassingLoop.NAME + " and " + PeerComparison.NAME
                        + "; traindyn example --help lists them)");
                return CaseStudy.EXIT_BAD_INPUT;
        }
    }

    private static void exampleUsage(PrintStream out) {
        out.println("usage: traindyn example [NAME] [OPTIONS]");
        out.println("examples:");
        out.println("  " + CASE_STUDY + "    the paper's case study (three stations, one direction), with the dynamics and");
        out.println("                at constant rates; the example run when no name is given");
        out.println("  " + PassingLoop.NAME + "  a single line with a passing loop, trains from both ends, signals and route");
        out.println("                reservation; options: traindyn example " + PassingLoop.NAME + " --help");
        out.println("  " + PeerComparison.NAME + "         SUMO's and MATSim railsim's single-track tests on our network files, beside");
        out.println("                the peers' published outputs (run from the repository's root)");
        out.println();
        CaseStudy.usage(out);
    }

    private static void usage(PrintStream out) {
        out.println("usage: traindyn [COMMAND [OPTIONS]]");
        out.println("commands:");
        out.println("  example    the examples: the paper's case study (three stations, one direction; the command run");
        out.println("             when none is given, outputs under out/) and 'example " + PassingLoop.NAME + "' (a single");
        out.println("             line with a passing loop). Options and the list: traindyn example --help");
        org.traindyn.cli.Main.printCommands(out);
    }
}
