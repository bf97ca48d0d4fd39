package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.Signal;
import org.traindyn.network.TrackUse;
import org.traindyn.operations.Infrastructure;
import org.traindyn.operations.Replication;
import org.traindyn.operations.TimetableSimulation;
import org.traindyn.operations.TrainLog;
import org.traindyn.testing.TestPassingLoopLine;

/**
 * {@code examples/data/passing-loop.network.json} describes the line that {@link TestPassingLoopLine}
 * builds in Java: reading it builds the same tracks, switches and signals. A track's {@code use} is read onto the
 * network, and dispatching gives a train running through the loop the track meant for it.
 */
class PassingLoopNetworkFileTest {

    static final Path DATA = Paths.get("examples/data");

    @TempDir
    Path tmp;

    @Test
    void theFileBuildsTheSameNetworkAsTheTestsLineInJava() {
        RailwayNetwork inJava = new TestPassingLoopLine().net;
        Infrastructure file = NetworkJson.read(Paths.get("examples/data/passing-loop.network.json"));
        assertSameNetwork(inJava, file.network(), 0.01);
        assertEquals(List.of("West", "Loop", "East"), file.stations().stream().map(s -> s.id())
                .collect(java.util.stream.Collectors.toList()));
    }

    @Test
    void aTrainRunningThroughTakesTheTrackMeantForItAndAStoppingTrainStopsAtItsPlatform() throws IOException {
        // The siding is meant for trains running through, the main track for stopping ones: the other way round from
        // the shorter way, which trains running through the loop take without a use given.
        ObjectMapper m = new ObjectMapper();
        ObjectNode net = (ObjectNode) m.readTree(DATA.resolve("passing-loop.network.json").toFile());
        for (JsonNode t : net.get("tracks")) {
            String id = t.get("id").asText();
            if (id.equals("loop siding") || id.equals("loop main")) {
                ((ObjectNode) t).put("use", id.equals("loop siding") ? "through" : "stopping");
            }
        }
        Path file = tmp.resolve("uses.network.json");
        Files.writeString(file, m.writeValueAsString(net));
        Infrastructure uses = NetworkJson.read(file);
        RailwayNetwork n = uses.network();
        assertEquals(Optional.of(TrackUse.THROUGH), n.preferredUse(n.track("loop siding")));
        assertEquals(Optional.of(TrackUse.STOPPING), n.preferredUse(n.track("loop main")));
        assertEquals(Optional.empty(), n.preferredUse(n.track("line 1")));

        // Through runs West to East at 6:00, a train stopping at the loop's main platform at 7:00: both tracks free.
        ObjectNode tt = m.createObjectNode().put("format", "traindyn-timetable/1").put("name", "uses");
        tt.putArray("trainTypes").addObject().put("id", "regional").put("trainFile",
                DATA.resolve("trains/local.json").toAbsolutePath().toString());
        ArrayNode trains = tt.putArray("trains");
        ObjectNode through = trains.addObject().put("id", "Through").put("type", "regional");
        through.putObject("entry").put("station", "West").put("platform", "1").put("direction", "forward")
                .put("time", "6:00:00");
        through.putArray("path").addObject().put("station", "East").put("platform", "1").put("arrival", "6:20:00");
        ObjectNode stopping = trains.addObject().put("id", "Stopping").put("type", "regional");
        stopping.putObject("entry").put("station", "West").put("platform", "1").put("direction", "forward")
                .put("time", "7:00:00");
        ArrayNode path = stopping.putArray("path");
        path.addObject().put("station", "Loop").put("platform", "main").put("arrival", "7:10:00")
                .put("departure", "7:12:00");
        path.addObject().put("station", "East").put("platform", "1").put("arrival", "7:25:00");
        Path timetable = tmp.resolve("uses.timetable.json");
        Files.writeString(timetable, m.writeValueAsString(tt));

        Replication r = TimetableSimulation.of(TimetableJson.read(timetable, uses)).run(1, false, true);
        assertEquals(Set.of("loop siding"), loopTracks(r.train("Through")), "through the loop on its through track");
        assertEquals(Set.of("loop main"), loopTracks(r.train("Stopping")), "stopping at the loop's main platform");
        // Without uses the train running through takes the shorter main track.
        Infrastructure plain = NetworkJson.read(DATA.resolve("passing-loop.network.json"));
        Replication p = TimetableSimulation.of(TimetableJson.read(timetable, plain)).run(1, false, true);
        assertEquals(Set.of("loop main"), loopTracks(p.train("Through")));
        System.out.printf("through track: Through reaches East at %s on the siding (%s on the main track without"
                + " uses)%n", TimetableJson.clock(r.train("Through").events().get(1).actualS()),
                TimetableJson.clock(p.train("Through").events().get(1).actualS()));
    }

    /** The loop tracks a train's head was sampled on. */
    static Set<String> loopTracks(TrainLog log) {
        Set<String> out = new TreeSet<>();
        for (int i = 0; i < log.sampleCount(); i++) {
            if (log.sampleTrack(i).startsWith("loop ")) {
                out.add(log.sampleTrack(i));
            }
        }
        return out;
    }

    /**
     * Same track ids, points and lengths, switches of the same kinds joining the same ends in the same order,
     * signals at the same places for the same directions.
     *
     * @param signalToleranceM the signals' offsets may be rounded in the file (the siding's end signal stands
     *                         10 m before its 808.806 m end in Java, at 798.8 m in the file)
     */
    static void assertSameNetwork(RailwayNetwork a, RailwayNetwork b, double signalToleranceM) {
        assertEquals(a.tracks().size(), b.tracks().size(), "tracks");
        for (int i = 0; i < a.tracks().size(); i++) {
            RailwayTrack x = a.tracks().get(i);
            RailwayTrack y = b.tracks().get(i);
            assertEquals(x.id(), y.id());
            assertEquals(x.shape().points(), y.shape().points(), x.id());
            assertEquals(x.length(), y.length(), 0.0, x.id());
            assertEquals(x.speedLimit(), y.speedLimit(), x.id());
        }
        assertEquals(a.switches().size(), b.switches().size(), "switches");
        for (int i = 0; i < a.switches().size(); i++) {
            RailwaySwitch x = a.switches().get(i);
            RailwaySwitch y = b.switches().get(i);
            assertEquals(x.id(), y.id());
            assertEquals(x.kind(), y.kind(), x.id());
            assertEquals(x.endpoints().toString(), y.endpoints().toString(), x.id());
        }
        assertEquals(a.signals().size(), b.signals().size(), "signals");
        for (int i = 0; i < a.signals().size(); i++) {
            Signal x = a.signals().get(i);
            Signal y = b.signals().get(i);
            assertEquals(x.id(), y.id());
            assertEquals(x.track().id(), y.track().id(), x.id());
            assertEquals(x.direction(), y.direction(), x.id());
            assertEquals(x.offsetM(), y.offsetM(), signalToleranceM, x.id());
        }
    }
}
