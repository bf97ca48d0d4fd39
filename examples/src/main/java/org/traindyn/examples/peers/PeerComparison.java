package org.traindyn.examples.peers;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.traindyn.dispatch.DispatchingRules;

/**
 * {@code traindyn example peers [--dispatching RULES]}: runs the peers' scenarios ({@link PeerScenarios}) and prints
 * each beside what the peer's published output says.
 */
public final class PeerComparison {

    /** The example's name on the command line. */
    public static final String NAME = "peers";

    private PeerComparison() {
    }

    /**
     * Runs the example.
     *
     * @param args {@code [--dispatching RULES]}
     * @param out the tables
     * @param err errors
     * @return 0, or 2 on bad usage
     */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        DispatchingRules rules = DispatchingRules.firstComeFirstServed();
        if (args.length == 2 && args[0].equals("--dispatching")) {
            try {
                rules = DispatchingRules.named(args[1]);
            } catch (IllegalArgumentException e) {
                err.println("traindyn example " + NAME + ": " + e.getMessage());
                return 2;
            }
        } else if (args.length != 0) {
            err.println("usage: traindyn example " + NAME + " [--dispatching first-come-first-served|priorities"
                    + "|reservation-only]");
            return 2;
        }
        Path data = Path.of("examples", "data", "peers");
        if (!Files.isDirectory(data)) {
            err.println("traindyn example " + NAME + ": the network files are in examples/data/peers: run it from the"
                    + " repository's root");
            return 2;
        }
        for (PeerScenario sc : PeerScenarios.all()) {
            Map<String, PeerRun.Record> r = PeerRun.run(sc, data, rules);
            out.print(PeerRun.table(sc, r));
            out.println();
        }
        return 0;
    }
}
