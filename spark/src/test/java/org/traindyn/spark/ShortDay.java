package org.traindyn.spark;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A short day for the tests: the first eight trains of the case study's timetable (6:00 to 7:50) with its
 * perturbations, in a folder of its own with the network ({@code network.json}) and the train files the timetable
 * names beside it, by the relative names the case study gives them. A replication takes about 0.2 s.
 */
final class ShortDay {

    static final Path CASE_STUDY = Path.of("examples", "data");
    private static final ObjectMapper JSON = new ObjectMapper();

    private ShortDay() {
    }

    /**
     * Writes the day into a folder.
     *
     * @param dir the folder, made if missing
     * @return the timetable file
     */
    static Path write(Path dir) throws IOException {
        ObjectNode t = (ObjectNode) JSON.readTree(CASE_STUDY.resolve("case-study.timetable.json").toFile());
        ArrayNode trains = (ArrayNode) t.get("trains");
        while (trains.size() > 8) {
            trains.remove(trains.size() - 1);
        }
        Files.createDirectories(dir.resolve("trains"));
        for (JsonNode type : t.get("trainTypes")) {
            String file = type.get("trainFile").asText();
            Files.copy(CASE_STUDY.resolve(file), dir.resolve(file));
        }
        Files.copy(CASE_STUDY.resolve("case-study.network.json"), dir.resolve("network.json"));
        Path timetable = dir.resolve("timetable.json");
        JSON.writeValue(timetable.toFile(), t);
        return timetable;
    }
}
