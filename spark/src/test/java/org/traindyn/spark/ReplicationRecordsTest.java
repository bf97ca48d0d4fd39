package org.traindyn.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.io.DataFiles;
import org.traindyn.io.OperationsOutput;
import org.traindyn.operations.Punctuality;
import org.traindyn.operations.Replication;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableSimulation;

/**
 * A replication turned into a record and back, without Spark: every output of the library reads the same from the
 * rebuilt replications as from those that ran.
 */
class ReplicationRecordsTest {

    @Test
    void aReplicationRebuiltFromItsRecordGivesTheSameOutputs(@TempDir Path tmp) throws IOException {
        Path file = ShortDay.write(tmp);
        Timetable t = DataFiles.readTimetable(file, DataFiles.readInfrastructure(tmp.resolve("network.json")), null);
        List<Replication> ran = TimetableSimulation.of(t).replicate(3, 2, 2, true, n -> { });
        List<Replication> back = new ArrayList<>();
        for (int i = 0; i < ran.size(); i++) {
            ReplicationRecord rec = ReplicationRecords.of(i, ran.get(i));
            assertEquals(i, rec.getIndex());
            back.add(ReplicationRecords.replication(rec, t));
        }
        // The first replication has trajectories, both have delays caught from other trains or not: all of it counts.
        assertTrue(ran.get(0).trains().get(0).sampleCount() > 100);
        Punctuality p = Punctuality.of(t, ran);
        Punctuality q = Punctuality.of(t, back);
        assertEquals(OperationsOutput.eventsCsv(ran), OperationsOutput.eventsCsv(back));
        assertEquals(OperationsOutput.trajectoriesCsv(ran.get(0)), OperationsOutput.trajectoriesCsv(back.get(0)));
        assertEquals(OperationsOutput.replicationsCsv(ran), OperationsOutput.replicationsCsv(back));
        assertEquals(OperationsOutput.punctualityCsv(p.byStation(), "station"),
                OperationsOutput.punctualityCsv(q.byStation(), "station"));
        assertEquals(OperationsOutput.punctualityCsv(p.byTrain(), "train"),
                OperationsOutput.punctualityCsv(q.byTrain(), "train"));
        assertEquals(OperationsOutput.propagationCsv(p), OperationsOutput.propagationCsv(q));
        assertEquals(OperationsOutput.timeDistanceSvg(t, ran.get(0)), OperationsOutput.timeDistanceSvg(t, back.get(0)));
        assertEquals(OperationsOutput.delayDistributionSvg(p), OperationsOutput.delayDistributionSvg(q));
        assertEquals(OperationsOutput.summary(t, ran, p), OperationsOutput.summary(t, back, q));
    }

    @Test
    void aRecordOfAnotherTimetableIsRefused(@TempDir Path tmp) throws IOException {
        Path file = ShortDay.write(tmp);
        Timetable t = DataFiles.readTimetable(file, DataFiles.readInfrastructure(tmp.resolve("network.json")), null);
        ReplicationRecord rec = ReplicationRecords.of(0, TimetableSimulation.of(t).run(1, true, false));
        rec.getTrains().remove(0);
        String m = assertThrows(IllegalStateException.class, () -> ReplicationRecords.replication(rec, t)).getMessage();
        assertEquals("the replication with seed 1 has 7 trains, the timetable 8", m);
    }
}
