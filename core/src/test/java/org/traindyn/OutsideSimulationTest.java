package org.traindyn;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CyclicBarrier;
import org.junit.jupiter.api.Test;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.testing.KinematicHost;
import org.traindyn.testing.TestTrains;

/**
 * TrainDynamics as AnyLogic uses it: no simulation of ours on the thread, the host tool's own clock,
 * and parallel experiments running several models at once in one JVM.
 */
class OutsideSimulationTest {

    /** A model as an AnyLogic replication would run it: startup code, a 1 s cyclic event, a stop. */
    static double[] runModel(double requiredMps, double stopAtM, CyclicBarrier lockstep) throws Exception {
        TrainDynamics.reset();
        double[] clock = {0.0};
        ShapePolyLine approach = ShapePolyLine.of(0, 0, 2000, 0);
        ShapePolyLine arc = ShapePolyLine.of(2000, 0, 2500, 150, 3000, 0);
        ShapePolyLine station = ShapePolyLine.of(3000, 0, 9000, 0);
        TrainDynamics td = TrainDynamics.getInstance();
        td.addArc(arc, 700);
        td.addGradient(station, 3.0);
        KinematicHost host = new KinematicHost(TestTrains.osrdStandard(), () -> clock[0], approach, arc, station);
        host.stopAt(stopAtM);
        td.addTrain(host);
        td.accelerate(host, requiredMps);
        List<Double> trace = new ArrayList<>();
        for (int k = 0; k <= 600; k++) {
            clock[0] = k;
            if (lockstep != null && k % 50 == 0) {
                lockstep.await();
            }
            td.calculateSpeeds(clock[0]);
            trace.add(host.position());
            trace.add(host.speedMps());
        }
        assertEquals(1, td.trains().size(), "this thread's instance holds only its own train");
        return trace.stream().mapToDouble(Double::doubleValue).toArray();
    }

    @Test
    void twoModelsInTwoThreadsGiveTheSameResultsAsOneAfterTheOther() throws Exception {
        double[] firstAlone = runModel(30.0, 6000.0, null);
        double[] secondAlone = runModel(40.0, 7000.0, null);
        double[][] parallel = new double[2][];
        TrainDynamics[] instances = new TrainDynamics[2];
        CyclicBarrier lockstep = new CyclicBarrier(2);
        Thread a = new Thread(() -> {
            try {
                parallel[0] = runModel(30.0, 6000.0, lockstep);
                instances[0] = TrainDynamics.getInstance();
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        Thread b = new Thread(() -> {
            try {
                parallel[1] = runModel(40.0, 7000.0, lockstep);
                instances[1] = TrainDynamics.getInstance();
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        a.start();
        b.start();
        a.join();
        b.join();
        assertNotSame(instances[0], instances[1]);
        assertArrayEquals(firstAlone, parallel[0], 0.0, "bit for bit");
        assertArrayEquals(secondAlone, parallel[1], 0.0, "bit for bit");
        assertEquals(6000.0, firstAlone[firstAlone.length - 2], 0.5);
        assertEquals(0.0, firstAlone[firstAlone.length - 1]);
    }

    @Test
    void resetGivesANewModelRunOnAReusedThreadAnEmptyInstance() {
        TrainDynamics before = TrainDynamics.getInstance();
        before.addTrain(new KinematicHost(TestTrains.osrdStandard(), () -> 0.0, ShapePolyLine.of(0, 0, 10, 0)));
        TrainDynamics.reset();
        TrainDynamics after = TrainDynamics.getInstance();
        assertNotSame(before, after);
        assertTrue(after.trains().isEmpty());
        TrainDynamics.reset();
    }
}
