package org.traindyn.operations;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Punctuality over replications: per station and kind of event, and per train, the mean delay, its
 * percentiles (nearest rank: the smallest delay that at least p % of the events do not exceed), the largest,
 * the shares of events within 1, 3 and 5 minutes, and how much of the mean delay is primary and how much
 * caught; and the propagation of delays: how many seconds per replication each train caught from each other.
 * Events without a planned time, and those a train never reached (a deadlock, the end of the run), are
 * counted apart ({@link Row#missing()}). Immutable.
 */
public final class Punctuality {

    /** The thresholds of the "within" shares, s. */
    public static final double[] WITHIN_S = {60.0, 180.0, 300.0};

    private final int replications;
    private final List<Row> byStation;
    private final List<Row> byTrain;
    private final Map<String, Map<String, Double>> caught;
    private final Map<String, double[]> stationDelays;

    private Punctuality(int replications, List<Row> byStation, List<Row> byTrain, Map<String, Map<String, Double>> caught,
                        Map<String, double[]> stationDelays) {
        this.replications = replications;
        this.byStation = Collections.unmodifiableList(byStation);
        this.byTrain = Collections.unmodifiableList(byTrain);
        this.caught = caught;
        this.stationDelays = stationDelays;
    }

    /** One line of a table: a group of events and its figures. */
    public static final class Row {
        private final String group;
        private final String kind;
        private final double[] delaysS;
        private final double meanPrimaryS;
        private final double meanCaughtS;
        private final int missing;

        Row(String group, String kind, double[] delaysS, double meanPrimaryS, double meanCaughtS, int missing) {
            this.group = group;
            this.kind = kind;
            this.delaysS = delaysS.clone();
            Arrays.sort(this.delaysS);
            this.meanPrimaryS = meanPrimaryS;
            this.meanCaughtS = meanCaughtS;
            this.missing = missing;
        }

        /** @return the station or train */
        public String group() {
            return group;
        }

        /** @return the kind of event (arrival, departure, pass), or "all" */
        public String kind() {
            return kind;
        }

        /** @return the number of events with a delay */
        public int count() {
            return delaysS.length;
        }

        /** @return events with a plan that never happened */
        public int missing() {
            return missing;
        }

        /** @return the mean delay, s (NaN without events) */
        public double meanS() {
            double s = 0.0;
            for (double d : delaysS) {
                s += d;
            }
            return delaysS.length == 0 ? Double.NaN : s / delaysS.length;
        }

        /**
         * A percentile of the delays.
         *
         * @param p the percentage, 0 – 100
         * @return the nearest-rank percentile of the delays, s (NaN without events)
         */
        public double percentileS(double p) {
            if (delaysS.length == 0) {
                return Double.NaN;
            }
            int rank = (int) Math.ceil(p / 100.0 * delaysS.length);
            return delaysS[Math.max(0, Math.min(delaysS.length - 1, rank - 1))];
        }

        /** @return the largest delay, s */
        public double maxS() {
            return delaysS.length == 0 ? Double.NaN : delaysS[delaysS.length - 1];
        }

        /**
         * The share of events within a delay.
         *
         * @param seconds a threshold
         * @return the share of events with a delay of at most that, 0 – 1
         */
        public double shareWithin(double seconds) {
            if (delaysS.length == 0) {
                return Double.NaN;
            }
            int n = 0;
            for (double d : delaysS) {
                if (d <= seconds) {
                    n++;
                }
            }
            return (double) n / delaysS.length;
        }

        /** @return the mean primary part of the delays, s */
        public double meanPrimaryS() {
            return meanPrimaryS;
        }

        /** @return the mean caught part of the delays, s */
        public double meanCaughtS() {
            return meanCaughtS;
        }

        /** @return the delays, sorted, s */
        public double[] delaysS() {
            return delaysS.clone();
        }
    }

    /**
     * Computes the statistics of some replications of one timetable.
     *
     * @param timetable the timetable they ran
     * @param replications the replications
     * @return the statistics
     */
    public static Punctuality of(Timetable timetable, List<Replication> replications) {
        Map<String, Group> stations = new LinkedHashMap<>();
        for (Station s : timetable.infrastructure().stations()) {
            for (TimetableEvent.Kind k : new TimetableEvent.Kind[] {TimetableEvent.Kind.ARRIVAL,
                    TimetableEvent.Kind.DEPARTURE, TimetableEvent.Kind.PASS}) {
                stations.put(s.id() + "\u0000" + k, new Group(s.id(), name(k)));
            }
        }
        Map<String, Group> trains = new LinkedHashMap<>();
        for (TimetableTrain t : timetable.trains()) {
            trains.put(t.id(), new Group(t.id(), "all"));
        }
        Map<String, Map<String, Double>> caught = new TreeMap<>();
        Map<String, List<Double>> arrivals = new LinkedHashMap<>();
        for (Station s : timetable.infrastructure().stations()) {
            arrivals.put(s.id(), new ArrayList<>());
        }
        for (Replication r : replications) {
            for (TimetableEvent e : r.events()) {
                for (Map.Entry<String, Double> c : e.caughtFromS().entrySet()) {
                    caught.computeIfAbsent(c.getKey(), k -> new TreeMap<>()).merge(e.train(),
                            c.getValue() / replications.size(), Double::sum);
                }
                if (Double.isNaN(e.plannedS()) || e.station() == null && e.kind() != TimetableEvent.Kind.EXIT) {
                    continue;
                }
                Group t = trains.get(e.train());
                t.add(e);
                if (e.station() != null) {
                    stations.get(e.station().id() + "\u0000" + e.kind()).add(e);
                    if (e.kind() != TimetableEvent.Kind.DEPARTURE && !Double.isNaN(e.delayS())) {
                        arrivals.get(e.station().id()).add(e.delayS());
                    }
                }
            }
        }
        List<Row> byStation = new ArrayList<>();
        for (Group g : stations.values()) {
            if (g.delays.size() + g.missing > 0) {
                byStation.add(g.row());
            }
        }
        List<Row> byTrain = new ArrayList<>();
        for (Group g : trains.values()) {
            byTrain.add(g.row());
        }
        Map<String, double[]> stationDelays = new LinkedHashMap<>();
        for (Map.Entry<String, List<Double>> a : arrivals.entrySet()) {
            if (!a.getValue().isEmpty()) {
                stationDelays.put(a.getKey(), a.getValue().stream().mapToDouble(Double::doubleValue).sorted().toArray());
            }
        }
        return new Punctuality(replications.size(), byStation, byTrain, caught, stationDelays);
    }

    private static String name(TimetableEvent.Kind k) {
        return k.name().toLowerCase(java.util.Locale.ROOT);
    }

    /** Events collected for one row. */
    private static final class Group {
        final String group;
        final String kind;
        final List<Double> delays = new ArrayList<>();
        double primary;
        double caught;
        int missing;

        Group(String group, String kind) {
            this.group = group;
            this.kind = kind;
        }

        void add(TimetableEvent e) {
            if (Double.isNaN(e.actualS())) {
                missing++;
                return;
            }
            delays.add(e.delayS());
            primary += e.primaryDelayS();
            caught += e.caughtDelayS();
        }

        Row row() {
            double[] d = delays.stream().mapToDouble(Double::doubleValue).toArray();
            int n = Math.max(1, d.length);
            return new Row(group, kind, d, d.length == 0 ? Double.NaN : primary / n, d.length == 0 ? Double.NaN : caught / n,
                    missing);
        }
    }

    /** @return the number of replications */
    public int replications() {
        return replications;
    }

    /** @return per station and kind of event (arrival, departure, pass), stations in network order */
    public List<Row> byStation() {
        return byStation;
    }

    /** @return per train, over all its planned events at stations and its planned exit */
    public List<Row> byTrain() {
        return byTrain;
    }

    /**
     * The propagation of delays: seconds of delay each train caught from each other, per replication.
     *
     * @return from the train that passed it on ("?" where none was seen) to the train that caught it, sorted by id
     */
    public Map<String, Map<String, Double>> caughtFrom() {
        return Collections.unmodifiableMap(caught);
    }

    /**
     * The delays of arrivals and passes at each station, for their distribution.
     *
     * @return station id to sorted delays, s; stations with none left out
     */
    public Map<String, double[]> arrivalDelaysByStation() {
        Map<String, double[]> out = new LinkedHashMap<>();
        for (Map.Entry<String, double[]> e : stationDelays.entrySet()) {
            out.put(e.getKey(), e.getValue().clone());
        }
        return out;
    }
}
