package org.traindyn.examples;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

/** {@code ./traindyn}'s entry point: the example here, every other command in the library's command line. */
class MainTest {

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        return Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private String out() {
        return out.toString(StandardCharsets.UTF_8);
    }

    private String err() {
        return err.toString(StandardCharsets.UTF_8);
    }

    @Test
    void helpListsTheExampleAndTheLibraryCommands() {
        assertEquals(0, run("--help"));
        String text = out();
        assertTrue(text.startsWith("usage: traindyn "), text);
        for (String c : new String[] {"example ", "traindyn example --help", "runtime ", "traindyn runtime --help",
            "help "}) {
            assertTrue(text.contains(c), c + " missing from\n" + text);
        }
    }

    @Test
    void runtimeIsTheLibrarysCommand() throws Exception {
        assertEquals(0, run("runtime", "--train", "examples/data/train.json", "--path", "examples/data/route.json",
                "--json"), err());
        JsonNode json = new ObjectMapper().readTree(out());
        assertEquals("Example freight train", json.get("train").asText());
        assertEquals(10_000.0, json.get("distance_m").asDouble());
    }

    @Test
    void anUnknownCommandIsRefusedByTheLibraryInOneLine() {
        assertEquals(2, run("frobnicate"));
        assertEquals(1, err().lines().count(), err());
        assertTrue(err().startsWith("traindyn: unknown command 'frobnicate'"), err());
    }

    @Test
    void theExamplesOptionsGoThroughTheLibrarysParser() {
        assertEquals(2, run("example", "--seed", "1", "--frobnicate", "x"));
        assertTrue(err().contains("unknown option --frobnicate"), err());
        assertEquals(2, run("example", "--seed", "1", "--seed", "2"));
        assertTrue(err().contains("--seed is given twice"), err());
    }
}
