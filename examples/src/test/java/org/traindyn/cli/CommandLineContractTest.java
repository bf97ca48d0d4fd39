package org.traindyn.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The help texts, the hints of usage errors and the all-or-nothing {@code --out} of the command line. */
class CommandLineContractTest {

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        out.reset();
        err.reset();
        return org.traindyn.examples.Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private String stdout() {
        return out.toString(StandardCharsets.UTF_8);
    }

    private String stderr() {
        return err.toString(StandardCharsets.UTF_8);
    }

    private static Path good(String name) throws Exception {
        return Paths.get(CommandLineContractTest.class.getResource("/bad-input/good/" + name).toURI());
    }

    @Test
    void topLevelHelpListsEveryCommandAndHowToGetItsOptions() {
        for (String help : new String[] {"--help", "-h", "help"}) {
            assertEquals(0, run(help));
            for (String s : new String[] {"example", "runtime", "traindyn example --help", "traindyn runtime --help"}) {
                assertTrue(stdout().contains(s), help + " shows " + s + ":\n" + stdout());
            }
        }
    }

    @Test
    void everyCommandHasItsHelpAnywhereOnTheLine() {
        assertEquals(0, run("runtime", "--help"));
        for (String o : new String[] {"--train", "--path", "--json", "--out", "--mass-model", "--step", "--integrator"}) {
            assertTrue(stdout().contains(o), o + " in\n" + stdout());
        }
        assertTrue(stdout().contains("between 0.01 s and 60 s"), "the range of --step:\n" + stdout());
        assertEquals(0, run("runtime", "--bogus", "--help"), "--help wins over a bad option");
        assertEquals(0, run("help", "runtime"));
        assertTrue(stdout().contains("--integrator"), stdout());
        assertEquals(0, run("example", "--help"));
        assertTrue(stdout().contains("--scenario"), stdout());
        assertEquals(0, run("help", "example"));
        assertTrue(stdout().contains("--duration"), stdout());
    }

    @Test
    void anUnknownLastOptionIsCalledUnknownAndTheHintNamesTheCommandsHelp() {
        assertEquals(2, run("runtime", "--train", "t.json", "--path", "p.json", "--bogus"));
        assertEquals("traindyn: unknown option --bogus (traindyn runtime --help lists its options)\n", stderr());
        assertEquals(2, run("runtime", "--train"));
        assertEquals("traindyn: --train needs a value (traindyn runtime --help lists its options)\n", stderr());
        assertEquals(2, run("frobnicate"));
        assertEquals("traindyn: unknown command 'frobnicate' (traindyn --help lists the commands)\n", stderr());
        assertEquals(2, run("example", "--bogus"));
        assertTrue(stderr().contains("unknown option --bogus (traindyn example --help lists the options)"), stderr());
    }

    @Test
    void whenTheSecondOutputCannotBeWrittenTheFirstIsLeftAsItWas(@TempDir Path dir) throws Exception {
        Files.writeString(dir.resolve("trajectory.csv"), "the previous run\n");
        Files.createDirectories(dir.resolve("speed-distance.svg").resolve("in the way"));
        assertEquals(2, run("runtime", "--train", good("train.json").toString(), "--path", good("route.json").toString(),
                "--out", dir.toString()));
        assertTrue(stderr().startsWith("traindyn: cannot write output: ") && stderr().contains("is a directory"), stderr());
        assertEquals(1, stderr().lines().count(), stderr());
        assertEquals("", stdout());
        assertEquals("the previous run\n", Files.readString(dir.resolve("trajectory.csv")));
        try (var files = Files.list(dir)) {
            assertEquals(2, files.count(), "no temporary file left");
        }
    }

    @Test
    void bothOutputsAreWrittenWhenAllGoesWell(@TempDir Path dir) throws Exception {
        Path outDir = dir.resolve("new/run");
        assertEquals(0, run("runtime", "--train", good("train.json").toString(), "--path", good("route.json").toString(),
                "--out", outDir.toString()), stderr());
        assertTrue(Files.size(outDir.resolve("trajectory.csv")) > 0);
        assertTrue(Files.readString(outDir.resolve("speed-distance.svg")).contains("<svg"));
    }

    @Test
    void aValueThatLooksLikeAnOptionIsNoValue() throws IOException {
        assertEquals(2, run("runtime", "--out", "--json"));
        assertEquals("traindyn: --out needs a value (traindyn runtime --help lists its options)\n", stderr());
    }
}
