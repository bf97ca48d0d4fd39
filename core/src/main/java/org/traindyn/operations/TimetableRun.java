package org.traindyn.operations;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import org.apache.commons.math3.random.MersenneTwister;
import org.apache.commons.math3.random.RandomGenerator;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.Train;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainBlock;
import org.traindyn.blocks.TrainDelay;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.dispatch.DeadlockException;
import org.traindyn.dispatch.DispatchedTrain;
import org.traindyn.dispatch.DispatchingRules;
import org.traindyn.host.TrainCannotObeyException;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackPosition;
import org.traindyn.network.TrackRoute;

/**
 * One run of a timetable: one {@link Simulation} with its own {@link RailModel} and {@link TrainDynamics},
 * trains fed to {@link TrainSource}s at their entry times and moved stop by stop with {@link TrainMoveTo}
 * and {@link TrainDelay} blocks, and the recorder that watches them at every calculation: events with
 * plan and actual, trajectory samples, and which trains each train waited for. The run is dispatched by the rules
 * given, each train with its priority and, as its planned time, that of the next point of its path ahead.
 */
final class TimetableRun {

    /** A stop position is taken as passed when the head is within this of it, m. */
    private static final double EPS_M = 1e-6;

    /** What the recorder keeps of one event while the run goes on. */
    static final class RawEvent {
        final TimetableEvent.Kind kind;
        /** Index of the timetable point, -1 for entry and exit. */
        final int point;
        final double plannedS;
        double actualS = Double.NaN;
        double journeyM = Double.NaN;
        double speedMps = Double.NaN;
        /** Seconds this train waited for routes (or its entry place) held by each other train since the last event. */
        final TreeMap<String, Double> hinderedS = new TreeMap<>();

        RawEvent(TimetableEvent.Kind kind, int point, double plannedS) {
            this.kind = kind;
            this.point = point;
            this.plannedS = plannedS;
        }
    }

    /** What the recorder keeps of one train. */
    static final class RawTrain {
        final TimetableTrain spec;
        final List<RawEvent> events = new ArrayList<>();
        final double entryDelayS;
        final double[] dwellExtensionS;
        final List<double[]> samples = new ArrayList<>();
        final List<String> sampleTracks = new ArrayList<>();
        final List<String> sampleModes = new ArrayList<>();
        final List<String> sampleTraction = new ArrayList<>();

        RawTrain(TimetableTrain spec, double entryDelayS, double[] dwellExtensionS) {
            this.spec = spec;
            this.entryDelayS = entryDelayS;
            this.dwellExtensionS = dwellExtensionS;
            events.add(new RawEvent(TimetableEvent.Kind.ENTRY, -1, spec.plannedEntryS()));
            List<TimetablePoint> pts = spec.points();
            for (int i = 0; i < pts.size(); i++) {
                TimetablePoint p = pts.get(i);
                if (!p.stops()) {
                    events.add(new RawEvent(TimetableEvent.Kind.PASS, i, p.plannedArrivalS()));
                } else {
                    events.add(new RawEvent(TimetableEvent.Kind.ARRIVAL, i, p.plannedArrivalS()));
                    if (i < pts.size() - 1 || spec.exit() != null) {
                        events.add(new RawEvent(TimetableEvent.Kind.DEPARTURE, i, p.plannedDepartureS()));
                    }
                }
            }
            events.add(new RawEvent(TimetableEvent.Kind.EXIT, -1, spec.plannedExitS()));
        }

        /** @return true once it has left the network */
        boolean finished() {
            return !Double.isNaN(events.get(events.size() - 1).actualS);
        }
    }

    /** What a run leaves behind. */
    static final class Outcome {
        final List<RawTrain> trains;
        final String deadlock;
        /** A train the physics did not let do what it was told ({@link TrainCannotObeyException}), or null. */
        final String cannotObey;
        final String failure;
        final double endS;

        Outcome(List<RawTrain> trains, String deadlock, String cannotObey, String failure, double endS) {
            this.trains = trains;
            this.deadlock = deadlock;
            this.cannotObey = cannotObey;
            this.failure = failure;
            this.endS = endS;
        }
    }

    private final Timetable timetable;
    private final Simulation sim;
    private final RailModel model;
    private final TrainDynamics dynamics;
    private final List<Runner> runners = new ArrayList<>();
    private final Map<Train, Runner> byTrain = new IdentityHashMap<>();
    private final TrainDispose<DynTrain> dispose;
    private final boolean sampleTrajectories;
    private String deadlock;
    private int finished;
    private long ticks;

    private TimetableRun(Timetable timetable, DispatchingRules rules, long seed, boolean perturbed,
                         boolean sampleTrajectories) {
        this.timetable = timetable;
        this.sampleTrajectories = sampleTrajectories;
        this.sim = new Simulation(seed);
        this.model = RailModel.create(sim, timetable.infrastructure().network());
        model.dispatcher().setRules(rules);
        this.dynamics = sim.callAsCurrent(TrainDynamics::getInstance);
        timetable.infrastructure().registerTrackFeatures(dynamics);
        model.onDeadlock(d -> {
            // A timetable the interlocking cannot run (first come, first served) is a result, not a crash.
            deadlock = new DeadlockException(d).getMessage();
            sim.stop();
        });
        this.dispose = new TrainDispose<DynTrain>(model, "leave the network");
        double[][] draws = draws(timetable, seed, perturbed);
        Map<String, TrainSource<DynTrain>> sources = new LinkedHashMap<>();
        List<TimetableTrain> trains = timetable.trains();
        for (int i = 0; i < trains.size(); i++) {
            TimetableTrain spec = trains.get(i);
            double[] d = draws[i];
            double[] dwell = new double[spec.points().size()];
            System.arraycopy(d, 1, dwell, 0, dwell.length);
            Runner r = new Runner(new RawTrain(spec, d[0], dwell));
            runners.add(r);
            TrackPosition e = spec.entry();
            List<RailwayTrack> body = spec.entryBody();
            String key = e.track().id() + "|" + e.offsetM() + "|" + e.direction() + "|" + spec.entrySpeedMps()
                    + (body.size() > 1 ? "|" + body : "");
            TrainSource<DynTrain> source = sources.computeIfAbsent(key, k -> {
                TrainSource<DynTrain> s = new TrainSource<DynTrain>(model, "entry " + k, () -> {
                    throw new IllegalStateException("timetable trains are fed to their source, never made by it");
                }).initialSpeedMps(spec.entrySpeedMps());
                if (body.size() > 1) {
                    TrackRoute under = model.network().route(body);
                    s.entry(under.withMarks(0.0, under.lastLeg().distanceAt(e.offsetM())));
                } else {
                    s.entry(e.track(), e.offsetM(), e.direction());
                }
                s.onExit(t -> byTrain.get(t).entered());
                s.connect(new Router());
                return s;
            });
            r.source = source;
            sim.scheduleAt(spec.plannedEntryS() + d[0], r::scheduledEntry);
        }
    }

    /**
     * The primary delays of one replication, drawn before the run in the order of the file (each train's
     * entry, then its stops), so that the same seed gives the same draws whatever happens in the run.
     *
     * @return per train: {entry delay, dwell extension at each point}, s
     */
    static double[][] draws(Timetable tt, long seed, boolean perturbed) {
        RandomGenerator random = new MersenneTwister(seed);
        Perturbation entry = perturbed ? tt.entryDelay() : null;
        Perturbation dwell = perturbed ? tt.dwellExtension() : null;
        DelayDistribution.Sampler entrySampler = entry == null ? null : entry.distribution().sampler(random);
        DelayDistribution.Sampler dwellSampler = dwell == null ? null : dwell.distribution().sampler(random);
        double[][] out = new double[tt.trains().size()][];
        for (int i = 0; i < out.length; i++) {
            TimetableTrain t = tt.trains().get(i);
            double[] d = new double[1 + t.points().size()];
            d[0] = perturbed ? t.extraEntryDelayS() : 0.0;
            if (entry != null && entry.appliesTo(t.type(), null) && random.nextDouble() < entry.share()) {
                d[0] += entrySampler.sampleS();
            }
            for (int j = 0; j < t.points().size(); j++) {
                TimetablePoint p = t.points().get(j);
                d[1 + j] = perturbed ? p.extraDwellS() : 0.0;
                if (p.stops() && dwell != null && dwell.appliesTo(t.type(), p.station().id())
                        && random.nextDouble() < dwell.share()) {
                    d[1 + j] += dwellSampler.sampleS();
                }
            }
            out[i] = d;
        }
        return out;
    }

    /**
     * Runs a timetable once, first come, first served.
     *
     * @param timetable the timetable
     * @param seed the replication's seed (its perturbations and its simulation's random)
     * @param perturbed false to run it as planned, without any primary delay
     * @param sampleTrajectories whether to keep trajectory samples
     * @return what happened
     */
    static Outcome run(Timetable timetable, long seed, boolean perturbed, boolean sampleTrajectories) {
        return run(timetable, DispatchingRules.firstComeFirstServed(), seed, perturbed, sampleTrajectories);
    }

    /**
     * Runs a timetable once.
     *
     * @param timetable the timetable
     * @param rules the dispatching rules
     * @param seed the replication's seed (its perturbations and its simulation's random)
     * @param perturbed false to run it as planned, without any primary delay
     * @param sampleTrajectories whether to keep trajectory samples
     * @return what happened
     */
    static Outcome run(Timetable timetable, DispatchingRules rules, long seed, boolean perturbed,
                       boolean sampleTrajectories) {
        return run(timetable, rules, false, false, seed, perturbed, sampleTrajectories);
    }

    /**
     * Runs a timetable once.
     *
     * @param timetable the timetable
     * @param rules the dispatching rules
     * @param atEvents true to supervise the trains at events ({@link RailModel#superviseAtEvents()})
     * @param closedForm true to plan the trains' motion in closed form ({@link TrainDynamics#setClosedForm})
     * @param seed the replication's seed (its perturbations and its simulation's random)
     * @param perturbed false to run it as planned, without any primary delay
     * @param sampleTrajectories whether to keep trajectory samples
     * @return what happened
     */
    static Outcome run(Timetable timetable, DispatchingRules rules, boolean atEvents, boolean closedForm, long seed,
                       boolean perturbed, boolean sampleTrajectories) {
        TimetableRun r = new TimetableRun(timetable, rules, seed, perturbed, sampleTrajectories);
        if (atEvents) {
            r.model.superviseAtEvents();
        }
        if (closedForm) {
            r.dynamics.setClosedForm(true);
        }
        return r.go();
    }

    private Outcome go() {
        double period = timetable.calculationPeriodS();
        long every = Math.max(1, Math.round(timetable.trajectoryPeriodS() / period));
        double first = Double.POSITIVE_INFINITY;
        for (TimetableTrain t : timetable.trains()) {
            first = Math.min(first, t.plannedEntryS());
        }
        // The calculations start with the first planned entry: before it nothing moves.
        double start = Math.max(0.0, Math.floor(first / period) * period);
        sim.scheduleCyclic(start, period, () -> {
            boolean sample = sampleTrajectories && ticks % every == 0;
            ticks++;
            for (int i = 0; i < runners.size(); i++) {
                runners.get(i).observe(sample);
            }
            dynamics.calculateSpeeds(sim.time());
        });
        String failure = null;
        String cannotObey = null;
        if (!runners.isEmpty()) {
            try {
                sim.runUntil(timetable.endS());
            } catch (TrainCannotObeyException e) {
                // A train the physics does not let do what it is told (a stall, brakes weaker than the fall): a
                // result of the timetable on this network, counted apart like a deadlock.
                cannotObey = e.getMessage();
            } catch (RuntimeException e) {
                // The simulation refused to go on (a collision it reports, a train that cannot start): the day
                // stops there, as with a deadlock, and says why; what happened until then is kept.
                Throwable cause = e.getCause();
                while (cause != null && !(cause instanceof TrainCannotObeyException)) {
                    cause = cause.getCause();
                }
                if (cause != null) {
                    cannotObey = cause.getMessage();
                } else {
                    failure = e.getMessage() == null ? e.toString() : e.getMessage().replaceAll("\\s*\\R\\s*", " ");
                }
            }
        }
        List<RawTrain> out = new ArrayList<>();
        for (Runner r : runners) {
            out.add(r.raw);
        }
        return new Outcome(out, deadlock, cannotObey, failure, sim.time());
    }

    /** Hands each train entering from a shared source to its own chain of blocks. */
    private final class Router extends TrainBlock<DynTrain> {
        Router() {
            super(model, "timetable");
        }

        @Override
        public void take(DynTrain train) {
            byTrain.get(train).firstBlock().take(train);
        }
    }

    /** One train's blocks, callbacks and recorder. */
    private final class Runner {
        final RawTrain raw;
        final TimetableTrain spec;
        TrainSource<DynTrain> source;
        DynTrain train;
        int next;
        boolean scheduled;
        // the journey distance: J = base + (route distance − mark) on the route seen last
        TrackRoute knownRoute;
        double base;
        double mark;
        double pendingBase = Double.NaN;
        // the last observation
        double lastT = Double.NaN;
        double lastJ;
        double lastV;
        // passes ahead on the present move: {journey distance, event index}
        final List<double[]> passes = new ArrayList<>();
        int legIndex;
        // departure under way: the event index, the move's start and where it stood
        int departureEvent = -1;
        double moveStartS;
        double standingJ;
        double arrivalS;
        // the traction mode driven with, for a train with several
        String tractionMode;
        // the planned time dispatching was told last (NaN: not yet)
        double toldPlannedS = Double.NaN;

        Runner(RawTrain raw) {
            this.raw = raw;
            this.spec = raw.spec;
        }

        void scheduledEntry() {
            train = new DynTrain(model, spec.id(), spec.characteristics());
            byTrain.put(train, this);
            scheduled = true;
            source.take(train);
        }

        void entered() {
            dynamics.addTrain(train);
            knownRoute = train.getRoute();
            base = 0.0;
            mark = train.getRouteDistance();
            record(0);
            tellDispatching();
        }

        /**
         * Tells dispatching the train's priority and its planned time at the next point of its path ahead (a pass,
         * the stop its move runs to, or its exit: where not planned, its departure from its last point), which
         * orders trains of equal priority by the timetable.
         */
        void tellDispatching() {
            double planned = Double.NaN;
            for (int e = next; e < raw.events.size(); e++) {
                RawEvent ev = raw.events.get(e);
                if (ev.kind == TimetableEvent.Kind.PASS || ev.kind == TimetableEvent.Kind.ARRIVAL) {
                    planned = ev.plannedS;
                    break;
                }
                if (ev.kind == TimetableEvent.Kind.EXIT) {
                    planned = ev.plannedS;
                    for (int b = e - 1; Double.isNaN(planned) && b >= 0; b--) {
                        planned = raw.events.get(b).plannedS;
                    }
                    break;
                }
            }
            if (planned != toldPlannedS) {
                toldPlannedS = planned;
                model.dispatcher().setPriority(train, spec.priority(), planned);
            }
        }

        TrainBlock<DynTrain> firstBlock() {
            List<TimetablePoint> pts = spec.points();
            TrainBlock<DynTrain> head = null;
            TrainBlock<DynTrain> tail = null;
            int leg = 0;
            boolean passes = false;
            for (int i = 0; i < pts.size(); i++) {
                TimetablePoint p = pts.get(i);
                if (!p.stops()) {
                    passes = true;
                    continue;
                }
                int pointIndex = i;
                boolean last = i == pts.size() - 1 && spec.exit() == null;
                TrainMoveTo<DynTrain> move = new TrainMoveTo<DynTrain>(model, spec.id() + " to " + p.station().id())
                        .target(p.platform().track(), p.stopOffsetM())
                        .onEnter(t -> moveStarting()).onArrival(t -> arrived(pointIndex, last));
                way(move, leg, passes);
                passes = false;
                leg++;
                tail = link(head == null ? null : tail, move);
                head = head == null ? move : head;
                if (last) {
                    move.connect(dispose);
                    return head;
                }
                TrainDelay<DynTrain> dwell = new TrainDelay<DynTrain>(model, spec.id() + " at " + p.station().id(),
                        t -> holdS(pointIndex));
                tail = link(tail, dwell);
            }
            TrainMoveTo<DynTrain> out = new TrainMoveTo<DynTrain>(model, spec.id() + " to the exit")
                    .target(spec.exit()).finish(TrainMoveTo.Finish.DO_NOT_STOP)
                    .onEnter(t -> moveStarting()).onArrival(t -> exited());
            way(out, leg, passes);
            link(head == null ? null : tail, out);
            out.connect(dispose);
            return head == null ? out : head;
        }

        /**
         * The way of a move: with passes on it, the tracks found when the timetable was read (the passes' platforms
         * are on them); without, found as the move begins (the same tracks), so that dispatching may give the train
         * another track of a passing place on the way, one free or meant for trains running through.
         */
        private void way(TrainMoveTo<DynTrain> move, int leg, boolean passes) {
            if (passes) {
                move.route(spec.legs().get(leg));
            }
        }

        private TrainBlock<DynTrain> link(TrainBlock<DynTrain> previous, TrainBlock<DynTrain> block) {
            if (previous != null) {
                previous.connect(block);
            }
            return block;
        }

        /** How long the train stands: until its planned departure, and at least its minimum dwell and extension. */
        double holdS(int point) {
            TimetablePoint p = spec.points().get(point);
            double now = sim.time();
            return Math.max(p.plannedDepartureS() - now, p.minDwellS() + raw.dwellExtensionS[point]);
        }

        /** A move is about to start: the journey goes on from where the head is on the route it leaves. */
        void moveStarting() {
            pendingBase = journeyM();
            if (next < raw.events.size() && raw.events.get(next).kind == TimetableEvent.Kind.DEPARTURE) {
                departureEvent = next;
                moveStartS = sim.time();
                standingJ = pendingBase;
            }
            tellDispatching();
        }

        /** The head's distance since the entry, m, continuous over the moves. */
        double journeyM() {
            TrackRoute r = train.getRoute();
            if (r == null) {
                return lastJ;
            }
            if (r != knownRoute) {
                base = pendingBase;
                mark = r.startDistanceM();
                knownRoute = r;
                passesAhead(r);
            }
            return base + train.getRouteDistance() - mark;
        }

        /** The passes of the move just begun, with their journey distances on its route. */
        private void passesAhead(TrackRoute r) {
            passes.clear();
            for (int e = next; e < raw.events.size(); e++) {
                RawEvent ev = raw.events.get(e);
                if (ev.kind == TimetableEvent.Kind.ARRIVAL || ev.kind == TimetableEvent.Kind.EXIT) {
                    break;
                }
                if (ev.kind == TimetableEvent.Kind.PASS) {
                    TimetablePoint p = spec.points().get(ev.point);
                    double d = distanceAhead(r, p.platform().track(), p.stopOffsetM());
                    passes.add(new double[] {base + d - mark, e});
                }
            }
        }

        private double distanceAhead(TrackRoute r, RailwayTrack track, double offsetM) {
            for (TrackRoute.Leg l : r.legs()) {
                if (l.track() == track && l.distanceAt(offsetM) >= r.startDistanceM() - EPS_M) {
                    return l.distanceAt(offsetM);
                }
            }
            throw new IllegalStateException(spec + ": " + track + " is not ahead on its route " + r);
        }

        /** Watches the train at a calculation (or an event): passes, departures, waits, samples. */
        void observe(boolean sample) {
            if (train == null || !train.isOnNetwork()) {
                if (scheduled && train != null && Double.isNaN(raw.events.get(0).actualS)) {
                    entryHeldBy();
                }
                return;
            }
            double t = sim.time();
            double j = journeyM();
            double v = train.getSpeed();
            if (spec.traction() != null) {
                chooseTraction();
            }
            if (!Double.isNaN(lastT) && t > lastT) {
                for (int i = 0; i < passes.size(); ) {
                    double[] p = passes.get(i);
                    if (j >= p[0] - EPS_M) {
                        RawEvent ev = raw.events.get((int) p[1]);
                        ev.actualS = crossing(lastT, lastJ, lastV, t, j, v, p[0]);
                        ev.journeyM = p[0];
                        ev.speedMps = speedAt(lastT, lastV, t, v, ev.actualS);
                        next = (int) p[1] + 1;
                        passes.remove(i);
                        tellDispatching();
                    } else {
                        i++;
                    }
                }
                if (departureEvent >= 0 && v > 0.0) {
                    // From rest at one acceleration: the distance run is half the speed times the time.
                    double since = 2.0 * (j - standingJ) / v;
                    double at = Math.min(t, Math.max(Math.max(moveStartS, lastT), t - since));
                    RawEvent ev = raw.events.get(departureEvent);
                    ev.actualS = at;
                    ev.journeyM = standingJ;
                    ev.speedMps = 0.0;
                    next = Math.max(next, departureEvent + 1);
                    departureEvent = -1;
                }
            }
            if (!Double.isNaN(lastT) && t > lastT) {
                if (train.isWaitingForRoute()) {
                    Set<DispatchedTrain> blockers = java.util.Collections.newSetFromMap(new IdentityHashMap<>());
                    model.interlocking().blockersOf(train, blockers);
                    addHindrance(names(blockers), t - lastT);
                } else {
                    // On moving block a follower is not refused a route: it brakes on the rear of the train
                    // ahead. A train ahead within a long braking distance (at 0.3 m/s²) is the one it follows.
                    double reach = v * v / (2.0 * 0.3) + 10.0 * v + 200.0;
                    double free = model.occupancy().freeDistanceAhead(train, reach);
                    DispatchedTrain ahead = model.occupancy().lastOccupantAhead();
                    if (free < reach && ahead instanceof Train && ahead != train) {
                        addHindrance(names(List.of(ahead)), t - lastT);
                    }
                }
            }
            if (sample) {
                raw.samples.add(new double[] {t, j, train.getOffset(), v, train.getCurrentAccelerationMps2()});
                raw.sampleTracks.add(train.getTrack().id());
                raw.sampleModes.add(train.isDrivenByDynamics() ? String.valueOf(train.getMode()) : "");
                raw.sampleTraction.add(tractionMode == null ? "" : tractionMode);
            }
            lastT = t;
            lastJ = j;
            lastV = v;
        }

        /**
         * Drives with the mode the track under the head gives: looked at every calculation, just before the
         * dynamics plans the next period, so a change of electrification takes effect at most one period late.
         */
        private void chooseTraction() {
            String mode = spec.traction().modeOn(train.getTrack());
            if (!mode.equals(tractionMode)) {
                tractionMode = mode;
                TrainCharacteristics tc = spec.traction().characteristics(mode);
                if (train.trainCharacteristics() != tc) {
                    train.setTrainCharacteristics(tc);
                }
            }
        }

        /** Who holds the place where the train waits to enter: the owners of reservations on it. */
        private void entryHeldBy() {
            TrackPosition e = spec.entry();
            List<DispatchedTrain> owners = new ArrayList<>();
            List<double[]> on = model.interlocking().reservationsOn(e.track(), owners);
            double lo = Math.min(e.offsetM(), e.offsetM() - e.direction().sign() * spec.characteristics().lengthM());
            double hi = Math.max(e.offsetM(), e.offsetM() - e.direction().sign() * spec.characteristics().lengthM());
            List<DispatchedTrain> in = new ArrayList<>();
            for (int i = 0; i < on.size(); i++) {
                if (on.get(i)[1] > lo - model.safetyMarginM() && on.get(i)[0] < hi + model.safetyMarginM()) {
                    in.add(owners.get(i));
                }
            }
            addHindrance(names(in), timetable.calculationPeriodS());
        }

        private void addHindrance(List<String> names, double seconds) {
            RawEvent ev = raw.events.get(Math.min(next, raw.events.size() - 1));
            if (names.isEmpty()) {
                names = List.of("?");
            }
            for (String n : names) {
                ev.hinderedS.merge(n, seconds / names.size(), Double::sum);
            }
        }

        private List<String> names(Iterable<DispatchedTrain> owners) {
            Set<String> out = new TreeSet<>();
            for (DispatchedTrain o : owners) {
                if (o instanceof Train && o != train) {
                    out.add(((Train) o).getName());
                }
            }
            return new ArrayList<>(out);
        }

        void arrived(int point, boolean last) {
            observe(false);
            RawEvent ev = raw.events.get(next);
            if (ev.kind != TimetableEvent.Kind.ARRIVAL || ev.point != point) {
                throw new IllegalStateException(spec + " arrived at point " + point + " while expecting " + ev.kind);
            }
            arrivalS = sim.time();
            record(next);
            if (last) {
                record(next);
                leave();
            }
        }

        void exited() {
            observe(false);
            record(raw.events.size() - 1);
            leave();
        }

        private void leave() {
            finished++;
            if (finished == runners.size()) {
                sim.stop();
            }
        }

        private void record(int index) {
            RawEvent ev = raw.events.get(index);
            ev.actualS = sim.time();
            ev.journeyM = train.isOnNetwork() ? journeyM() : lastJ;
            ev.speedMps = train.getSpeed();
            next = index + 1;
        }
    }

    /** When the head passed a journey distance between two observations: cubic Hermite in the speeds. */
    static double crossing(double t0, double j0, double v0, double t1, double j1, double v1, double target) {
        if (target <= j0) {
            return t0;
        }
        if (target >= j1) {
            return t1;
        }
        double h = t1 - t0;
        double lo = 0.0;
        double hi = 1.0;
        for (int i = 0; i < 60; i++) {
            double u = 0.5 * (lo + hi);
            double u2 = u * u;
            double u3 = u2 * u;
            double p = (2 * u3 - 3 * u2 + 1) * j0 + (u3 - 2 * u2 + u) * h * v0 + (-2 * u3 + 3 * u2) * j1
                    + (u3 - u2) * h * v1;
            if (p < target) {
                lo = u;
            } else {
                hi = u;
            }
        }
        return t0 + 0.5 * (lo + hi) * h;
    }

    private static double speedAt(double t0, double v0, double t1, double v1, double t) {
        return t1 > t0 ? v0 + (v1 - v0) * (t - t0) / (t1 - t0) : v1;
    }

    static String format(double s) {
        return String.format(Locale.ROOT, "%.3f", s);
    }

    static Map<String, Double> copy(Map<String, Double> m) {
        return new HashMap<>(m);
    }
}
