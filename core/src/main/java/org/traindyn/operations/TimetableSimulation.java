package org.traindyn.operations;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.IntConsumer;
import org.traindyn.dispatch.DispatchingRules;

/**
 * Runs a timetable: one replication per seed, each in a simulation of its own (its own clock, random,
 * {@code RailModel} and {@code TrainDynamics}), so that replications can run in parallel threads and the
 * same seed gives the same result. Before any replication every train is run once alone and as planned;
 * its unhindered running times are what splits each delay into its primary part (what the train's own
 * perturbations cause) and the part caught from other trains. The replications are dispatched by the rules of
 * {@link #withDispatching} (first come, first served unless given); the runs alone keep the default. Immutable.
 */
public final class TimetableSimulation {

    /** A caught delay below this is rounding (a train alone and among others differs by milliseconds), s. */
    static final double ROUNDING_S = 0.01;

    private final Timetable timetable;
    /** Per train (by index): the actual time of each event when run alone and as planned, model time s. */
    private final List<double[]> alone;
    private final DispatchingRules dispatching;
    private final boolean atEvents;
    private final boolean closedForm;

    private TimetableSimulation(Timetable timetable) {
        this.timetable = timetable;
        this.dispatching = DispatchingRules.firstComeFirstServed();
        this.atEvents = false;
        this.closedForm = false;
        this.alone = aloneRuns(timetable, false);
    }

    private TimetableSimulation(TimetableSimulation base, DispatchingRules dispatching, boolean atEvents,
                                boolean closedForm) {
        this.timetable = base.timetable;
        // The runs alone are made as the replications will be: in closed form or not.
        this.alone = closedForm == base.closedForm ? base.alone : aloneRuns(base.timetable, closedForm);
        this.dispatching = dispatching;
        this.atEvents = atEvents;
        this.closedForm = closedForm;
    }

    /** Each train's run alone and as planned (see {@link #aloneRun}), one run for the trains that run alike. */
    private static List<double[]> aloneRuns(Timetable timetable, boolean closedForm) {
        List<double[]> alone = new ArrayList<>();
        Map<String, double[]> bySignature = new HashMap<>();
        for (TimetableTrain t : timetable.trains()) {
            // Trains of one type on one path run alike, whenever they run.
            String key = signature(t);
            double[] known = bySignature.get(key);
            if (known == null) {
                known = aloneRun(timetable, t, closedForm);
                bySignature.put(key, known);
            }
            alone.add(known);
        }
        return alone;
    }

    /**
     * Prepares the runs of a timetable: every train is run alone once, as planned.
     *
     * @param timetable the timetable
     * @return the simulation, ready to run replications
     * @throws IllegalStateException if a train cannot run its path even alone (it could never leave the network)
     */
    public static TimetableSimulation of(Timetable timetable) {
        return new TimetableSimulation(timetable);
    }

    /** @return the timetable */
    public Timetable timetable() {
        return timetable;
    }

    /**
     * The same simulation with other dispatching rules: how trains wanting the same single line are ordered (by
     * priorities: the trains' {@link TimetableTrain#priority()}, then their planned times), or route reservation
     * alone. The runs alone are not run again.
     *
     * @param rules the rules of every replication
     * @return the copy
     */
    public TimetableSimulation withDispatching(DispatchingRules rules) {
        Objects.requireNonNull(rules, "rules");
        return rules.equals(dispatching) ? this : new TimetableSimulation(this, rules, atEvents, closedForm);
    }

    /**
     * The same simulation with the trains of every replication supervised at events
     * ({@link org.traindyn.RailModel#superviseAtEvents()}) or every calculation period (the default): a train's
     * authority is then looked at when it must ask for more, rather than every period. The runs alone are not run
     * again (they are the same either way: a train alone is never refused).
     *
     * @param supervisionAtEvents true to supervise at events
     * @return the copy
     */
    public TimetableSimulation withSupervisionAtEvents(boolean supervisionAtEvents) {
        return supervisionAtEvents == atEvents ? this
                : new TimetableSimulation(this, dispatching, supervisionAtEvents, closedForm);
    }

    /**
     * The same simulation with the trains' motion planned in closed form
     * ({@link org.traindyn.TrainDynamics#setClosedForm}) or with the classical Runge–Kutta method every calculation
     * period (the default). In closed form each piece of a train's motion is planned to its natural end; supervised
     * at events as well, a calculation then leaves a train alone until something it was planned from changes. The
     * runs alone are made again the same way.
     *
     * @param inClosedForm true to plan in closed form
     * @return the copy
     */
    public TimetableSimulation withClosedForm(boolean inClosedForm) {
        return inClosedForm == closedForm ? this : new TimetableSimulation(this, dispatching, atEvents, inClosedForm);
    }

    /** @return true if the replications' trains are planned in closed form */
    public boolean plansInClosedForm() {
        return closedForm;
    }

    /** @return true if the replications' trains are supervised at events */
    public boolean supervisesAtEvents() {
        return atEvents;
    }

    /** @return the dispatching rules of the replications */
    public DispatchingRules dispatching() {
        return dispatching;
    }

    private static String signature(TimetableTrain t) {
        StringBuilder b = new StringBuilder();
        b.append(t.type()).append('|').append(t.characteristics().name()).append('|').append(t.entry()).append('|')
                .append(t.entrySpeedMps()).append('|').append(t.exit() == null ? "-" : t.exit().id())
                .append('|').append(t.characteristics().speedLimitTag()).append('|').append(t.entryBody())
                .append('|').append(t.traction());
        for (TimetablePoint p : t.points()) {
            b.append('|').append(p.station().id()).append('/').append(p.platform().id()).append('/').append(p.stops());
        }
        for (List<?> leg : t.legs()) {
            b.append('|').append(leg);
        }
        // No times: only the running times between a departure and the next events are used, and they do not
        // depend on when the train runs.
        return b.toString();
    }

    /** Runs a train alone and as planned; returns its events' times relative to its planned entry. */
    private static double[] aloneRun(Timetable timetable, TimetableTrain t, boolean closedForm) {
        TimetableRun.Outcome o = TimetableRun.run(timetable.withTrains(List.of(t), false),
                DispatchingRules.firstComeFirstServed(), false, closedForm, 0L, false, false);
        TimetableRun.RawTrain r = o.trains.get(0);
        if (!r.finished()) {
            throw new IllegalStateException(String.format(Locale.ROOT, "%s cannot run its path even alone on the"
                    + " network: %s", t, o.deadlock != null ? o.deadlock
                        : o.cannotObey != null ? o.cannotObey : o.failure != null ? o.failure
                    : "it had not left by the end of the run, "
                    + TimetableRunText.clock(o.endS)));
        }
        double[] times = new double[r.events.size()];
        for (int i = 0; i < times.length; i++) {
            times[i] = r.events.get(i).actualS - t.plannedEntryS();
        }
        return times;
    }

    /**
     * The times of a train's events had it run alone and as planned (its unhindered running times, its
     * planned departures and minimum dwells).
     *
     * @param trainIndex its index in the timetable
     * @return model time s of each of its events, in running order
     */
    public double[] unhinderedPlanS(int trainIndex) {
        TimetableTrain t = timetable.trains().get(trainIndex);
        return expected(trainIndex, new TimetableRun.RawTrain(t, 0.0, new double[t.points().size()]));
    }

    /**
     * Runs one replication.
     *
     * @param seed its seed: the perturbations drawn and the simulation's random
     * @param perturbed false to run the timetable as planned, without primary delays
     * @param sampleTrajectories whether to keep the trains' trajectories
     * @return what happened
     */
    public Replication run(long seed, boolean perturbed, boolean sampleTrajectories) {
        long t0 = System.nanoTime();
        TimetableRun.Outcome o = TimetableRun.run(timetable, dispatching, atEvents, closedForm, seed, perturbed,
                sampleTrajectories);
        List<TrainLog> logs = new ArrayList<>();
        for (int i = 0; i < o.trains.size(); i++) {
            logs.add(log(i, o.trains.get(i)));
        }
        return new Replication(seed, logs, o.deadlock, o.cannotObey, o.failure, o.endS,
                (System.nanoTime() - t0) / 1e9);
    }

    /**
     * Runs replications with seeds {@code firstSeed, firstSeed + 1, …} in parallel threads, one simulation each.
     *
     * @param firstSeed the seed of the first
     * @param count how many, &gt;= 1
     * @param threads how many threads, &gt;= 1
     * @param trajectoriesOfFirst whether the first replication keeps the trains' trajectories
     * @param progress told the number of replications done each time one ends (from the worker threads)
     * @return the replications, in seed order
     * @throws ReplicationException if a replication stopped with an error (the first in seed order)
     */
    public List<Replication> replicate(long firstSeed, int count, int threads, boolean trajectoriesOfFirst,
                                       IntConsumer progress) {
        if (count < 1 || threads < 1) {
            throw new IllegalArgumentException("replications and threads must be >= 1, were " + count + " and " + threads);
        }
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(threads, count), r -> {
            Thread th = new Thread(r, "traindyn-replication");
            th.setDaemon(true);
            return th;
        });
        AtomicInteger done = new AtomicInteger();
        try {
            List<Future<Replication>> futures = new ArrayList<>();
            for (int i = 0; i < count; i++) {
                long seed = firstSeed + i;
                boolean traj = trajectoriesOfFirst && i == 0;
                futures.add(pool.submit(() -> {
                    Replication r;
                    try {
                        r = run(seed, true, traj);
                    } catch (RuntimeException e) {
                        throw new ReplicationException(seed, e);
                    }
                    progress.accept(done.incrementAndGet());
                    return r;
                }));
            }
            List<Replication> out = new ArrayList<>();
            for (Future<Replication> f : futures) {
                out.add(f.get());
            }
            return out;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while running replications", e);
        } catch (ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException) {
                throw (RuntimeException) c;
            }
            throw new IllegalStateException(c);
        } finally {
            pool.shutdownNow();
        }
    }

    /** Turns a raw record into events with plan, actual, primary and caught delay, and places on the line. */
    private TrainLog log(int index, TimetableRun.RawTrain raw) {
        TimetableTrain spec = raw.spec;
        double[] unhindered = expected(index, raw);
        List<TimetableRun.RawEvent> evs = raw.events;
        double[][] anchors = anchors(spec, evs);
        List<TimetableEvent> out = new ArrayList<>();
        double caughtBefore = 0.0;
        Map<String, Double> hindered = new TreeMap<>();
        for (int i = 0; i < evs.size(); i++) {
            TimetableRun.RawEvent e = evs.get(i);
            for (Map.Entry<String, Double> h : e.hinderedS.entrySet()) {
                hindered.merge(h.getKey(), h.getValue(), Double::sum);
            }
            TimetablePoint p = e.point >= 0 ? spec.points().get(e.point) : null;
            TimetableEvent ev0 = new TimetableEvent(spec.id(), e.kind, p == null ? null : p.station(),
                    p == null ? null : p.platform(), e.plannedS, e.actualS, unhindered[i], e.journeyM,
                    chainage(anchors, e.journeyM), e.speedMps, Map.of());
            double caught = ev0.caughtDelayS();
            Map<String, Double> from = new LinkedHashMap<>();
            if (!Double.isNaN(caught)) {
                double grew = caught - caughtBefore;
                if (grew > ROUNDING_S) {
                    double total = 0.0;
                    for (double s : hindered.values()) {
                        total += s;
                    }
                    if (total > 0.0) {
                        for (Map.Entry<String, Double> h : hindered.entrySet()) {
                            from.put(h.getKey(), grew * h.getValue() / total);
                        }
                    } else {
                        from.put("?", grew);
                    }
                }
                caughtBefore = caught;
                hindered.clear();
            }
            out.add(from.isEmpty() ? ev0 : new TimetableEvent(spec.id(), e.kind, ev0.station(), ev0.platform(),
                    e.plannedS, e.actualS, unhindered[i], e.journeyM, ev0.chainageM(), e.speedMps, from));
        }
        double[][] samples = new double[raw.samples.size()][];
        for (int i = 0; i < samples.length; i++) {
            double[] s = raw.samples.get(i);
            samples[i] = new double[] {s[0], s[1], chainage(anchors, s[1]), s[2], s[3], s[4]};
        }
        return new TrainLog(spec, raw.entryDelayS, out, samples, raw.sampleTracks, raw.sampleModes,
                raw.sampleTraction);
    }

    /**
     * When each event would have happened had the train been alone with its own primary delays: its entry
     * delayed, its unhindered running times between, its departures at the planned time or after its minimum
     * dwell and dwell extension.
     */
    private double[] expected(int index, TimetableRun.RawTrain raw) {
        TimetableTrain spec = raw.spec;
        double[] rel = alone.get(index);
        double[] out = new double[rel.length];
        double segment = spec.plannedEntryS() + raw.entryDelayS;
        double segmentAlone = rel[0];
        double arrival = Double.NaN;
        for (int i = 0; i < out.length; i++) {
            TimetableRun.RawEvent e = raw.events.get(i);
            switch (e.kind) {
                case ENTRY:
                    out[i] = segment;
                    break;
                case DEPARTURE: {
                    TimetablePoint p = spec.points().get(e.point);
                    out[i] = Math.max(p.plannedDepartureS(), arrival + p.minDwellS() + raw.dwellExtensionS[e.point]);
                    segment = out[i];
                    segmentAlone = rel[i];
                    break;
                }
                default:
                    out[i] = segment + rel[i] - segmentAlone;
                    if (e.kind == TimetableEvent.Kind.ARRIVAL) {
                        arrival = out[i];
                    }
            }
        }
        return out;
    }

    /** The (journey distance, chainage) of each station the train was recorded at, in running order. */
    private static double[][] anchors(TimetableTrain spec, List<TimetableRun.RawEvent> evs) {
        List<double[]> a = new ArrayList<>();
        for (TimetableRun.RawEvent e : evs) {
            if (e.point >= 0 && !Double.isNaN(e.journeyM)
                    && (a.isEmpty() || e.journeyM > a.get(a.size() - 1)[0] + 1e-6)) {
                a.add(new double[] {e.journeyM, spec.points().get(e.point).station().chainageM()});
            }
        }
        return a.toArray(new double[0][]);
    }

    /** The place on the line of a journey distance: between stations by distance run, beyond them at 1 m per m. */
    static double chainage(double[][] anchors, double journeyM) {
        if (Double.isNaN(journeyM) || anchors.length == 0) {
            return journeyM;
        }
        double slope = 1.0;
        if (anchors.length > 1) {
            double[] f = anchors[0];
            double[] l = anchors[anchors.length - 1];
            slope = l[1] >= f[1] ? 1.0 : -1.0;
        }
        if (journeyM <= anchors[0][0]) {
            return anchors[0][1] + slope * (journeyM - anchors[0][0]);
        }
        for (int i = 1; i < anchors.length; i++) {
            if (journeyM <= anchors[i][0]) {
                double[] a = anchors[i - 1];
                double[] b = anchors[i];
                return a[1] + (b[1] - a[1]) * (journeyM - a[0]) / (b[0] - a[0]);
            }
        }
        double[] l = anchors[anchors.length - 1];
        return l[1] + slope * (journeyM - l[0]);
    }
}
