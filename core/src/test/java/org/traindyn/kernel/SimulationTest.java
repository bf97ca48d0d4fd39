package org.traindyn.kernel;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;

class SimulationTest {

    @Test
    void eventsFireInTimeOrderAndTiesInSchedulingOrder() {
        Simulation sim = new Simulation(1);
        List<String> log = new ArrayList<>();
        sim.schedule(5, () -> log.add("c@" + sim.time()));
        sim.schedule(1, () -> log.add("a@" + sim.time()));
        sim.schedule(3, () -> log.add("b1@" + sim.time()));
        sim.schedule(3, () -> log.add("b2@" + sim.time()));
        sim.schedule(3, () -> log.add("b3@" + sim.time()));
        sim.run();
        assertEquals(List.of("a@1.0", "b1@3.0", "b2@3.0", "b3@3.0", "c@5.0"), log);
        assertEquals(5.0, sim.time());
        assertEquals(5, sim.firedEvents());
    }

    @Test
    void eventScheduledDuringActionsAtSameTimeFiresAfterTheOthersAlreadyPending() {
        Simulation sim = new Simulation(1);
        List<String> log = new ArrayList<>();
        sim.schedule(2, () -> {
            log.add("first");
            sim.schedule(0, () -> log.add("zero-delay"));
        });
        sim.schedule(2, () -> log.add("second"));
        sim.run();
        assertEquals(List.of("first", "second", "zero-delay"), log);
    }

    @Test
    void tiesStayInSchedulingOrderWithManyEvents() {
        // Enough events to exercise the heap's sift-down with equal keys.
        Simulation sim = new Simulation(1);
        List<Integer> order = new ArrayList<>();
        for (int i = 0; i < 500; i++) {
            int id = i;
            sim.schedule(i % 7, () -> order.add(id));
        }
        sim.run();
        int prevTime = -1;
        int prevId = -1;
        for (int id : order) {
            int t = id % 7;
            if (t == prevTime) {
                assertTrue(id > prevId, "tie broken out of scheduling order: " + prevId + " then " + id);
            } else {
                assertTrue(t > prevTime);
            }
            prevTime = t;
            prevId = id;
        }
        assertEquals(500, order.size());
    }

    @Test
    void cyclicEventFiresAtFirstThenEveryPeriodWithoutDrift() {
        Simulation sim = new Simulation(1);
        List<Double> times = new ArrayList<>();
        sim.scheduleCyclic(2.0, 0.1, () -> times.add(sim.time()));
        sim.runUntil(3.0);
        assertEquals(11, times.size());
        for (int k = 0; k < times.size(); k++) {
            assertEquals(2.0 + k * 0.1, times.get(k), 0.0, "occurrence " + k);
        }
        assertEquals(3.0, sim.time());
    }

    @Test
    void cyclicEventCancelledFromItsOwnActionStops() {
        Simulation sim = new Simulation(1);
        List<Double> times = new ArrayList<>();
        CyclicEvent[] handle = new CyclicEvent[1];
        handle[0] = sim.scheduleCyclic(0.0, 10.0, () -> {
            times.add(sim.time());
            if (times.size() == 3) {
                assertTrue(handle[0].cancel());
            }
        });
        sim.run();
        assertEquals(List.of(0.0, 10.0, 20.0), times);
        assertEquals(3, handle[0].occurrences());
        assertFalse(handle[0].isScheduled());
        assertEquals(0, sim.pendingEvents());
    }

    @Test
    void cyclicEventCancelledFromOutside() {
        Simulation sim = new Simulation(1);
        List<Double> times = new ArrayList<>();
        CyclicEvent c = sim.scheduleCyclic(1.0, 1.0, () -> times.add(sim.time()));
        sim.schedule(3.5, c::cancel);
        sim.runUntil(100.0);
        assertEquals(List.of(1.0, 2.0, 3.0), times);
        assertEquals(100.0, sim.time());
    }

    @Test
    void cancelRemovesAPendingEventAndReportsWhetherItWasPending() {
        Simulation sim = new Simulation(1);
        List<String> log = new ArrayList<>();
        TimeoutEvent a = sim.schedule(1, () -> log.add("a"));
        TimeoutEvent b = sim.schedule(2, () -> log.add("b"));
        sim.schedule(3, () -> log.add("c"));
        assertTrue(b.cancel());
        assertFalse(b.cancel());
        assertEquals(2, sim.pendingEvents());
        sim.run();
        assertEquals(List.of("a", "c"), log);
        assertFalse(a.cancel(), "a fired already");
    }

    @Test
    void rescheduleMovesAnEvent() {
        Simulation sim = new Simulation(1);
        List<Double> times = new ArrayList<>();
        TimeoutEvent e = sim.schedule(10, () -> times.add(sim.time()));
        e.reschedule(4);
        assertEquals(4.0, e.time());
        sim.run();
        assertEquals(List.of(4.0), times);
    }

    @Test
    void anEventKnowsItsTimeAndCanBeScheduledAgainAfterFiring() {
        Simulation sim = new Simulation(1);
        List<Double> times = new ArrayList<>();
        Event e = new Event(sim) {
            @Override
            protected void actions() {
                times.add(time());
                if (times.size() < 3) {
                    schedule(2.5);
                }
            }
        };
        assertTrue(Double.isNaN(e.time()));
        e.schedule(1.0);
        assertTrue(e.isScheduled());
        assertEquals(1.0, e.time());
        sim.run();
        assertEquals(List.of(1.0, 3.5, 6.0), times);
    }

    @Test
    void schedulingInThePastOrWithBadDelaysIsRefused() {
        Simulation sim = new Simulation(1);
        sim.runUntil(10.0);
        TimeoutEvent e = new TimeoutEvent(sim, () -> { });
        IllegalArgumentException neg = assertThrows(IllegalArgumentException.class, () -> e.schedule(-1.0));
        assertTrue(neg.getMessage().contains("-1.0"), neg.getMessage());
        IllegalArgumentException nan = assertThrows(IllegalArgumentException.class, () -> e.schedule(Double.NaN));
        assertTrue(nan.getMessage().contains("NaN"), nan.getMessage());
        assertThrows(IllegalArgumentException.class, () -> e.schedule(Double.POSITIVE_INFINITY));
        IllegalArgumentException past = assertThrows(IllegalArgumentException.class, () -> e.scheduleAt(9.0));
        assertTrue(past.getMessage().contains("9.0") && past.getMessage().contains("10.0"), past.getMessage());
        assertThrows(IllegalArgumentException.class, () -> sim.scheduleAt(Double.NaN, () -> { }));
        assertThrows(IllegalArgumentException.class, () -> sim.scheduleCyclic(0, 0, () -> { }));
        assertThrows(IllegalArgumentException.class, () -> sim.scheduleCyclic(0, Double.NaN, () -> { }));
        assertEquals(0, sim.pendingEvents(), "refused events leave nothing behind");
    }

    @Test
    void schedulingTwiceIsRefused() {
        Simulation sim = new Simulation(1);
        TimeoutEvent e = sim.schedule(1, () -> { });
        IllegalStateException ex = assertThrows(IllegalStateException.class, () -> e.schedule(2));
        assertTrue(ex.getMessage().contains("already pending"), ex.getMessage());
        assertEquals(1.0, e.time());
    }

    @Test
    void anEventOfAnotherSimulationIsRefusedAndRunCannotBeNested() {
        Simulation sim = new Simulation(1);
        Simulation other = new Simulation(2);
        TimeoutEvent e = new TimeoutEvent(other, () -> { });
        assertThrows(IllegalArgumentException.class, () -> sim.enqueue(e, 1.0));
        sim.schedule(1, sim::run);
        IllegalStateException nested = assertThrows(IllegalStateException.class, sim::run);
        assertTrue(nested.getMessage().contains("nested"));
        assertFalse(sim.isRunning());
    }

    @Test
    void runUntilRunsEventsAtTheEndTimeAndLeavesTheClockExactlyThere() {
        Simulation sim = new Simulation(1);
        List<Double> times = new ArrayList<>();
        for (double t : new double[] {1.0, 2.0, 2.5, 3.0}) {
            sim.scheduleAt(t, () -> times.add(sim.time()));
        }
        sim.runUntil(2.5);
        assertEquals(List.of(1.0, 2.0, 2.5), times);
        assertEquals(2.5, sim.time());
        assertEquals(1, sim.pendingEvents());
        assertEquals(3.0, sim.nextEventTime());
        sim.runUntil(2.75);
        assertEquals(2.75, sim.time(), 0.0);
        sim.runUntil(2.75);
        assertEquals(2.75, sim.time(), 0.0);
        assertThrows(IllegalArgumentException.class, () -> sim.runUntil(1.0));
        assertThrows(IllegalArgumentException.class, () -> sim.runUntil(Double.NaN));
        sim.run();
        assertEquals(3.0, sim.time());
        assertEquals(Double.POSITIVE_INFINITY, sim.nextEventTime());
    }

    @Test
    void stopEndsTheLoopAfterTheCurrentEventAndTheClockStaysThere() {
        Simulation sim = new Simulation(1);
        List<Double> times = new ArrayList<>();
        sim.scheduleCyclic(0, 1, () -> {
            times.add(sim.time());
            if (sim.time() == 4.0) {
                sim.stop();
            }
        });
        sim.runUntil(100);
        assertEquals(5, times.size());
        assertEquals(4.0, sim.time());
        sim.runUntil(6);
        assertEquals(7, times.size(), "runs again after a stop");
        assertEquals(6.0, sim.time());
    }

    @Test
    void sameSeedGivesTheSameRandomSequence() {
        Simulation a = new Simulation(42);
        Simulation b = new Simulation(42);
        Simulation c = new Simulation(43);
        boolean differs = false;
        for (int i = 0; i < 100; i++) {
            double x = a.random().nextDouble();
            assertEquals(x, b.random().nextDouble());
            differs |= x != c.random().nextDouble();
        }
        assertTrue(differs);
        assertEquals(42, a.seed());
    }

    @Test
    void currentIsSetWhileRunningAndRestoredAfterwards() {
        Simulation sim = new Simulation(1);
        assertEquals(Optional.empty(), Simulation.currentIfAny());
        IllegalStateException none = assertThrows(IllegalStateException.class, Simulation::current);
        assertTrue(none.getMessage().contains("makeCurrent"), none.getMessage());
        Simulation[] seen = new Simulation[1];
        sim.schedule(1, () -> seen[0] = Simulation.current());
        sim.run();
        assertSame(sim, seen[0]);
        assertEquals(Optional.empty(), Simulation.currentIfAny());
    }

    @Test
    void currentIsRestoredEvenWhenAnEventThrows() {
        Simulation sim = new Simulation(1);
        sim.schedule(1, () -> {
            throw new IllegalStateException("boom");
        });
        assertThrows(IllegalStateException.class, sim::run);
        assertEquals(Optional.empty(), Simulation.currentIfAny());
        assertFalse(sim.isRunning());
        assertEquals(1.0, sim.time());
    }

    @Test
    void anEventWithoutASimulationNeedsACurrentOne() {
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> new Event() {
            @Override
            protected void actions() {
            }
        });
        assertTrue(e.getMessage().contains("no simulation is current"), e.getMessage());
    }

    @Test
    @SuppressWarnings("try") // the scopes are used for their effect only
    void makeCurrentNestsAndRestoresThePreviousSimulation() {
        Simulation a = new Simulation(1);
        Simulation b = new Simulation(2);
        try (Simulation.Scope sa = a.makeCurrent()) {
            assertSame(a, Simulation.current());
            try (Simulation.Scope sb = b.makeCurrent()) {
                assertSame(b, Simulation.current());
                // an event created without a simulation binds to the current one
                Event e = new Event() {
                    @Override
                    protected void actions() {
                    }
                };
                assertSame(b, e.simulation());
            }
            assertSame(a, Simulation.current());
            // running another simulation inside restores this one afterwards
            b.schedule(1, () -> assertSame(b, Simulation.current()));
            b.run();
            assertSame(a, Simulation.current());
        }
        assertEquals(Optional.empty(), Simulation.currentIfAny());
    }

    @Test
    void runAsCurrentAndCallAsCurrentRestoreWhatWasThere() {
        Simulation a = new Simulation(1);
        Simulation b = new Simulation(2);
        a.runAsCurrent(() -> {
            assertSame(a, Simulation.current());
            assertSame(b, b.callAsCurrent(Simulation::current));
            assertSame(a, Simulation.current());
        });
        assertEquals(Optional.empty(), Simulation.currentIfAny());
    }

    @Test
    void attachmentsAreCreatedOncePerSimulation() {
        Simulation a = new Simulation(1);
        Simulation b = new Simulation(1);
        int[] created = new int[1];
        StringBuilder sa = a.attachment(StringBuilder.class, () -> {
            created[0]++;
            return new StringBuilder("a");
        });
        assertSame(sa, a.attachment(StringBuilder.class, StringBuilder::new));
        assertEquals(1, created[0]);
        assertEquals(Optional.empty(), b.findAttachment(StringBuilder.class));
        assertNotSame(sa, b.attachment(StringBuilder.class, StringBuilder::new));
        assertSame(sa, a.findAttachment(StringBuilder.class).orElseThrow());
        // a supplier may attach other objects to the same simulation
        Integer n = a.attachment(Integer.class, () -> a.attachment(Long.class, () -> 7L).intValue());
        assertEquals(7, n);
    }

    @Test
    void neighbouringSeedsDifferFromTheFirstDraw() {
        // java.util.Random seeded 1 to 5 draws 0.7309, 0.7311, 0.7311, 0.7306, 0.7305 first: the
        // simulation scrambles its seed, so replications seeded 1, 2, 3, … start apart.
        double[] first = new double[5];
        for (int s = 1; s <= 5; s++) {
            first[s - 1] = new Simulation(s).random().nextDouble();
        }
        for (int i = 0; i < first.length; i++) {
            for (int j = i + 1; j < first.length; j++) {
                org.junit.jupiter.api.Assertions.assertTrue(Math.abs(first[i] - first[j]) > 0.01,
                        java.util.Arrays.toString(first));
            }
        }
        org.junit.jupiter.api.Assertions.assertEquals(new Simulation(3).random().nextDouble(),
                new Simulation(3).random().nextDouble(), "the same seed, the same draws");
    }
}
