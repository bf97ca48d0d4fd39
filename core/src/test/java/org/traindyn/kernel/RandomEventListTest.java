package org.traindyn.kernel;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/** Random scheduling, cancelling and rescheduling against a sorted reference list. */
class RandomEventListTest {

    @Test
    void firingOrderMatchesASortOnTimeThenSchedulingOrder() {
        Random rnd = new Random(7);
        for (int trial = 0; trial < 50; trial++) {
            Simulation sim = new Simulation(trial);
            List<Integer> fired = new ArrayList<>();
            List<TimeoutEvent> events = new ArrayList<>();
            // reference: {time, scheduling sequence, id} of what should fire
            List<double[]> expected = new ArrayList<>();
            int seq = 0;
            int n = 1 + rnd.nextInt(300);
            for (int i = 0; i < n; i++) {
                int id = i;
                // few distinct times, so that ties are common
                double t = rnd.nextInt(20) * 0.5;
                events.add(sim.scheduleAt(t, () -> fired.add(id)));
                expected.add(new double[] {t, seq++, id});
            }
            for (int k = 0; k < n / 3; k++) {
                int i = rnd.nextInt(n);
                TimeoutEvent e = events.get(i);
                boolean wasPending = e.isScheduled();
                assertEquals(wasPending, e.cancel());
                expected.removeIf(x -> x[2] == i);
                if (rnd.nextBoolean()) {
                    double t = rnd.nextInt(20) * 0.5;
                    e.scheduleAt(t);
                    expected.add(new double[] {t, seq++, i});
                }
            }
            expected.sort(Comparator.<double[]>comparingDouble(x -> x[0]).thenComparingDouble(x -> x[1]));
            List<Integer> want = new ArrayList<>();
            for (double[] x : expected) {
                want.add((int) x[2]);
            }
            sim.run();
            assertEquals(want, fired, "trial " + trial);
        }
    }
}
