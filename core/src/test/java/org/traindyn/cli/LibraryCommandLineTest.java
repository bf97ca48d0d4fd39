package org.traindyn.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The library's command line holds no example: asked for one, it says so; its help lists what it has. */
class LibraryCommandLineTest {

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        return Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    @Test
    void theExampleCommandSaysInOneLineThatTheExampleIsNotInTheLibrary(@TempDir Path dir) {
        String before = System.getProperty("traindyn.out");
        System.setProperty("traindyn.out", dir.toString());
        try {
            assertEquals(Main.EXIT_BAD_INPUT, run("example", "--out", dir.toString()));
            assertEquals(Main.EXIT_BAD_INPUT, run());
        } finally {
            if (before == null) {
                System.clearProperty("traindyn.out");
            } else {
                System.setProperty("traindyn.out", before);
            }
        }
        String e = err.toString(StandardCharsets.UTF_8);
        assertEquals(2, e.lines().count(), e);
        assertTrue(e.lines().allMatch(l -> l.equals("traindyn: " + Main.NO_EXAMPLE)), e);
        assertEquals("", out.toString(StandardCharsets.UTF_8));
        assertTrue(Files.notExists(dir.resolve("comparison.svg")), "the library ran an example");
    }

    @Test
    void helpListsTheLibraryCommandsAndWhereTheExampleIs() {
        assertEquals(0, run("--help"));
        String text = out.toString(StandardCharsets.UTF_8);
        assertTrue(text.contains("runtime ") && text.contains("traindyn runtime --help"), text);
        assertFalse(text.contains("traindyn example --help"), text);
        assertTrue(text.contains("./traindyn"), text);
    }
}
