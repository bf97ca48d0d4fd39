package org.traindyn.spark;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.traindyn.operations.Platform;
import org.traindyn.operations.Replication;
import org.traindyn.operations.Station;
import org.traindyn.operations.Timetable;
import org.traindyn.operations.TimetableEvent;
import org.traindyn.operations.TimetableTrain;
import org.traindyn.operations.TrainLog;

/**
 * A replication as plain values and back: on the executor every value of a {@link Replication} goes into a
 * {@link ReplicationRecord} (doubles as they are, stations, platforms and trains by id); on the driver the record
 * becomes the same replication again against the driver's own timetable, so that the library's statistics and
 * outputs read exactly what a run on one machine gives them.
 */
final class ReplicationRecords {

    private ReplicationRecords() {
    }

    /**
     * The record of a replication.
     *
     * @param index its place among the replications, 0 for the first
     * @param r the replication
     * @return its record
     */
    static ReplicationRecord of(int index, Replication r) {
        ReplicationRecord rec = new ReplicationRecord();
        rec.setIndex(index);
        rec.setSeed(r.seed());
        rec.setDeadlock(r.deadlock());
        rec.setCannotObey(r.cannotObey());
        rec.setFailure(r.failure());
        rec.setEndS(r.endS());
        rec.setRunTimeS(r.runTimeS());
        List<TrainRecord> trains = new ArrayList<>();
        for (TrainLog t : r.trains()) {
            trains.add(train(t));
        }
        rec.setTrains(trains);
        return rec;
    }

    /**
     * The record of a replication that could not run (an exception in its task).
     *
     * @param index its place
     * @param seed its seed
     * @param e what stopped it
     * @return its record, with {@link ReplicationRecord#getError()} set as {@code traindyn simulate} words it
     */
    static ReplicationRecord failed(int index, long seed, RuntimeException e) {
        ReplicationRecord rec = new ReplicationRecord();
        rec.setIndex(index);
        rec.setSeed(seed);
        rec.setError("the replication with seed " + seed + " stopped: " + e.getMessage());
        rec.setTrains(List.of());
        return rec;
    }

    private static TrainRecord train(TrainLog t) {
        TrainRecord rec = new TrainRecord();
        rec.setTrain(t.train().id());
        rec.setEntryDelayS(t.entryDelayS());
        List<EventRecord> events = new ArrayList<>();
        for (TimetableEvent e : t.events()) {
            EventRecord er = new EventRecord();
            er.setKind(e.kind().name());
            er.setStation(e.station() == null ? null : e.station().id());
            er.setPlatform(e.platform() == null ? null : e.platform().id());
            er.setPlannedS(e.plannedS());
            er.setActualS(e.actualS());
            er.setUnhinderedS(e.unhinderedS());
            er.setJourneyM(e.journeyM());
            er.setChainageM(e.chainageM());
            er.setSpeedMps(e.speedMps());
            er.setCaughtFromS(new LinkedHashMap<>(e.caughtFromS()));
            events.add(er);
        }
        rec.setEvents(events);
        int n = t.sampleCount();
        double[] samples = new double[6 * n];
        List<String> tracks = new ArrayList<>(n);
        List<String> modes = new ArrayList<>(n);
        List<String> traction = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            System.arraycopy(t.sample(i), 0, samples, 6 * i, 6);
            tracks.add(t.sampleTrack(i));
            modes.add(t.sampleMode(i));
            traction.add(t.sampleTraction(i));
        }
        rec.setSamples(samples);
        rec.setSampleTracks(tracks);
        rec.setSampleModes(modes);
        rec.setSampleTraction(traction);
        return rec;
    }

    /**
     * The replication of a record, against the timetable it ran.
     *
     * @param rec a record of a replication that ran ({@link ReplicationRecord#getError()} null)
     * @param timetable the driver's timetable
     * @return the replication
     * @throws IllegalStateException if the record does not fit the timetable (another timetable's)
     */
    static Replication replication(ReplicationRecord rec, Timetable timetable) {
        List<TimetableTrain> specs = timetable.trains();
        List<TrainRecord> trains = rec.getTrains();
        if (trains.size() != specs.size()) {
            throw new IllegalStateException("the replication with seed " + rec.getSeed() + " has " + trains.size()
                    + " trains, the timetable " + specs.size());
        }
        List<TrainLog> logs = new ArrayList<>();
        for (int i = 0; i < specs.size(); i++) {
            logs.add(log(trains.get(i), specs.get(i), timetable));
        }
        return Replication.of(rec.getSeed(), logs, rec.getDeadlock(), rec.getCannotObey(), rec.getFailure(),
                rec.getEndS(), rec.getRunTimeS());
    }

    private static TrainLog log(TrainRecord rec, TimetableTrain spec, Timetable timetable) {
        if (!spec.id().equals(rec.getTrain())) {
            throw new IllegalStateException("train " + rec.getTrain() + " in a record where the timetable has "
                    + spec.id());
        }
        List<TimetableEvent> events = new ArrayList<>();
        for (EventRecord e : rec.getEvents()) {
            Station station = e.getStation() == null ? null : timetable.infrastructure().station(e.getStation())
                    .orElseThrow(() -> new IllegalStateException("no station " + e.getStation() + " in the network"));
            Platform platform = e.getPlatform() == null || station == null ? null : station.platform(e.getPlatform())
                    .orElseThrow(() -> new IllegalStateException("no platform " + e.getPlatform() + " at " + station));
            Map<String, Double> caught = e.getCaughtFromS() == null ? Map.of() : e.getCaughtFromS();
            events.add(TimetableEvent.of(spec.id(), TimetableEvent.Kind.valueOf(e.getKind()), station, platform,
                    e.getPlannedS(), e.getActualS(), e.getUnhinderedS(), e.getJourneyM(), e.getChainageM(),
                    e.getSpeedMps(), caught));
        }
        double[] flat = rec.getSamples() == null ? new double[0] : rec.getSamples();
        double[][] samples = new double[flat.length / 6][];
        for (int i = 0; i < samples.length; i++) {
            samples[i] = java.util.Arrays.copyOfRange(flat, 6 * i, 6 * i + 6);
        }
        return TrainLog.of(spec, rec.getEntryDelayS(), events, samples, orEmpty(rec.getSampleTracks()),
                orEmpty(rec.getSampleModes()), orEmpty(rec.getSampleTraction()));
    }

    private static List<String> orEmpty(List<String> l) {
        return l == null ? List.of() : l;
    }
}
