package org.traindyn.dispatch;

import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.ArrayList;
import java.util.List;

/**
 * The long run of {@link RandomTrafficTest}: {@code RandomTrafficRuns N GENERATOR RULES [THREADS [at-events[-closed-form]]]} runs
 * seeds 1 to N of the first ({@code first}) or the extended ({@code extended}) generator, dispatched by the named rules
 * ({@code first-come-first-served}, {@code priorities}, {@code reservation-only}), supervised every second or at
 * events ({@code at-events}; {@code at-events-closed-form} with the dynamics' trains planned in closed form), with the suite's checks after every event, and prints how many runs ended each way, with the seeds of those that did not end with every train gone.
 */
public final class RandomTrafficRuns {

    private RandomTrafficRuns() {
    }

    /**
     * @param args N, generator, rules, threads
     * @throws Exception if a run fails its checks
     */
    public static void main(String[] args) throws Exception {
        int n = Integer.parseInt(args[0]);
        boolean extended = args[1].equals("extended");
        DispatchingRules rules = DispatchingRules.named(args[2]);
        int threads = args.length > 3 ? Integer.parseInt(args[3]) : 1;
        boolean atEvents = args.length > 4 && args[4].startsWith("at-events");
        boolean closedForm = args.length > 4 && args[4].endsWith("closed-form");
        ExecutorService pool = Executors.newFixedThreadPool(threads);
        List<Future<String>> runs = new ArrayList<>();
        for (long seed = 1; seed <= n; seed++) {
            long s = seed;
            runs.add(pool.submit(() -> {
                try {
                    RandomTrafficTest.Outcome o = RandomTrafficTest.run(s, extended, rules, atEvents, closedForm);
                    return o.end().name() + (o.end() == RandomTrafficTest.End.ALL_LEFT ? "" : " seed " + s + ": "
                            + (o.deadlock != null ? o.deadlock : RandomTrafficTest.describe(o.model)));
                } catch (AssertionError | RuntimeException e) {
                    // A broken check (an overlap, a train beyond its authority, a wrong cycle): counted, named.
                    return "FAILED seed " + s + ": " + e.getMessage();
                }
            }));
        }
        Map<String, Integer> ends = new TreeMap<>();
        long t0 = System.nanoTime();
        for (Future<String> f : runs) {
            String r = f.get();
            String end = r.split(" ")[0];
            ends.merge(end, 1, Integer::sum);
            if (!end.equals("ALL_LEFT")) {
                System.out.println(r);
            }
        }
        pool.shutdown();
        System.out.printf(Locale.ROOT, "%s generator, %s%s: %d networks: %s (%.0f s)%n", args[1], rules.name(),
                atEvents ? ", supervised at events" + (closedForm ? ", in closed form" : "") : "", n, ends,
                (System.nanoTime() - t0) / 1e9);
    }
}
