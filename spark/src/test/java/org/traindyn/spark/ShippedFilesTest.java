package org.traindyn.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.io.DataFormatException;

/** The files shipped to the executors: laid out again with their places relative to each other, named by a digest. */
class ShippedFilesTest {

    @Test
    void filesLaidOutOnAnExecutorFindEachOtherByTheirRelativeNames(@TempDir Path tmp) throws IOException {
        Path timetable = Files.createDirectories(tmp.resolve("driver/timetables")).resolve("day.json");
        Path train = Files.createDirectories(tmp.resolve("driver/trains")).resolve("local.json");
        Files.writeString(timetable, "{\"trainFile\": \"../trains/local.json\"}");
        Files.writeString(train, "{\"name\": \"local\"}");
        ShippedFiles files = ShippedFiles.builder().add(timetable).add(train).add(timetable).build();
        assertEquals(2, files.names().size());

        Path executor = Files.createDirectories(tmp.resolve("executor"));
        ShippedFiles.Placed placed = files.place(executor);
        Path copy = placed.local(ShippedFiles.key(timetable));
        assertTrue(copy.startsWith(executor), copy.toString());
        assertArrayEquals(Files.readAllBytes(train),
                Files.readAllBytes(copy.getParent().resolve("../trains/local.json").normalize()));
        placed.remove();
        assertFalse(Files.exists(executor));
    }

    @Test
    void theDigestChangesWithAByteAndAChangeOnTheDriverIsSeen(@TempDir Path tmp) throws IOException {
        Path f = Files.writeString(tmp.resolve("a.json"), "{\"a\": 1}");
        ShippedFiles one = ShippedFiles.builder().add(f).build();
        assertEquals(one.digest(), ShippedFiles.builder().add(f).build().digest());
        assertNull(one.changedOnDriver());
        Files.writeString(f, "{\"a\": 2}");
        assertNotEquals(one.digest(), ShippedFiles.builder().add(f).build().digest());
        assertEquals(ShippedFiles.key(f), one.changedOnDriver());
    }

    @Test
    void aFileOverTheLimitOfTheLibrarysReadersIsRefused(@TempDir Path tmp) throws IOException {
        Path big = tmp.resolve("big.json");
        try (RandomAccessFile f = new RandomAccessFile(big.toFile(), "rw")) {
            f.setLength(ShippedFiles.MAX_FILE_BYTES + 1); // sparse: no 16 MiB written
        }
        String m = assertThrows(DataFormatException.class, () -> ShippedFiles.builder().add(big)).getMessage();
        assertEquals(big + ": the file has more than 16777216 bytes (16 MiB), the most a data file may have", m);
        String dir = assertThrows(DataFormatException.class, () -> ShippedFiles.builder().add(tmp)).getMessage();
        assertEquals(tmp + ": cannot read the file: it is not a regular file", dir);
    }
}
