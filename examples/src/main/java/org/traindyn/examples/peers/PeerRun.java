package org.traindyn.examples.peers;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainBlock;
import org.traindyn.blocks.TrainDelay;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.dispatch.DispatchingRules;
import org.traindyn.io.NetworkJson;
import org.traindyn.io.TrainCatalogue;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.operations.Infrastructure;

/**
 * Runs a peer's scenario on its network file: each train entered by a source at its time, moved to its stops and its
 * end by TrainMoveTo blocks (along the tracks the peer gives it, else along a route found and chosen by
 * dispatching), and watched every second: where it stood waiting for its way, and when its head first ran onto each
 * track.
 */
public final class PeerRun {

    /** What one train did. */
    public static final class Record {
        final String name;
        double enteredS = Double.NaN;
        double arrivedS = Double.NaN;
        /** Seconds stood waiting for its way, by the track its head stood on. */
        final Map<String, Double> waitedS = new LinkedHashMap<>();
        /** When its head first ran onto each track. */
        final Map<String, Double> firstOnS = new LinkedHashMap<>();

        Record(String name) {
            this.name = name;
        }

        /** @return when it arrived at its end (left the network), s (NaN if it did not) */
        public double arrivedS() {
            return arrivedS;
        }

        /** @return seconds it stood waiting, all places together */
        public double waitedS() {
            double s = 0.0;
            for (double v : waitedS.values()) {
                s += v;
            }
            return s;
        }

        /** @return seconds it stood waiting, by track */
        public Map<String, Double> waitsByTrack() {
            return waitedS;
        }

        /** @return when its head first ran onto a track, s (NaN if never) */
        public double firstOnS(String track) {
            Double t = firstOnS.get(track);
            return t == null ? Double.NaN : t;
        }
    }

    private PeerRun() {
    }

    /**
     * Runs a scenario.
     *
     * @param sc the scenario
     * @param dataDir the folder of the network files ({@code examples/data/peers})
     * @param rules the dispatching rules
     * @return each train's record, in the scenario's order
     */
    public static Map<String, Record> run(PeerScenario sc, Path dataDir, DispatchingRules rules) {
        Infrastructure infra = NetworkJson.read(dataDir.resolve(sc.networkFile));
        RailwayNetwork net = infra.network();
        double first = Double.POSITIVE_INFINITY;
        for (PeerTrain p : sc.trains) {
            first = Math.min(first, p.departS);
        }
        Simulation sim = new Simulation(1);
        RailModel model = RailModel.create(sim, net);
        model.dispatcher().setRules(rules);
        TrainDynamics td = sim.callAsCurrent(TrainDynamics::getInstance);
        infra.registerTrackFeatures(td);
        Map<String, Record> records = new LinkedHashMap<>();
        Map<Train, Record> byTrain = new IdentityHashMap<>();
        int[] left = {0};
        TrainDispose<Train> dispose = new TrainDispose<Train>(model, "leave").onEnter(t -> {
            if (t instanceof DynTrain) {
                td.removeTrain((DynTrain) t);
            }
            byTrain.get(t).arrivedS = sim.time();
            if (++left[0] == sc.trains.size()) {
                sim.stop();
            }
        });
        for (PeerTrain p : sc.trains) {
            Record rec = new Record(p.name);
            records.put(p.name, rec);
            TrainSource<Train> source = new TrainSource<Train>(model, "from " + p.name, () -> make(model, p))
                    .entry(net.track(p.entryTrack), p.entryOffsetM, p.direction).initialSpeedMps(p.entrySpeedMps)
                    .arrivalTimes(p.departS).onExit(t -> {
                        byTrain.put(t, rec);
                        rec.enteredS = sim.time();
                        if (t instanceof DynTrain) {
                            td.addTrain((DynTrain) t);
                        }
                    });
            // All trains of one instant are on the network before any of them sets its way, as SUMO inserts the
            // vehicles of a step before they move.
            TrainBlock<Train> last = source.connect(new TrainDelay<Train>(model, p.name + " inserted", 0.0));
            String at = p.entryTrack;
            for (PeerTrain.Stop s : p.stops) {
                TrainMoveTo<Train> m = new TrainMoveTo<Train>(model, p.name + " to " + s.track);
                route(m, p, at, s.track, net);
                m.target(net.track(s.track), s.offsetM);
                last = last.connect(m).connect(new TrainDelay<Train>(model, p.name + " at " + s.track, s.dwellS));
                at = s.track;
            }
            TrainMoveTo<Train> end = new TrainMoveTo<Train>(model, p.name + " to the end");
            route(end, p, at, p.endTrack, net);
            if (p.stopsAtEnd) {
                end.target(net.track(p.endTrack), p.endOffsetM);
            } else {
                end.target(net.track(p.endTrack)).finish(TrainMoveTo.Finish.DO_NOT_STOP);
            }
            last.connect(end).connect(dispose);
        }
        sim.scheduleCyclic(Math.floor(first), 1.0, () -> {
            td.calculateSpeeds(sim.time());
            for (Train t : model.trains()) {
                Record rec = byTrain.get(t);
                if (rec == null) {
                    continue;
                }
                String track = t.getTrack().id();
                rec.firstOnS.putIfAbsent(track, sim.time());
                if (t.getSpeed() == 0.0 && t.isWaitingForRoute()) {
                    // Where it stands: the track under its head (a head at a track's very end is on that track).
                    String under = t.getRoute().trackAt(Math.max(0.0, t.getRouteDistance() - 1e-6)).id();
                    rec.waitedS.merge(under, 1.0, Double::sum);
                }
            }
        });
        sim.runUntil(first + 4 * 3600);
        return records;
    }

    /** A given route from one track to another along the peer's tracks, or none (found, then chosen). */
    private static void route(TrainMoveTo<Train> m, PeerTrain p, String from, String to, RailwayNetwork net) {
        if (p.via == null) {
            return;
        }
        int a = p.via.indexOf(from);
        int b = p.via.indexOf(to);
        List<RailwayTrack> tracks = new ArrayList<>();
        for (int i = a; i <= b; i++) {
            tracks.add(net.track(p.via.get(i)));
        }
        m.route(tracks);
    }

    private static Train make(RailModel model, PeerTrain p) {
        if (p.catalogueType != null) {
            return new DynTrain(model, p.name, TrainCatalogue.find(p.catalogueType).orElseThrow(() ->
                    new IllegalArgumentException("no train type '" + p.catalogueType + "' in the catalogue")));
        }
        Train t = new Train(model, p.name, p.lengthM);
        t.setAccelerationMps2(p.accelerationMps2);
        t.setDecelerationMps2(p.decelerationMps2);
        t.setCruiseSpeedMps(p.maxSpeedMps);
        return t;
    }

    /**
     * The order in which the trains first ran onto a track.
     *
     * @param records the records of a run
     * @param track the track
     * @return the trains' names, first first
     */
    public static List<String> orderOn(Map<String, Record> records, String track) {
        List<Record> on = new ArrayList<>();
        for (Record r : records.values()) {
            if (!Double.isNaN(r.firstOnS(track))) {
                on.add(r);
            }
        }
        on.sort((x, y) -> Double.compare(x.firstOnS(track), y.firstOnS(track)));
        List<String> names = new ArrayList<>();
        for (Record r : on) {
            names.add(r.name);
        }
        return names;
    }

    /**
     * The comparison with the peer, as a table: each train's arrival and wait, the peer's and ours.
     *
     * @param sc the scenario
     * @param records our run
     * @return the table's lines
     */
    public static String table(PeerScenario sc, Map<String, Record> records) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "%s (%s %s)%n", sc.id, sc.peer, sc.source));
        b.append(String.format(Locale.ROOT, "  %-7s %10s %8s %-44s | %10s %8s %s%n", "train", "peer: arr", "waited",
                "where", "ours: arr", "waited", "where"));
        for (PeerTrain p : sc.trains) {
            PeerScenario.Expected e = sc.expected.get(p.name);
            Record r = records.get(p.name);
            StringBuilder where = new StringBuilder();
            for (Map.Entry<String, Double> w : r.waitedS.entrySet()) {
                where.append(where.length() == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%s %.0f s", w.getKey(),
                        w.getValue()));
            }
            b.append(String.format(Locale.ROOT, "  %-7s %10.0f %8.0f %-44s | %10.1f %8.0f %s%n", p.name, e.arrivalS,
                    e.waitedS, e.waitedWhere, r.arrivedS, r.waitedS(), where));
        }
        b.append(String.format(Locale.ROOT, "  order onto %s: peer %s, ours %s%n", sc.contested, sc.peerOrder,
                orderOn(records, sc.contested)));
        b.append("  note: ").append(sc.note).append(System.lineSeparator());
        return b.toString();
    }
}
