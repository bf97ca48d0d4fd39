package org.traindyn.io;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.ConstantDecelerationBraking;
import org.traindyn.physics.ConstantForceBraking;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.VehicleResistance;
import org.traindyn.units.Speed;

/**
 * Our train format, {@code "format": "traindyn-train/1"}: JSON with the unit in every field name
 * (docs/formats.md; example {@code examples/data/train.json}). Unknown fields are refused.
 *
 * <p>Writing keeps the vehicles, the tractive-effort table and the braking model as they are and
 * writes the train's resistance as its exact Davis equivalent (every resistance model of this
 * library but the table is a quadratic in speed) or as its table, so that reading the file back gives
 * the same forces.
 */
public final class TrainJson {

    /** The value of {@code format} that marks a train file. */
    public static final String FORMAT = "traindyn-train/1";

    private TrainJson() {
    }

    /**
     * Reads a train file.
     *
     * @param file a JSON file in our train format
     * @return the train
     * @throws DataFormatException naming file, field and reason for any bad input
     */
    public static TrainCharacteristics read(Path file) {
        return read(file, TreeFiles.parse(file));
    }

    static TrainCharacteristics read(Path file, JsonNode tree) {
        Node root = Node.root(file, tree).object();
        checkFormat(root, FORMAT);
        root.allowOnly("format", "name", "description", "vehicles", "tractiveEffort", "resistance",
                "brakingDecelerationMps2", "brakingForceN", "rotatingMassFactor", "maxSpeedKmh", "lengthM");
        String name = root.has("name") ? root.get("name").text() : "train";
        TrainCharacteristics.Builder b = TrainCharacteristics.builder(name);
        double loadedKg = 0.0;
        double rotatingKg = 0.0;
        Node vehicles = root.get("vehicles");
        for (Node v : vehicles.elements(1, PhysicalRange.MAX_VEHICLES)) {
            Vehicle vehicle = vehicle(v.object());
            b.vehicle(vehicle);
            loadedKg += vehicle.totalMassKg();
            rotatingKg += vehicle.totalMassKg() * vehicle.rotatingMassFactor();
        }
        if (!PhysicalRange.TRAIN_MASS_KG.contains(loadedKg)) {
            throw vehicles.error("the train's loaded mass " + PhysicalRange.TRAIN_MASS_KG.refusal(loadedKg, 1.0, "kg"));
        }
        EffortTable effort = EffortTable.read(root.get("tractiveEffort").object().allowing("speedsKmh", "forcesN"),
                "speedsKmh", "forcesN", "km/h", 1.0);
        effort.notAboveWeight(loadedKg);
        b.tractiveEffort(root.get("tractiveEffort").build(() -> TabulatedTractiveEffort.ofKmhNewtons(effort.speeds,
                effort.forces)));
        if (root.has("resistance")) {
            b.resistance(ResistanceJson.read(root.get("resistance"), loadedKg));
        }
        double rho = rotatingKg / loadedKg;
        if (root.has("rotatingMassFactor")) {
            rho = root.get("rotatingMassFactor").within(PhysicalRange.ROTATING_MASS_FACTOR);
            b.rotatingMassFactor(rho);
        }
        b.braking(braking(root, loadedKg * rho));
        if (root.has("maxSpeedKmh")) {
            b.maxSpeed(Speed.ofKmh(root.get("maxSpeedKmh").within(PhysicalRange.SPEED_LIMIT_KMH)));
        }
        if (root.has("lengthM")) {
            b.lengthM(root.get("lengthM").within(PhysicalRange.LENGTH_M));
        }
        return root.build(b::build);
    }

    static void checkFormat(Node root, String expected) {
        Node f = root.get("format");
        String found = f.text();
        if (!found.equals(expected)) {
            String hint = found.equals(RouteJson.FORMAT) ? " (a route file)" : found.equals(FORMAT) ? " (a train file)" : "";
            throw f.error("expected \"%s\", found \"%s\"%s", expected, found, hint);
        }
    }

    private static Vehicle vehicle(Node v) {
        v.allowOnly("name", "tractionUnit", "massKg", "loadKg", "rotatingMassFactor", "lengthM", "maxSpeedKmh",
                "resistance");
        String name = v.get("name").text();
        boolean traction = v.has("tractionUnit") && v.get("tractionUnit").bool();
        Vehicle.Builder b = traction ? Vehicle.tractionUnit(name) : Vehicle.hauled(name);
        double massKg = v.get("massKg").within(PhysicalRange.VEHICLE_MASS_KG);
        double loadKg = v.has("loadKg") ? v.get("loadKg").within(PhysicalRange.LOAD_KG) : 0.0;
        b.massKg(massKg).loadKg(loadKg).lengthM(v.get("lengthM").within(PhysicalRange.LENGTH_M));
        if (v.has("rotatingMassFactor")) {
            b.rotatingMassFactor(v.get("rotatingMassFactor").within(PhysicalRange.ROTATING_MASS_FACTOR));
        }
        if (v.has("maxSpeedKmh")) {
            b.maxSpeed(Speed.ofKmh(v.get("maxSpeedKmh").within(PhysicalRange.SPEED_LIMIT_KMH)));
        }
        if (v.has("resistance")) {
            b.resistance(ResistanceJson.read(v.get("resistance"), massKg + loadKg));
        }
        return v.build(b::build);
    }

    /**
     * @param root the train object
     * @param equivalentMassKg the train's m·ρ, kg, against which a braking force is checked
     */
    private static BrakingModel braking(Node root, double equivalentMassKg) {
        boolean byDeceleration = root.has("brakingDecelerationMps2");
        if (!byDeceleration && !root.has("brakingForceN")) {
            throw new DataFormatException(root.file(), "brakingDecelerationMps2",
                    "required field is missing (or give brakingForceN instead)");
        }
        if (byDeceleration && root.has("brakingForceN")) {
            throw root.get("brakingForceN").error("give only one of brakingDecelerationMps2 and brakingForceN");
        }
        Node n = root.get(byDeceleration ? "brakingDecelerationMps2" : "brakingForceN");
        if (byDeceleration) {
            double deceleration = n.within(PhysicalRange.BRAKING_DECELERATION_MPS2);
            return n.build(() -> BrakingModel.constantDeceleration(deceleration));
        }
        double forceN = n.within(PhysicalRange.BRAKING_FORCE_N);
        double deceleration = forceN / equivalentMassKg;
        if (!PhysicalRange.BRAKING_DECELERATION_MPS2.contains(deceleration)) {
            throw n.error("%s N gives this train (m·ρ = %.1f t) a deceleration of %.3g m/s^2; it must be %s", forceN,
                    equivalentMassKg / 1000.0, deceleration, PhysicalRange.BRAKING_DECELERATION_MPS2.describe(1.0, "m/s^2"));
        }
        return n.build(() -> BrakingModel.constantForce(forceN));
    }

    /**
     * Writes a train in our format.
     *
     * @param train the train; its tractive effort must be a table and its braking one of the two
     *              constant models
     * @param file the file, replaced if it exists
     * @throws DataFormatException when the train holds a model the format cannot express, or the file cannot be written
     */
    public static void write(TrainCharacteristics train, Path file) {
        TreeFiles.write(toTree(train, file), file);
    }

    static ObjectNode toTree(TrainCharacteristics train, Path file) {
        ObjectNode root = TreeFiles.newObject();
        root.put("format", FORMAT);
        root.put("name", train.name());
        ArrayNode vehicles = root.putArray("vehicles");
        double lengthSum = 0.0;
        for (Vehicle v : train.vehicles()) {
            ObjectNode o = vehicles.addObject();
            o.put("name", v.name());
            o.put("tractionUnit", v.isTractionUnit());
            o.put("massKg", v.emptyMassKg());
            o.put("loadKg", v.loadKg());
            o.put("rotatingMassFactor", v.rotatingMassFactor());
            o.put("lengthM", v.lengthM());
            if (v.maxSpeed() != null) {
                o.put("maxSpeedKmh", ResistanceJson.tidy(v.maxSpeed().toKmh()));
            }
            lengthSum += v.lengthM();
        }
        root.set("tractiveEffort", tractiveEffort(train, file));
        // The train-level resistance covers all vehicles, so the vehicles are written without one.
        VehicleResistance r = train.vehicleResistance();
        root.set("resistance", ResistanceJson.write(r, file, "resistance"));
        BrakingModel braking = train.braking();
        if (braking instanceof ConstantDecelerationBraking) {
            root.put("brakingDecelerationMps2", ((ConstantDecelerationBraking) braking).decelerationMps2());
        } else if (braking instanceof ConstantForceBraking) {
            // A constant-force model returns its force whatever the arguments.
            root.put("brakingForceN", braking.brakingForceN(0.0, 1.0));
        } else {
            throw new DataFormatException(file, "braking", "the braking model " + braking
                    + " cannot be written (only constant deceleration or constant force)");
        }
        root.put("rotatingMassFactor", train.rotatingMassFactor());
        root.put("maxSpeedKmh", ResistanceJson.tidy(train.maxSpeedMps() * PhysicalConstants.KMH_PER_MPS));
        if (Math.abs(train.lengthM() - lengthSum) > 1e-9 * lengthSum) {
            root.put("lengthM", train.lengthM());
        }
        return root;
    }

    private static ObjectNode tractiveEffort(TrainCharacteristics train, Path file) {
        if (!(train.tractiveEffort() instanceof TabulatedTractiveEffort)) {
            throw new DataFormatException(file, "tractiveEffort", "the tractive effort "
                    + train.tractiveEffort().getClass().getSimpleName() + " cannot be written (only tables)");
        }
        TabulatedTractiveEffort table = (TabulatedTractiveEffort) train.tractiveEffort();
        ObjectNode o = TreeFiles.newObject();
        ArrayNode speeds = o.putArray("speedsKmh");
        for (double v : table.speedsMps()) {
            speeds.add(ResistanceJson.tidy(v * PhysicalConstants.KMH_PER_MPS));
        }
        ArrayNode forces = o.putArray("forcesN");
        for (double f : table.forcesN()) {
            forces.add(f);
        }
        return o;
    }
}
