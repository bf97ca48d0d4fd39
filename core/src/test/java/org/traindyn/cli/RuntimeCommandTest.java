package org.traindyn.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.stream.Stream;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;

class RuntimeCommandTest {

    @TempDir
    Path tmp;

    private final ByteArrayOutputStream out = new ByteArrayOutputStream();
    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private static Path reference(String sub) {
        Path p = Paths.get("").toAbsolutePath().getParent().resolve("shared/reference").resolve(sub);
        assumeTrue(Files.exists(p), "reference data absent: " + p);
        return p;
    }

    private int run(String... args) {
        return Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
    }

    private String stdout() {
        return out.toString(StandardCharsets.UTF_8);
    }

    private String stderr() {
        return err.toString(StandardCharsets.UTF_8);
    }

    @Test
    void jsonOutputHasTheContractFields() throws IOException {
        int rc = run("runtime", "--train", reference("railtoolkit/trains/local.yaml").toString(), "--path",
                reference("railtoolkit/paths/const.yaml").toString(), "--json");
        assertEquals(0, rc, stderr());
        JsonNode json = new ObjectMapper().readTree(stdout());
        assertEquals(393.874, json.get("runningTime_s").asDouble(), 0.2);
        assertEquals(10_000.0, json.get("distance_m").asDouble());
        assertTrue(json.get("energy_kWh").asDouble() > 0);
        assertEquals(120 / 3.6, json.get("maxSpeed_mps").asDouble(), 1e-3);
        JsonNode points = json.get("points");
        assertEquals(8, points.size());
        for (JsonNode p : points) {
            for (String f : new String[] {"name", "position_m", "time_s", "speed_mps"}) {
                assertTrue(p.has(f), f + " missing in " + p);
            }
        }
        assertEquals("point_1", points.get(0).get("name").asText());
    }

    @Test
    void readableSummaryAndOutputFiles() throws Exception {
        Path dir = tmp.resolve("run");
        int rc = run("runtime", "--train", reference("railtoolkit/trains/freight.yaml").toString(), "--path",
                reference("railtoolkit/paths/slope.yaml").toString(), "--out", dir.toString());
        assertEquals(0, rc, stderr());
        assertTrue(stdout().contains("running time"), stdout());
        Path csv = dir.resolve("trajectory.csv");
        Path svg = dir.resolve("speed-distance.svg");
        String header = Files.readAllLines(csv).get(0);
        assertEquals("t_s,s_m,v_mps,a_mps2,mode,traction_N,vehicle_resistance_N,track_resistance_N,braking_N", header);
        assertTrue(Files.readAllLines(csv).size() > 100);
        Document doc = DocumentBuilderFactory.newInstance().newDocumentBuilder().parse(svg.toFile());
        assertEquals("svg", doc.getDocumentElement().getTagName());
        assertEquals(2, doc.getElementsByTagName("polyline").getLength(), "speed and speed limit lines");
    }

    private void assertRefused(String expectedInMessage, String... args) throws IOException {
        Path dir = tmp.resolve("refused");
        String[] all = new String[args.length + 2];
        System.arraycopy(args, 0, all, 0, args.length);
        all[args.length] = "--out";
        all[args.length + 1] = dir.toString();
        out.reset();
        err.reset();
        int rc = run(all);
        assertEquals(2, rc);
        String message = stderr().trim();
        assertEquals(1, message.lines().count(), "one line: " + message);
        assertTrue(message.contains(expectedInMessage), message);
        assertFalse(message.contains("Exception") || message.contains("\tat "), message);
        assertEquals("", stdout());
        if (Files.exists(dir)) {
            try (Stream<Path> s = Files.list(dir)) {
                assertEquals(0, s.count(), "no partial output");
            }
        }
    }

    @Test
    void badInputGivesOneLineAndExitCodeTwo() throws IOException {
        String train = reference("railtoolkit/trains/local.yaml").toString();
        String path = reference("railtoolkit/paths/const.yaml").toString();
        assertRefused("not a train", "runtime", "--train", path, "--path", path);
        assertRefused("not a", "runtime", "--train", train, "--path", train);
        Path missing = tmp.resolve("missing.yaml");
        assertRefused("missing.yaml", "runtime", "--train", train, "--path", missing.toString());
        Path zero = tmp.resolve("zero.yaml");
        Files.writeString(zero, Files.readString(Paths.get(path)).replace("160,            0.00 ]\n      - [      10000.0",
                "0,            0.00 ]\n      - [      10000.0"));
        assertRefused("zero.yaml", "runtime", "--train", train, "--path", zero.toString());
        Path shortPath = tmp.resolve("short.yaml");
        Files.writeString(shortPath, Files.readString(Paths.get(path)).replace("10000.0", "30.0")
                .replaceAll("(?m)^\\s+- \\[\\s+\\d+\\.\\d+,\\s+point_\\d.*\\n", ""));
        assertRefused("shorter than the train", "runtime", "--train", train, "--path", shortPath.toString());
        Path noMass = tmp.resolve("nomass.yaml");
        Files.writeString(noMass, Files.readString(Paths.get(train)).replace("    mass: 68.0", "    weight: 68.0"));
        assertRefused("nomass.yaml: vehicles[0].mass", "runtime", "--train", noMass.toString(), "--path", path);
        Path wrongType = tmp.resolve("wrongtype.yaml");
        Files.writeString(wrongType, Files.readString(Paths.get(train)).replace("    mass: 68.0", "    mass: heavy"));
        assertRefused("wrongtype.yaml: vehicles[0].mass", "runtime", "--train", wrongType.toString(), "--path", path);
        Path unsorted = tmp.resolve("unsorted.yaml");
        Files.writeString(unsorted, Files.readString(Paths.get(path)).replace("10000.0", "-5.0"));
        assertRefused("unsorted.yaml: paths[0].characteristic_sections[1]", "runtime", "--train", train, "--path",
                unsorted.toString());
        assertRefused("--path is required", "runtime", "--train", train);
        assertRefused("unknown option --fast", "runtime", "--train", train, "--path", path, "--fast", "yes");
        assertRefused("--step", "runtime", "--train", train, "--path", path, "--step", "-1");
    }
}
