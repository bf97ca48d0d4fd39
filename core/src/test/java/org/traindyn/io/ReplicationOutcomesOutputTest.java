package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Punctuality;
import org.traindyn.operations.Replication;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableSimulation;

/**
 * How {@code traindyn simulate}'s outputs tell the ways a replication ends: complete, stopped by a deadlock, stopped
 * by a train the physics did not let do what it was told (a stall, brakes weaker than the fall), stopped by a failure.
 * Each is a column of {@code replications.csv} and a count of its own in the summary.
 */
class ReplicationOutcomesOutputTest {

    static final Path DATA = Paths.get("examples/data");

    @Test
    void aReplicationStoppedByATrainThatCouldNotObeyIsCountedApartFromDeadlocksAndFailures() {
        Infrastructure infra = NetworkJson.read(DATA.resolve("case-study.network.json"));
        Timetable full = TimetableJson.read(DATA.resolve("case-study.timetable.json"), infra);
        Timetable tt = full.withTrains(full.trains().subList(0, 2), true);
        Replication ran = TimetableSimulation.of(tt).run(7, true, false);
        assertTrue(ran.complete(), ran.deadlock() + " " + ran.cannotObey() + " " + ran.failure());
        String stall = "train 'x' stalls at 10.0 m along its route at 20.000 s: its tractive effort cannot overcome"
                + " the resistance there (at 0.00 m/s full traction gives -0.100 m/s^2)";
        Replication obey = Replication.of(8, ran.trains(), null, stall, null, 20.0, 0.0);
        Replication dead = Replication.of(9, ran.trains(), "train 'a' waits for train 'b'", null, null, 30.0, 0.0);
        Replication failed = Replication.of(10, ran.trains(), null, null, "a failure", 40.0, 0.0);
        List<Replication> runs = List.of(ran, obey, dead, failed);

        String[] csv = OperationsOutput.replicationsCsv(runs).split("\n");
        assertTrue(csv[0].endsWith(",deadlock,failure,cannot_obey"), csv[0]);
        assertTrue(csv[1].endsWith(",,,"), "complete: " + csv[1]);
        assertTrue(csv[2].endsWith(",,,\"" + stall + "\"") || csv[2].endsWith(",,," + stall), csv[2]);
        assertTrue(csv[3].contains("train 'a' waits for train 'b'") && csv[3].endsWith(",,"), csv[3]);
        assertTrue(csv[4].endsWith("a failure,"), csv[4]);

        String summary = OperationsOutput.summary(tt, runs, Punctuality.of(tt, runs));
        assertTrue(summary.contains("3 replication(s) stopped before the end (1 by a deadlock, 1 by a train that could"
                + " not obey: a stall or brakes weaker than the fall, 1 by a failure)"), summary);
        assertTrue(summary.contains("seed 8 stopped at 0:00:20: " + stall), summary);
        assertEquals(4, csv.length - 1);
    }
}
