package org.traindyn.io;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.traindyn.TrainCharacteristics;
import org.traindyn.Vehicle;
import org.traindyn.physics.CombinedResistance;
import org.traindyn.physics.PhysicalConstants;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.SauthoffPassengerCarResistance;
import org.traindyn.physics.StrahlFreightWagonResistance;
import org.traindyn.physics.TabulatedTractiveEffort;
import org.traindyn.physics.VehicleResistance;
import org.traindyn.physics.WendeTractionUnitResistance;
import org.traindyn.units.Speed;

/**
 * Reads a railtoolkit rolling-stock YAML file (schema 2022.05, as used by TrainRuns.jl) into
 * {@link TrainCharacteristics}: the first train of {@code trains}, its {@code formation} resolved
 * against {@code vehicles}.
 *
 * <p>The semantics follow TrainRuns.jl ({@code constructors.jl}, {@code formulary.jl}) so that
 * running times are comparable: the train runs loaded (mass + {@code load_limit}); the traction
 * unit's resistance is Wende's on its empty mass; the cars' coefficients are the plain mean over the
 * cars of the formation, applied to their loaded mass with Sauthoff's formula when the train carries
 * passengers (a passenger car or a multiple unit) and Strahl's otherwise; ρ is the mean weighted by
 * empty masses (defaults 1.09 traction unit, 1.06 cars) applied to the loaded mass; braking is the
 * traction unit's {@code a_braking}, else 0.375 m/s² for passenger and 0.225 m/s² for freight trains.
 * Unlike TrainRuns.jl, a formation with more than one traction unit or multiple unit is refused
 * (TrainRuns.jl counts the extra units' masses but neither their traction nor their resistance), and
 * a traction unit must give its {@code tractive_effort}.
 */
public final class RailtoolkitTrainReader {

    private static final double TONNE_KG = 1000.0;
    private static final double DEFAULT_RHO_TRACTION = 1.09;
    private static final double DEFAULT_RHO_CAR = 1.06;
    /** TrainRuns.jl's default braking decelerations, m/s². */
    private static final double FREIGHT_BRAKING_MPS2 = 0.225;
    private static final double PASSENGER_BRAKING_MPS2 = 0.375;
    /** TrainRuns.jl's traction unit air resistance when {@code air_resistance} is absent, N. */
    private static final double DEFAULT_AIR_FORCE_N = 3000.0;
    /** Most trains in one file (only the first is read). */
    private static final int MAX_TRAINS = 1_000;

    private RailtoolkitTrainReader() {
    }

    /**
     * Reads a train file.
     *
     * @param file a railtoolkit rolling-stock YAML file with a {@code trains} list
     * @return the first train of the file
     * @throws DataFormatException naming file, field and reason for any bad input
     */
    public static TrainCharacteristics read(Path file) {
        return read(file, TreeFiles.parse(file));
    }

    static TrainCharacteristics read(Path file, JsonNode tree) {
        Node root = Node.root(file, tree).object();
        Railtoolkit.checkSchema(root, Railtoolkit.ROLLING_STOCK);
        if (!root.has("trains")) {
            throw new DataFormatException(file, "trains",
                    "required field is missing (a file of single vehicles without a train is not a train)");
        }
        Node train = root.get("trains").elements(1, MAX_TRAINS).get(0).object();
        Map<String, RailtoolkitVehicle> byId = new LinkedHashMap<>();
        for (Node v : root.get("vehicles").elements(1, PhysicalRange.MAX_VEHICLES)) {
            RailtoolkitVehicle rv = RailtoolkitVehicle.parse(v.object());
            if (byId.put(rv.id, rv) != null) {
                throw v.get("id").error("vehicle id \"%s\" is defined twice", rv.id);
            }
        }
        List<RailtoolkitVehicle> formation = new ArrayList<>();
        for (Node entry : train.get("formation").elements(1, PhysicalRange.MAX_VEHICLES)) {
            RailtoolkitVehicle rv = byId.get(entry.text());
            if (rv == null) {
                throw entry.error("unknown vehicle id \"%s\" (the file defines %s)", entry.text(), byId.keySet());
            }
            formation.add(rv);
        }
        return build(train, formation);
    }

    private static TrainCharacteristics build(Node train, List<RailtoolkitVehicle> formation) {
        RailtoolkitVehicle unit = tractionUnit(train.get("formation"), formation);
        String name = train.has("name") ? train.get("name").raw() : train.has("id") ? train.get("id").raw() : "train";
        TrainCharacteristics.Builder b = TrainCharacteristics.builder(name);
        List<RailtoolkitVehicle> cars = new ArrayList<>();
        double emptyKg = 0.0;
        double rotatingKg = 0.0;
        // TrainRuns.jl's rule: any passenger car or a multiple unit makes a passenger train.
        boolean passenger = unit.type.equals("multiple unit");
        for (RailtoolkitVehicle rv : formation) {
            double rho = !Double.isNaN(rv.rho) ? rv.rho : rv.isTraction() ? DEFAULT_RHO_TRACTION : DEFAULT_RHO_CAR;
            Vehicle.Builder vb = rv.isTraction() ? Vehicle.tractionUnit(rv.id) : Vehicle.hauled(rv.id);
            vb.massKg(rv.massT * TONNE_KG).loadKg(rv.loadT * TONNE_KG).rotatingMassFactor(rho).lengthM(rv.lengthM);
            if (!Double.isNaN(rv.speedLimitKmh)) {
                vb.maxSpeed(Speed.ofKmh(rv.speedLimitKmh));
            }
            b.vehicle(rv.node.build(vb::build));
            emptyKg += rv.massT * TONNE_KG;
            rotatingKg += rho * rv.massT * TONNE_KG;
            if (!rv.isTraction()) {
                cars.add(rv);
                passenger |= rv.type.equals("passenger");
            }
        }
        b.rotatingMassFactor(rotatingKg / emptyKg);
        double loadedKg = 0.0;
        for (RailtoolkitVehicle rv : formation) {
            loadedKg += (rv.massT + rv.loadT) * TONNE_KG;
        }
        if (!PhysicalRange.TRAIN_MASS_KG.contains(loadedKg)) {
            throw train.get("formation").error("the train's loaded mass "
                    + PhysicalRange.TRAIN_MASS_KG.refusal(loadedKg / TONNE_KG, TONNE_KG, "t"));
        }
        EffortTable effort = tractiveEffort(unit.node);
        effort.notAboveWeight(loadedKg);
        b.tractiveEffort(unit.node.get("tractive_effort").build(() -> TabulatedTractiveEffort.ofKmhNewtons(effort.speeds,
                effort.forces)));
        b.resistance(cars.isEmpty() ? unitResistance(unit) : new CombinedResistance(unitResistance(unit),
                carResistance(train, cars, passenger)));
        double braking = !Double.isNaN(unit.aBrakingMps2) ? -unit.aBrakingMps2
                : passenger ? PASSENGER_BRAKING_MPS2 : FREIGHT_BRAKING_MPS2;
        b.brakingDecelerationMps2(braking);
        return train.build(b::build);
    }

    private static RailtoolkitVehicle tractionUnit(Node formationNode, List<RailtoolkitVehicle> formation) {
        List<Integer> at = new ArrayList<>();
        for (int i = 0; i < formation.size(); i++) {
            if (formation.get(i).isTraction()) {
                at.add(i);
            }
        }
        if (at.isEmpty()) {
            throw formationNode.error("the formation has no \"traction unit\" or \"multiple unit\"");
        }
        if (at.size() > 1) {
            throw formationNode.error("the formation has %d traction units or multiple units (at positions %s);"
                    + " only one is supported, as in TrainRuns.jl", at.size(), at);
        }
        return formation.get(at.get(0));
    }

    private static VehicleResistance unitResistance(RailtoolkitVehicle unit) {
        double massKg = unit.massT * TONNE_KG;
        double drivenKg = Double.isNaN(unit.massTractionT) ? massKg : unit.massTractionT * TONNE_KG;
        double air = !Double.isNaN(unit.airPermille) ? unit.airPermille
                : DEFAULT_AIR_FORCE_N * 1000.0 / (massKg * PhysicalConstants.STANDARD_GRAVITY);
        double base = Double.isNaN(unit.basePermille) ? 0.0 : unit.basePermille;
        double rolling = Double.isNaN(unit.rollingPermille) ? 0.0 : unit.rollingPermille;
        // Wende uses the unit's empty mass: TrainRuns.jl does not count the load in its resistance.
        return unit.node.build(() -> new WendeTractionUnitResistance(drivenKg, massKg - drivenKg, base, rolling, air));
    }

    private static VehicleResistance carResistance(Node train, List<RailtoolkitVehicle> cars, boolean passenger) {
        double loadedKg = 0.0;
        double base = 0.0;
        double rolling = 0.0;
        double air = 0.0;
        for (RailtoolkitVehicle c : cars) {
            loadedKg += (c.massT + c.loadT) * TONNE_KG;
            // Absent coefficients count as 0 in the mean, as in TrainRuns.jl.
            base += Double.isNaN(c.basePermille) ? 0.0 : c.basePermille;
            rolling += Double.isNaN(c.rollingPermille) ? 0.0 : c.rollingPermille;
            air += Double.isNaN(c.airPermille) ? 0.0 : c.airPermille;
        }
        int n = cars.size();
        double mass = loadedKg;
        double f0 = base / n;
        double f1 = rolling / n;
        double f2 = air / n;
        return train.build(() -> passenger ? new SauthoffPassengerCarResistance(mass, f0, f1, f2)
                : new StrahlFreightWagonResistance(mass, f0, f2));
    }

    private static EffortTable tractiveEffort(Node unit) {
        List<Node> rows = unit.get("tractive_effort").elements(1, PhysicalRange.MAX_TABLE_POINTS);
        double[] speedsKmh = new double[rows.size()];
        double[] forcesN = new double[rows.size()];
        List<Node> forceNodes = new ArrayList<>();
        for (int i = 0; i < rows.size(); i++) {
            List<Node> pair = rows.get(i).tuple(2);
            speedsKmh[i] = pair.get(0).within(PhysicalRange.TABLE_SPEED_KMH);
            forcesN[i] = pair.get(1).within(PhysicalRange.TRACTIVE_EFFORT_N);
            forceNodes.add(pair.get(1));
            if (i > 0 && !(speedsKmh[i] > speedsKmh[i - 1])) {
                throw pair.get(0).error("speeds must increase strictly: %s km/h follows %s km/h",
                        speedsKmh[i], speedsKmh[i - 1]);
            }
        }
        return new EffortTable(speedsKmh, forcesN, forceNodes);
    }
}
