package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.networknt.schema.Error;
import com.networknt.schema.Schema;
import com.networknt.schema.SchemaRegistry;
import com.networknt.schema.SpecificationVersion;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The example network and timetable files, and the corpus's good ones, are valid against the JSON Schemas shipped
 * beside the readers (core/src/main/resources/org/traindyn/io); files the schema must refuse are refused.
 */
class FileSchemaTest {

    static final ObjectMapper JSON = new ObjectMapper();
    static final Path CORPUS = Paths.get("examples/src/test/resources/bad-input");

    static Schema schema(String name) throws IOException {
        try (InputStream in = NetworkJson.class.getResourceAsStream(name)) {
            JsonNode tree = JSON.readTree(in);
            return SchemaRegistry.withDefaultDialect(SpecificationVersion.DRAFT_2020_12).getSchema(tree);
        }
    }

    static List<Error> validate(String schema, Path file) throws IOException {
        return schema(schema).validate(JSON.readTree(file.toFile()));
    }

    @ParameterizedTest
    @ValueSource(strings = {"examples/data/passing-loop.network.json", "examples/data/case-study.network.json",
        "examples/src/test/resources/bad-input/good/network.json"})
    void theNetworkFilesAreValid(String file) throws IOException {
        assertEquals(List.of(), validate("traindyn-network-1.schema.json", Paths.get(file)), file);
    }

    @ParameterizedTest
    @ValueSource(strings = {"examples/data/passing-loop.timetable.json", "examples/data/case-study.timetable.json",
        "examples/data/overtaking.timetable.json", "examples/src/test/resources/bad-input/good/timetable.json"})
    void theTimetableFilesAreValid(String file) throws IOException {
        assertEquals(List.of(), validate("traindyn-timetable-1.schema.json", Paths.get(file)), file);
    }

    /** Corpus cases that break the structure, which a schema sees (the others need the network to be seen). */
    @ParameterizedTest
    @ValueSource(strings = {"networks/format-route.json", "networks/unknown-field.json", "networks/track-one-point.json",
        "networks/switch-kind-unknown.json", "networks/tunnel-unknown.json", "networks/curve-fraction.json",
        "networks/joint-three-ends.json", "networks/crossing-without-b2.json", "networks/platform-without-stop.json",
        "networks/signal-direction.json", "networks/station-no-chainage.json", "networks/track-use-unknown.json",
        "networks/track-use-number.json"})
    void theSchemaRefusesBrokenNetworks(String file) throws IOException {
        assertFalse(validate("traindyn-network-1.schema.json", CORPUS.resolve(file)).isEmpty(), file);
    }

    @ParameterizedTest
    @ValueSource(strings = {"timetables/format-network.json", "timetables/unknown-field.json", "timetables/no-trains.json",
        "timetables/type-and-file.json", "timetables/type-nor-file.json", "timetables/pass-with-arrival.json",
        "timetables/time-word.json", "timetables/time-three-days.json", "timetables/distribution-unknown.json",
        "timetables/share-above-one.json", "timetables/entry-station-and-track.json", "timetables/seed-fraction.json",
        "timetables/entry-delay-stations.json", "timetables/priority-fraction.json", "timetables/priority-string.json",
        "timetables/priority-too-high.json", "timetables/priority-too-low.json"})
    void theSchemaRefusesBrokenTimetables(String file) throws IOException {
        assertFalse(validate("traindyn-timetable-1.schema.json", CORPUS.resolve(file)).isEmpty(), file);
    }
}
