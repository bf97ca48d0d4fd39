package org.traindyn.kernel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;

/** Two simulations in two threads must behave as if run one after the other (DESIGN.md §3). */
class ParallelSimulationsTest {

    /** Stands in for a per-simulation singleton such as TrainDynamics.getInstance(). */
    static final class Registry {
        final List<String> entries = new ArrayList<>();

        static Registry getInstance() {
            return Simulation.current().attachment(Registry.class, Registry::new);
        }
    }

    /** A small model: random arrivals, each recorded in the per-simulation registry by a cyclic scan. */
    static List<String> model(Simulation sim, CountDownLatch bothStarted) {
        List<String> trace = new ArrayList<>();
        sim.schedule(0, () -> {
            if (bothStarted != null) {
                bothStarted.countDown();
                try {
                    // Make both threads overlap so that any shared state would mix.
                    bothStarted.await(5, TimeUnit.SECONDS);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        });
        for (int i = 0; i < 50; i++) {
            int id = i;
            sim.schedule(sim.random().nextDouble() * 100, () -> Registry.getInstance().entries.add("train" + id));
        }
        sim.scheduleCyclic(0.0, 1.0, () -> {
            Registry r = Registry.getInstance();
            trace.add(String.format(java.util.Locale.ROOT, "%.1f:%d:%.6f",
                    sim.time(), r.entries.size(), sim.random().nextDouble()));
            assertSame(sim, Simulation.current());
        });
        sim.runUntil(120.0);
        trace.add("final:" + sim.attachment(Registry.class, Registry::new).entries);
        return trace;
    }

    static List<String> runModel(long seed, CountDownLatch latch) {
        Simulation sim = new Simulation(seed);
        List<String> trace = model(sim, latch);
        // after the run, read the registry through makeCurrent
        trace.add("entries:" + sim.callAsCurrent(() -> Registry.getInstance().entries.size()));
        return trace;
    }

    @Test
    void twoSimulationsInTwoThreadsGiveTheSameResultsAsSequentially() throws Exception {
        List<String> seqA = runModel(11, null);
        List<String> seqB = runModel(22, null);
        assertTrue(!seqA.equals(seqB), "different seeds make different runs");

        ExecutorService pool = Executors.newFixedThreadPool(2);
        try {
            CountDownLatch latch = new CountDownLatch(2);
            Future<List<String>> a = pool.submit(() -> runModel(11, latch));
            Future<List<String>> b = pool.submit(() -> runModel(22, latch));
            assertEquals(seqA, a.get(30, TimeUnit.SECONDS));
            assertEquals(seqB, b.get(30, TimeUnit.SECONDS));
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void currentDiffersPerThread() throws Exception {
        Simulation a = new Simulation(1);
        Simulation b = new Simulation(2);
        CountDownLatch latch = new CountDownLatch(2);
        Simulation[] seen = new Simulation[2];
        Thread ta = new Thread(() -> {
            a.schedule(1, () -> {
                latch.countDown();
                await(latch);
                seen[0] = Simulation.current();
            });
            a.run();
        });
        Thread tb = new Thread(() -> {
            b.schedule(1, () -> {
                latch.countDown();
                await(latch);
                seen[1] = Simulation.current();
            });
            b.run();
        });
        ta.start();
        tb.start();
        ta.join(10_000);
        tb.join(10_000);
        assertSame(a, seen[0]);
        assertSame(b, seen[1]);
        assertNotSame(seen[0], seen[1]);
    }

    private static void await(CountDownLatch latch) {
        try {
            latch.await(5, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
