package org.traindyn.examples.passingloop;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import javax.xml.parsers.DocumentBuilderFactory;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

/** The files of the default run: well-formed SVG with the signals and their aspects, and reproducible output. */
class LoopOutputsTest {

    @TempDir
    static Path dir;
    private static PassingLoopResult run;
    private static String console;

    @BeforeAll
    static void runTheDefaultScenario() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        run = PassingLoop.execute(LoopScenario.DEFAULTS, dir.resolve("a"), new PrintStream(out, true, StandardCharsets.UTF_8));
        console = out.toString(StandardCharsets.UTF_8);
    }

    static Document parse(Path svg) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        return f.newDocumentBuilder().parse(svg.toFile());
    }

    static List<Element> elements(Document d, String tag, String cls) {
        NodeList list = d.getElementsByTagNameNS("*", tag);
        List<Element> out = new ArrayList<>();
        for (int i = 0; i < list.getLength(); i++) {
            Element e = (Element) list.item(i);
            if (cls.equals(e.getAttribute("class"))) {
                out.add(e);
            }
        }
        return out;
    }

    private static List<String> files(Path d) throws Exception {
        try (Stream<Path> s = Files.list(d)) {
            return s.map(p -> p.getFileName().toString()).sorted().collect(Collectors.toList());
        }
    }

    @Test
    void oneSnapshotPerCrossingTheGraphAndTheCsvAreWritten() throws Exception {
        List<String> names = files(dir.resolve("a"));
        assertEquals(5, names.size(), names.toString());
        assertEquals(3, names.stream().filter(n -> n.startsWith("snapshot-")).count(), "one per crossing: " + names);
        assertTrue(names.contains("time-distance.svg") && names.contains("trajectories.csv"), names.toString());
        for (String n : names) {
            assertTrue(console.contains("  " + n + "\n") || console.contains("  " + n + "\r\n"), n + " listed");
        }
    }

    /**
     * At each crossing snapshot every one of the ten signals is drawn once, with its aspect; the waiting
     * train stands (grey, waiting) at its exit signal, which shows red, while the exit signal the passing
     * train heads for is green: the interlocking has set the single line beyond it for that train.
     */
    @Test
    void theCrossingSnapshotsShowEverySignalWithBothAspects() throws Exception {
        assertEquals(3, run.snapshots().size());
        for (int k = 0; k < 3; k++) {
            LoopSnapshot s = run.snapshots().get(k);
            Crossing c = run.crossings().get(k);
            Document d = parse(dir.resolve("a").resolve(String.format("snapshot-%05.0f.svg", s.timeS())));
            Map<String, String> aspect = new HashMap<>();
            for (Element e : elements(d, "g", "signal")) {
                assertEquals(null, aspect.put(e.getAttribute("data-signal"), e.getAttribute("data-aspect")), "once each");
            }
            assertEquals(new TreeSet<>(List.of("WD", "LE", "ME", "SE", "EH", "ED", "LW", "MW", "SW", "WH")),
                    new TreeSet<>(aspect.keySet()));
            assertTrue(aspect.containsValue("red") && aspect.containsValue("green"), aspect.toString());
            String waiterSignal = c.signal();
            String passerSignal = waiterSignal.equals("ME") ? "SW" : "ME";
            assertEquals("red", aspect.get(waiterSignal), k + ": " + aspect);
            assertEquals("green", aspect.get(passerSignal), k + ": " + aspect);
            boolean waiterDrawnWaiting = false;
            for (Element e : elements(d, "polyline", "train")) {
                if (e.getAttribute("data-train").equals(c.waiter())) {
                    waiterDrawnWaiting = e.getAttribute("data-waiting").equals("true")
                            && e.getAttribute("data-mode").equals("STOPPED");
                }
            }
            assertTrue(waiterDrawnWaiting, c.waiter() + " drawn standing and waiting");
            assertTrue(s.caption().contains(c.waiter() + " waits at signal " + waiterSignal), s.caption());
            assertFalse(elements(d, "polyline", "reservation").isEmpty(), "reservations drawn");
        }
    }

    /** One line per train in the graph, the loop's band, and the samples of each train in the CSV. */
    @Test
    void theTimeDistanceGraphAndTheCsvHoldEveryTrain() throws Exception {
        Document d = parse(dir.resolve("a").resolve("time-distance.svg"));
        // SvgPlot draws a polyline per series (six trains, the loop's band) and a legend line per series.
        assertEquals(7, d.getElementsByTagNameNS("*", "polyline").getLength());
        String text = Files.readString(dir.resolve("a").resolve("time-distance.svg"));
        for (LoopTrainRecord t : run.trains()) {
            assertTrue(text.contains(">" + t.name() + " " + t.type()), t.name());
        }
        List<String> csv = Files.readAllLines(dir.resolve("a").resolve("trajectories.csv"));
        assertEquals(LoopOutputs.CSV_HEADER, csv.get(0));
        assertEquals(run.trains().stream().mapToInt(LoopTrainRecord::samples).sum(), csv.size() - 1);
        assertTrue(csv.stream().anyMatch(l -> l.startsWith("E1,east,regional,") && l.endsWith(",loop main,1")),
                "E1 seen standing waiting on the main track");
    }

    /** The same seed gives the same bytes (console and every file); another seed gives other departures. */
    @Test
    void theSameSeedGivesTheSameOutputByteForByte() throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        PassingLoop.execute(LoopScenario.DEFAULTS, dir.resolve("b"), new PrintStream(out, true, StandardCharsets.UTF_8));
        String again = out.toString(StandardCharsets.UTF_8);
        // Only the line naming the output directory may differ.
        assertEquals(console.replace(dir.resolve("a").toString(), "DIR"), again.replace(dir.resolve("b").toString(), "DIR"));
        assertEquals(files(dir.resolve("a")), files(dir.resolve("b")));
        for (String n : files(dir.resolve("a"))) {
            assertArrayEquals(Files.readAllBytes(dir.resolve("a").resolve(n)), Files.readAllBytes(dir.resolve("b").resolve(n)), n);
        }
        PassingLoop.execute(LoopScenario.DEFAULTS.withSeed(2), dir.resolve("c"), new PrintStream(new ByteArrayOutputStream(),
                true, StandardCharsets.UTF_8));
        assertFalse(Files.readString(dir.resolve("a").resolve("trajectories.csv"))
                .equals(Files.readString(dir.resolve("c").resolve("trajectories.csv"))), "the seed is used");
    }
}
