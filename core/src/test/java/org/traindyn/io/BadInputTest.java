package org.traindyn.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.function.Executable;
import org.junit.jupiter.api.io.TempDir;

/** Every kind of bad input gives one {@link DataFormatException} whose one-line message names file, field and reason. */
class BadInputTest {

    private static final String RT_HEAD = "schema: https://railtoolkit.org/schema/rolling-stock.json\n"
            + "schema_version: \"2022.05\"\n";
    private static final String LOCO = "  - {id: L, name: L, vehicle_type: traction unit, length: 20, mass: 80,"
            + " speed_limit: 120, base_resistance: 2.5, air_resistance: 6,"
            + " tractive_effort: [[0, 200000], [50, 150000], [100, 100000]]}\n";
    private static final String WAGON = "  - {id: W, name: W, vehicle_type: freight, length: 15, mass: 20,"
            + " load_limit: 60, base_resistance: 1.4, air_resistance: 3.9}\n";
    private static final String PATH_HEAD = "schema: https://railtoolkit.org/schema/running-path.json\n"
            + "schema_version: \"2022.05\"\npaths:\n  - name: p\n    id: p\n    characteristic_sections:\n";

    @TempDir
    Path dir;

    private Path write(String name, String content) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, content);
        return f;
    }

    private static String rtTrain(String formation, String vehicles) {
        return RT_HEAD + "trains:\n  - {name: t, id: t, formation: [" + formation + "]}\nvehicles:\n" + vehicles;
    }

    private static void assertRefused(Executable read, Path file, String field, String reason) {
        DataFormatException e = assertThrows(DataFormatException.class, read);
        String m = e.getMessage();
        assertTrue(m.startsWith(file.toString() + ": "), "names the file: " + m);
        if (!field.isEmpty()) {
            assertTrue(m.contains(": " + field + ": "), "names the field " + field + ": " + m);
            assertEquals(field, e.field());
        }
        assertTrue(m.contains(reason), "gives the reason '" + reason + "': " + m);
        assertFalse(m.contains("\n") || m.contains("\r"), "one line: " + m);
        assertFalse(m.contains("Exception") || m.contains("\tat "), "no exception names or stack: " + m);
    }

    @Test
    void pathGivenAsTrainAndTrainGivenAsRoute() throws IOException {
        Path path = write("path.yaml", PATH_HEAD + "      - [0, 100, 0]\n      - [1000, 100, 0]\n");
        assertRefused(() -> DataFiles.readTrain(path), path, "schema", "railtoolkit running-path file, not a train");
        assertRefused(() -> RailtoolkitTrainReader.read(path), path, "schema", "i.e. a path");
        Path train = write("train.yaml", rtTrain("L", LOCO));
        assertRefused(() -> DataFiles.readRoute(train), train, "schema", "rolling-stock file, not a route");
        Path ours = Trains.example("route.json");
        assertRefused(() -> DataFiles.readTrain(ours), ours, "format", "TrainDyn route file, not a train");
        assertRefused(() -> TrainJson.read(ours), ours, "format", "(a route file)");
        Path osrd = write("osrd.json", "{\"railjson_version\": \"3.2\", \"mass\": 1000}");
        assertRefused(() -> DataFiles.readRoute(osrd), osrd, "railjson_version", "OSRD rolling-stock file, not a route");
        Path other = write("other.json", "{\"hello\": 1}");
        assertRefused(() -> DataFiles.readTrain(other), other, "", "not a recognised data file");
        Path list = write("list.json", "[1, 2]");
        assertRefused(() -> DataFiles.readRoute(list), list, "", "not an object");
        Path vehiclesOnly = write("vehicles.yaml", RT_HEAD + "vehicles:\n" + LOCO);
        assertRefused(() -> DataFiles.readTrain(vehiclesOnly), vehiclesOnly, "trains", "required field is missing");
    }

    @Test
    void missingRequiredField() throws IOException {
        Path rt = write("t.yaml", rtTrain("L, W", LOCO + WAGON.replace(" mass: 20,", "")));
        assertRefused(() -> DataFiles.readTrain(rt), rt, "vehicles[1].mass", "required field is missing");
        String json = Files.readString(Trains.example("train.json")).replace("\"lengthM\": 19.0,", "");
        Path ours = write("t.json", json);
        assertRefused(() -> DataFiles.readTrain(ours), ours, "vehicles[0].lengthM", "required field is missing");
        Path noBraking = write("b.json", Files.readString(Trains.example("train.json"))
                .replace("\"brakingDecelerationMps2\": 0.3", "\"maxSpeedKmh\": 90"));
        assertRefused(() -> DataFiles.readTrain(noBraking), noBraking, "brakingDecelerationMps2", "missing");
        Path osrd = write("o.json", Files.readString(Reference.file("osrd/standard_train.json"))
                .replace("\"inertia_coefficient\": 1.05,", ""));
        assertRefused(() -> DataFiles.readTrain(osrd), osrd, "inertia_coefficient", "required field is missing");
    }

    @Test
    void wrongType() throws IOException {
        Path rt = write("t.yaml", rtTrain("L, W", LOCO + WAGON.replace("mass: 20", "mass: heavy")));
        assertRefused(() -> DataFiles.readTrain(rt), rt, "vehicles[1].mass", "expected a number, found the string \"heavy\"");
        Path quoted = write("q.yaml", rtTrain("L", LOCO.replace("length: 20", "length: \"20\"")));
        assertRefused(() -> DataFiles.readTrain(quoted), quoted, "vehicles[0].length", "expected a number");
        Path ours = write("r.json", Files.readString(Trains.example("route.json"))
                .replace("\"speedLimitKmh\": 80", "\"speedLimitKmh\": [80]"));
        assertRefused(() -> DataFiles.readRoute(ours), ours, "sections[0].speedLimitKmh", "expected a number, found an array");
        Path path = write("p.yaml", PATH_HEAD + "      - [0, fast, 0]\n      - [1000, 100, 0]\n");
        assertRefused(() -> DataFiles.readRoute(path), path, "paths[0].characteristic_sections[0][1]", "expected a number");
        Path row = write("row.yaml", PATH_HEAD + "      - [0, 100]\n      - [1000, 100, 0]\n");
        assertRefused(() -> DataFiles.readRoute(row), row, "paths[0].characteristic_sections[0]", "3 elements, found 2");
    }

    @Test
    void unsortedStations() throws IOException {
        Path path = write("p.yaml", PATH_HEAD + "      - [0, 100, 0]\n      - [2000, 100, 1]\n"
                + "      - [1500, 100, 0]\n      - [3000, 100, 0]\n");
        assertRefused(() -> DataFiles.readRoute(path), path, "paths[0].characteristic_sections[2][0]",
                "stations must increase strictly: 1500.0 m follows 2000.0 m");
        Path twice = write("d.yaml", PATH_HEAD + "      - [0, 100, 0]\n      - [0, 100, 1]\n");
        assertRefused(() -> DataFiles.readRoute(twice), twice, "paths[0].characteristic_sections[1][0]", "increase strictly");
        Path ours = write("r.json", Files.readString(Trains.example("route.json"))
                .replace("\"startM\": 5000", "\"startM\": 4900"));
        assertRefused(() -> DataFiles.readRoute(ours), ours, "sections[2].startM", "must equal the previous section's endM");
    }

    @Test
    void zeroOrNegativeSpeedLimit() throws IOException {
        Path zero = write("z.yaml", PATH_HEAD + "      - [0, 100, 0]\n      - [1000, 0, 0]\n      - [2000, 100, 0]\n");
        assertRefused(() -> DataFiles.readRoute(zero), zero, "paths[0].characteristic_sections[1][1]",
                "must be between 1 km/h and 600 km/h, was 0.0 km/h");
        Path negative = write("n.yaml", PATH_HEAD + "      - [0, -80, 0]\n      - [1000, 100, 0]\n");
        assertRefused(() -> DataFiles.readRoute(negative), negative, "paths[0].characteristic_sections[0][1]", "must be between");
        Path ours = write("r.json", Files.readString(Trains.example("route.json"))
                .replace("\"speedLimitKmh\": 80", "\"speedLimitKmh\": 0"));
        assertRefused(() -> DataFiles.readRoute(ours), ours, "sections[0].speedLimitKmh", "must be between");
        Path vehicle = write("v.yaml", rtTrain("L", LOCO.replace("speed_limit: 120", "speed_limit: -1")));
        assertRefused(() -> DataFiles.readTrain(vehicle), vehicle, "vehicles[0].speed_limit", "must be between");
    }

    @Test
    void negativeMass() throws IOException {
        Path rt = write("t.yaml", rtTrain("L, W", LOCO + WAGON.replace("mass: 20", "mass: -20")));
        assertRefused(() -> DataFiles.readTrain(rt), rt, "vehicles[1].mass", "must be between 0.1 t and 100000 t, was -20.0 t");
        Path ours = write("t.json", Files.readString(Trains.example("train.json"))
                .replace("\"loadKg\": 55000", "\"loadKg\": -5"));
        assertRefused(() -> DataFiles.readTrain(ours), ours, "vehicles[1].loadKg", "must be between 0 kg and 100000000 kg, was -5.0 kg");
        Path osrd = write("o.json", Files.readString(Reference.file("osrd/standard_train.json"))
                .replace("\"mass\": 850000", "\"mass\": -850000"));
        assertRefused(() -> DataFiles.readTrain(osrd), osrd, "mass", "must be between");
    }

    @Test
    void unsortedTractiveEffort() throws IOException {
        Path rt = write("t.yaml", rtTrain("L", LOCO.replace("[50, 150000]", "[120, 150000]")));
        assertRefused(() -> DataFiles.readTrain(rt), rt, "vehicles[0].tractive_effort[2][0]",
                "speeds must increase strictly: 100.0 km/h follows 120.0 km/h");
        Path ours = write("t.json", Files.readString(Trains.example("train.json"))
                .replace("[0, 20, 40, 60", "[0, 40, 20, 60"));
        assertRefused(() -> DataFiles.readTrain(ours), ours, "tractiveEffort.speedsKmh[2]", "increase strictly");
        Path osrd = write("o.json", Files.readString(Reference.file("osrd/standard_train.json"))
                .replace("[0, 83.33333333333333]", "[0, 0]"));
        assertRefused(() -> DataFiles.readTrain(osrd), osrd, "effort_curves.modes.thermal.default_curve.speeds[1]",
                "increase strictly");
        Path lengths = write("l.json", Files.readString(Trains.example("train.json"))
                .replace("108000, 90000]", "108000]"));
        assertRefused(() -> DataFiles.readTrain(lengths), lengths, "tractiveEffort.forcesN", "has 6 values but speedsKmh has 7");
    }

    @Test
    void unknownFieldsInOurFormats() throws IOException {
        Path train = write("t.json", Files.readString(Trains.example("train.json"))
                .replace("\"massKg\": 84000", "\"massTonnes\": 84"));
        assertRefused(() -> DataFiles.readTrain(train), train, "vehicles[0].massTonnes", "unknown field");
        Path top = write("top.json", Files.readString(Trains.example("train.json"))
                .replace("\"brakingDecelerationMps2\": 0.3", "\"brakingDecelerationMps2\": 0.3, \"colour\": \"red\""));
        assertRefused(() -> DataFiles.readTrain(top), top, "colour", "unknown field");
        Path resistance = write("res.json", Files.readString(Trains.example("train.json"))
                .replace("\"airPermille\": 6.0", "\"airPermille\": 6.0, \"aN\": 1"));
        assertRefused(() -> DataFiles.readTrain(resistance), resistance, "vehicles[0].resistance.aN", "unknown field");
        Path route = write("r.json", Files.readString(Trains.example("route.json"))
                .replace("\"dwellS\": 30", "\"dwellS\": 30, \"platform\": 2"));
        assertRefused(() -> DataFiles.readRoute(route), route, "stops[0].platform", "unknown field");
        Path type = write("type.json", Files.readString(Trains.example("train.json"))
                .replace("\"type\": \"wende\"", "\"type\": \"magic\""));
        assertRefused(() -> DataFiles.readTrain(type), type, "vehicles[0].resistance.type", "expected one of");
        Path version = write("v.json", Files.readString(Trains.example("train.json"))
                .replace("traindyn-train/1", "traindyn-train/2"));
        assertRefused(() -> DataFiles.readTrain(version), version, "format", "unknown format");
    }

    @Test
    void unknownVehicleIdAndTractionUnits() throws IOException {
        Path rt = write("t.yaml", rtTrain("L, W, X", LOCO + WAGON));
        assertRefused(() -> DataFiles.readTrain(rt), rt, "trains[0].formation[2]", "unknown vehicle id \"X\"");
        Path none = write("n.yaml", rtTrain("W, W", LOCO + WAGON));
        assertRefused(() -> DataFiles.readTrain(none), none, "trains[0].formation", "no \"traction unit\"");
        Path two = write("two.yaml", rtTrain("L, W, L", LOCO + WAGON));
        assertRefused(() -> DataFiles.readTrain(two), two, "trains[0].formation", "only one is supported");
        Path type = write("type.yaml", rtTrain("L", LOCO.replace("traction unit", "locomotive")));
        assertRefused(() -> DataFiles.readTrain(type), type, "vehicles[0].vehicle_type", "expected one of");
        Path noEffort = write("e.yaml", rtTrain("L", LOCO.replace(", tractive_effort: [[0, 200000], [50, 150000],"
                + " [100, 100000]]", "")));
        assertRefused(() -> DataFiles.readTrain(noEffort), noEffort, "vehicles[0].tractive_effort", "required field is missing");
    }

    @Test
    void unreadableFilesAndSyntaxErrors() throws IOException {
        Path missing = dir.resolve("nothing-here.yaml");
        assertRefused(() -> DataFiles.readTrain(missing), missing, "", "cannot read the file: it does not exist");
        Path yaml = write("bad.yaml", RT_HEAD + "trains: [ {name: t\nvehicles: x: y\n");
        assertRefused(() -> DataFiles.readTrain(yaml), yaml, "", "YAML syntax error at line");
        Path json = write("bad.json", "{\"format\": \"traindyn-route/1\", \"sections\": [}");
        assertRefused(() -> DataFiles.readRoute(json), json, "", "JSON syntax error at line 1");
        assertRefused(() -> DataFiles.readTrain(dir), dir, "", "cannot read the file: it is a directory");
        Path twice = write("twice.json", "{\"format\": \"traindyn-route/1\", \"name\": \"a\", \"name\": \"b\"}");
        assertRefused(() -> DataFiles.readRoute(twice), twice, "", "Duplicate field 'name'");
        Path empty = write("empty.yaml", "");
        assertRefused(() -> DataFiles.readRoute(empty), empty, "", "the file is empty");
    }

    @Test
    void modelErrorsAreWrappedWithTheFile() throws IOException {
        // No vehicle gives a speed limit: TrainCharacteristics refuses, and the reader names the file and the train.
        Path rt = write("t.yaml", rtTrain("L", LOCO.replace(" speed_limit: 120,", "")));
        assertRefused(() -> DataFiles.readTrain(rt), rt, "trains[0]", "maxSpeed is required");
        Path curve = write("c.json", Files.readString(Trains.example("route.json"))
                .replace("\"curveRadiusM\": 800", "\"curveRadiusM\": 25"));
        assertRefused(() -> DataFiles.readRoute(curve), curve, "sections[1].curveRadiusM", "curve radius must be");
        Path stop = write("s.json", Files.readString(Trains.example("route.json"))
                .replace("\"positionM\": 6000, \"dwellS\"", "\"positionM\": 12000, \"dwellS\""));
        assertRefused(() -> DataFiles.readRoute(stop), stop, "stops[0].positionM", "must lie in the route");
        Path gamma = write("g.json", Files.readString(Reference.file("osrd/standard_train.json"))
                .replace("\"CONST\"", "\"STEPPED\""));
        assertRefused(() -> DataFiles.readTrain(gamma), gamma, "gamma.type", "expected one of \"CONST\", \"MAX\"");
        Path mode = write("m.json", Files.readString(Reference.file("osrd/standard_train.json"))
                .replace("\"default_mode\": \"thermal\"", "\"default_mode\": \"diesel\""));
        assertRefused(() -> DataFiles.readTrain(mode), mode, "effort_curves.default_mode", "no mode \"diesel\"");
    }
}
