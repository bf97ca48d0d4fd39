package org.traindyn.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.io.DataFormatException;

/** Reading a batch file of (train, path) pairs on the driver: its format, and bad lines named by file and line. */
class RuntimeBatchTest {

    private static final Path RAILTOOLKIT = Path.of("..", "shared", "reference", "railtoolkit");

    private static Path folder(Path tmp) throws IOException {
        Files.createDirectories(tmp.resolve("trains"));
        Files.createDirectories(tmp.resolve("paths"));
        Files.copy(RAILTOOLKIT.resolve("trains/local.yaml"), tmp.resolve("trains/local.yaml"));
        Files.copy(RAILTOOLKIT.resolve("paths/const.yaml"), tmp.resolve("paths/const.yaml"));
        Files.copy(RAILTOOLKIT.resolve("paths/slope.yaml"), tmp.resolve("paths/a, b.yaml"));
        return tmp;
    }

    private static Path batch(Path dir, String text) throws IOException {
        return Files.writeString(dir.resolve("pairs.csv"), text);
    }

    @Test
    void pairsNameFilesBesideTheBatchFileOrTrainsOfTheCatalogue(@TempDir Path tmp) throws IOException {
        Path dir = folder(tmp);
        Path file = batch(dir, "# two trains, two paths\n\ntrain,path\ntrains/local.yaml,paths/const.yaml\n"
                + "  ICE1 , \"paths/a, b.yaml\"\r\n# the end\n");
        RuntimeBatch b = RuntimeBatch.read(file);
        List<RuntimeBatch.Pair> pairs = b.pairs();
        assertEquals(2, pairs.size());
        assertEquals(4, pairs.get(0).line);
        assertEquals(ShippedFiles.key(dir.resolve("trains/local.yaml")), pairs.get(0).trainFile);
        assertEquals("ICE1", pairs.get(1).train);
        assertNull(pairs.get(1).trainFile, "a name of the catalogue");
        assertEquals(ShippedFiles.key(dir.resolve("paths/a, b.yaml")), pairs.get(1).pathFile);
        // Each file once: the train file and the two paths.
        assertEquals(3, b.files().names().size());
    }

    @Test
    void fieldsAreSplitAtCommasOutsideQuotes() {
        Path f = Path.of("pairs.csv");
        assertEquals(List.of("a, b", "c"), RuntimeBatch.fields(f, "line 1", "\"a, b\",c"));
        assertEquals(List.of("a", "b\"c"), RuntimeBatch.fields(f, "line 1", "a , \"b\"\"c\" "));
        assertEquals(List.of("a", ""), RuntimeBatch.fields(f, "line 1", "a,"));
    }

    private static String refusal(Path dir, String text) throws IOException {
        Path file = batch(dir, text);
        return assertThrows(DataFormatException.class, () -> RuntimeBatch.read(file)).getMessage();
    }

    @Test
    void aBadLineIsRefusedWithTheFileTheLineAndTheReason(@TempDir Path tmp) throws IOException {
        Path dir = folder(tmp);
        String where = dir.resolve("pairs.csv") + ": ";
        assertEquals(where + "line 1: the header must be 'train,path', was 'path,train'",
                refusal(dir, "path,train\n"));
        assertEquals(where + "line 3: a pair has two fields, train and path; this line has 3",
                refusal(dir, "train,path\ntrains/local.yaml,paths/const.yaml\nICE1,paths/const.yaml,x\n"));
        assertEquals(where + "line 2: the path is empty", refusal(dir, "train,path\nICE1,\n"));
        assertEquals(where + "line 2: a quoted field is not closed", refusal(dir, "train,path\n\"ICE1,paths/const.yaml\n"));
        assertEquals(where + "no pair after the header: the file lists nothing", refusal(dir, "# nothing\ntrain,path\n"));
        String unknown = refusal(dir, "train,path\nICE9,paths/const.yaml\n");
        assertTrue(unknown.startsWith(where + "line 2: 'ICE9' is no file beside the batch file and no train of the"
                + " catalogue; the catalogue has ICE1, ICE3"), unknown);
        // A file of the wrong kind, named by the batch line and by the reader's own message.
        String wrongKind = refusal(dir, "train,path\npaths/const.yaml,paths/const.yaml\n");
        assertTrue(wrongKind.startsWith(where + "line 2: cannot use the train file: " + dir.resolve("paths/const.yaml")),
                wrongKind);
        String missing = refusal(dir, "train,path\ntrains/local.yaml,paths/none.yaml\n");
        assertTrue(missing.contains("line 2: cannot use the path file: ") && missing.contains("does not exist"), missing);
    }
}
