package org.traindyn.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.io.OperationsOutput;
import org.traindyn.operations.TimetableSimulation;

/** What the driver ships of a timetable, and the simulation an executor reads from it (here, without Spark). */
class TimetableScenarioTest {

    private static final Path OSRD_SYNTHETIC = Path.of("core", "src", "test", "resources", "org", "traindyn", "io", "osrd");

    @Test
    void anExecutorReadsTheSameTimetableFromTheShippedFilesAsTheDriver(@TempDir Path tmp) throws IOException {
        Path file = ShortDay.write(tmp);
        TimetableScenario.OnDriver d = TimetableScenario.read(tmp.resolve("network.json"), file, null);
        // The network, the timetable and its three train files, by their names on the driver.
        assertEquals(5, d.shipped().files().names().size());
        TimetableSimulation onExecutor = d.shipped().simulation();
        TimetableSimulation onDriver = TimetableSimulation.of(d.timetable());
        assertEquals(OperationsOutput.eventsCsv(List.of(onDriver.run(5, true, false))),
                OperationsOutput.eventsCsv(List.of(onExecutor.run(5, true, false))));
    }

    @Test
    void osrdRollingStockGoesAlongAndWhatTheReaderPassesOverIsLeftOut(@TempDir Path tmp) throws IOException {
        for (String f : new String[] {"synthetic_infra.json", "synthetic_schedules.json", "test_dual_mode.json"}) {
            Files.copy(OSRD_SYNTHETIC.resolve(f), tmp.resolve(f));
        }
        // Over the limit of a data file: the reader of a rolling-stock folder passes over it, and so does the shipping.
        try (RandomAccessFile big = new RandomAccessFile(tmp.resolve("big.json").toFile(), "rw")) {
            big.setLength(ShippedFiles.MAX_FILE_BYTES + 1);
        }
        Files.createDirectories(tmp.resolve("sub.json"));
        Files.writeString(tmp.resolve("notes.txt"), "not looked at");
        TimetableScenario.OnDriver d = TimetableScenario.read(tmp.resolve("synthetic_infra.json"),
                tmp.resolve("synthetic_schedules.json"), null);
        Set<String> names = new TreeSet<>();
        for (String n : d.shipped().files().names()) {
            names.add(Path.of(n).getFileName().toString());
        }
        assertEquals(Set.of("synthetic_infra.json", "synthetic_schedules.json", "test_dual_mode.json"), names);
        assertEquals(d.timetable().trains().size(),
                d.shipped().simulation().run(1, false, false).trains().size());
    }
}
