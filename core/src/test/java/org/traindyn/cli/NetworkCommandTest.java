package org.traindyn.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static org.traindyn.testing.Tolerances.PRINTED_TO_MS_S;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.io.TrainCatalogue;
import org.traindyn.runtime.Route;
import org.traindyn.runtime.RunningTimeCalculator;
import org.traindyn.units.Speed;
import org.w3c.dom.Document;

/**
 * {@code traindyn network}, {@code traindyn trains} and {@code traindyn runtime --network}: what a network
 * file holds and its picture, the catalogue's list, and a catalogue train run through the Finnish line.
 */
class NetworkCommandTest {

    private static final String FINLAND = "railml/finland-track-007-km28-47-2.2.xml";
    private static final String KM28 = "x.x.xxx.LIVI.INFRA.41.1000283158071";
    private static final String KM47 = "x.x.xxx.LIVI.INFRA.41.1000473158071";

    @TempDir
    Path tmp;

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(String... args) {
        return Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private static Path small() {
        try {
            return Paths.get(NetworkCommandTest.class.getResource("/org/traindyn/io/railml/small-3.2.xml").toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    private static Path reference(String sub) {
        Path p = Paths.get("").toAbsolutePath().getParent().resolve("shared/reference").resolve(sub);
        assumeTrue(Files.exists(p), "reference data absent: " + p);
        return p;
    }

    @Test
    void networkSaysWhatTheFileHoldsAndDrawsIt() throws Exception {
        Path dir = tmp.resolve("pictures");
        assertEquals(0, run("network", small().toString(), "--out", dir.toString()), err.toString());
        String text = out.toString(StandardCharsets.UTF_8);
        assertTrue(text.contains("tracks: 4, 2200.0 m in all\n"), text);
        assertTrue(text.contains("switches: 2 {joint=1, turnout=1}\n"), text);
        assertTrue(text.contains("signals: 3\n"), text);
        assertTrue(text.contains("speed sections: 6 by profile {basic=4, spp_temp (restriction)=1, spp_tilt"
                + " (alternative)=1}\n"), text);
        assertTrue(text.contains("stations: 1\n  op1 (Testby): 1 platform\n"), text);
        Document svg = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(dir.resolve("network.svg").toFile());
        assertEquals(4, svg.getElementsByTagName("polyline").getLength(), "one line a track");
        assertEquals(2 + 3, svg.getElementsByTagName("circle").getLength(), "two switches and three signals");
        assertTrue(svg.getDocumentElement().getTextContent().contains("Testby"), "the station is labelled");
    }

    @Test
    void aRefusedFileWritesNothing() {
        Path dir = tmp.resolve("never");
        assertEquals(2, run("network", reference(FINLAND).toString(), "--out", dir.toString()));
        assertFalse(Files.exists(dir));
        String e = err.toString(StandardCharsets.UTF_8);
        assertTrue(e.contains("trackRef") && e.endsWith("\n") && e.indexOf('\n') == e.length() - 1, e);
        assertEquals("", out.toString(StandardCharsets.UTF_8));
    }

    @Test
    void trainsListsTheCatalogue() {
        assertEquals(0, run("trains"));
        String[] lines = out.toString(StandardCharsets.UTF_8).split("\n");
        assertEquals(1 + TrainCatalogue.entries().size(), lines.length);
        assertTrue(lines[1].matches("ICE1 +876\\.0 +358\\.0 +250\\.0  SUMO 1\\.15 .*\\(EPL-2\\.0\\)"), lines[1]);
    }

    /**
     * SUMO's ICE1 from km 28 to km 47 of the Finnish line: the route the network gives, against the same route
     * written by hand from the file's speed changes (up: none until 33+283, 210 km/h to 34+663, then 220 km/h to
     * the end, level: the file has no gradients; tracks 007-32 and 007-43 are 1003 and 1002 m long).
     */
    @Test
    void aCatalogueTrainRunsThroughTheFinnishLine() throws Exception {
        Path file = reference(FINLAND);
        assertEquals(0, run("runtime", "--train", "ICE1", "--network", file.toString(), "--recover", "--from", KM28,
                "--to", KM47, "--json"), err.toString());
        JsonNode json = new ObjectMapper().readTree(out.toString(StandardCharsets.UTF_8));
        assertEquals(19_005.0, json.get("distance_m").asDouble());
        assertEquals(5_283.0, json.get("noSpeedLimit_m").asDouble());
        Route byHand = Route.builder("by hand").section(0, 5_283, Speed.ofKmh(600), 0)
                .section(5_283, 6_663, Speed.ofKmh(210), 0).section(6_663, 19_005, Speed.ofKmh(220), 0).build();
        double expected = RunningTimeCalculator.withDefaults().calculate(TrainCatalogue.find("ICE1").orElseThrow(), byHand)
                .runningTimeS();
        assertEquals(expected, json.get("runningTime_s").asDouble(), PRINTED_TO_MS_S);
        System.out.printf("ICE1 over the Finnish line km 28-47: %.3f s (by hand %.3f s)%n",
                json.get("runningTime_s").asDouble(), expected);
        // a train category of the file: "vet" (locomotive trains) 160/180 km/h from 33+283
        out.reset();
        assertEquals(0, run("runtime", "--train", "REDosto7", "--network", file.toString(), "--recover", "--from", KM28,
                "--to", KM47, "--speed-profile", "vet", "--json"), err.toString());
        double vet = new ObjectMapper().readTree(out.toString(StandardCharsets.UTF_8)).get("runningTime_s").asDouble();
        Route vetByHand = Route.builder("vet").section(0, 5_283, Speed.ofKmh(600), 0)
                .section(5_283, 6_663, Speed.ofKmh(160), 0).section(6_663, 19_005, Speed.ofKmh(180), 0).build();
        assertEquals(RunningTimeCalculator.withDefaults().calculate(TrainCatalogue.find("REDosto7").orElseThrow(),
                vetByHand).runningTimeS(), vet, PRINTED_TO_MS_S);
    }

    @Test
    void anUnknownSpeedProfileSaysWhichExist() {
        assertEquals(2, run("runtime", "--train", "ICE1", "--network", small().toString(), "--from", "ne_a", "--to", "ne_d",
                "--speed-profile", "fast"));
        String e = err.toString(StandardCharsets.UTF_8);
        assertTrue(e.contains("--speed-profile: no speed profile 'fast' in Small test line; it has [spp_tilt]"), e);
    }
}
