package org.traindyn.operations;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * Plans the times of a timetable whose trains have a path but not all of their times, as OSRD plans a
 * train schedule: each train is run alone at its fastest (through the same simulation as every run, from
 * its entry speed, dwelling its minimum dwell at each stop), each running time between two of its
 * timing points is lengthened by the running-time supplement of its part of the path (a percentage of
 * the running time and a time per distance, "5 % and 3 min/100 km"), and a time the schedule fixes (an
 * arrival) replaces the planned one. A stop's departure is its arrival plus its dwell.
 */
public final class TimetablePlanner {

    /** What the schedule of one train says beyond its path. */
    public static final class Constraints {
        final double[] fixedArrivalS;
        final double[] percent;
        final double[] secondsPerM;

        private Constraints(double[] fixedArrivalS, double[] percent, double[] secondsPerM) {
            this.fixedArrivalS = fixedArrivalS;
            this.percent = percent;
            this.secondsPerM = secondsPerM;
        }

        /**
         * The constraints of a train with {@code n} timing points.
         *
         * @param fixedArrivalS per point, the arrival (or pass) the schedule fixes, model time s, or NaN for none
         * @param percent per point, the supplement of the running time from the previous point (or the entry)
         *                to it, % of the fastest running time (0 – 100)
         * @param secondsPerM per point, the supplement of the same running time per metre run, s/m
         * @return the constraints
         */
        public static Constraints of(double[] fixedArrivalS, double[] percent, double[] secondsPerM) {
            int n = fixedArrivalS.length;
            if (percent.length != n || secondsPerM.length != n) {
                throw new IllegalArgumentException("one arrival, one percentage and one time per metre per point");
            }
            for (int i = 0; i < n; i++) {
                if (!(percent[i] >= 0.0 && percent[i] <= 100.0) || !(secondsPerM[i] >= 0.0 && secondsPerM[i] <= 1.0)) {
                    throw new IllegalArgumentException(String.format(Locale.ROOT,
                            "point %d: a supplement must be 0 – 100 %% and 0 – 1 s/m, was %s %% and %s s/m", i,
                            percent[i], secondsPerM[i]));
                }
            }
            return new Constraints(fixedArrivalS.clone(), percent.clone(), secondsPerM.clone());
        }
    }

    /** One train's plan: its fastest times alone, and the times planned from them. */
    public static final class Plan {
        private final String train;
        private final double[] fastestRunS;
        private final double[] plannedS;

        private Plan(String train, double[] fastestRunS, double[] plannedS) {
            this.train = train;
            this.fastestRunS = fastestRunS;
            this.plannedS = plannedS;
        }

        /** @return the train's id */
        public String train() {
            return train;
        }

        /** @return per point, the fastest running time to it from the previous point (or the entry), s */
        public double[] fastestRunS() {
            return fastestRunS.clone();
        }

        /** @return per point, the planned arrival (or pass), model time s */
        public double[] plannedArrivalS() {
            return plannedS.clone();
        }
    }

    private final List<Plan> plans = new ArrayList<>();
    private final Timetable planned;

    private TimetablePlanner(Timetable provisional, List<Constraints> constraints) {
        if (constraints.size() != provisional.trains().size()) {
            throw new IllegalArgumentException("one set of constraints per train");
        }
        List<TimetableTrain> out = new ArrayList<>();
        for (int k = 0; k < constraints.size(); k++) {
            TimetableTrain t = provisional.trains().get(k);
            Constraints c = Objects.requireNonNull(constraints.get(k), "constraints");
            if (c.fixedArrivalS.length != t.points().size()) {
                throw new IllegalArgumentException(t + ": constraints for " + c.fixedArrivalS.length + " points, the"
                        + " train has " + t.points().size());
            }
            TimetableRun.Outcome o = TimetableRun.run(provisional.withTrains(List.of(t), false), 0L, false, false);
            TimetableRun.RawTrain r = o.trains.get(0);
            if (!r.finished()) {
                throw new IllegalStateException(String.format(Locale.ROOT, "%s cannot run its path even alone on the"
                        + " network: %s", t, o.deadlock != null ? o.deadlock
                        : o.cannotObey != null ? o.cannotObey : o.failure != null ? o.failure
                        : "it had not left by the end of the run, " + TimetableRunText.clock(o.endS)));
            }
            out.add(plan(t, c, r));
        }
        this.planned = provisional.withTrains(out, true);
    }

    /**
     * Plans a timetable.
     *
     * @param provisional the trains with their paths, stops and minimum dwells; their planned times are not
     *                    used (the departure of each stop is held only by its minimum dwell)
     * @param constraints per train, in the timetable's order
     * @return the planner, holding the planned timetable and each train's plan
     * @throws IllegalStateException if a train cannot run its path even alone
     */
    public static TimetablePlanner plan(Timetable provisional, List<Constraints> constraints) {
        return new TimetablePlanner(provisional, constraints);
    }

    /** @return the timetable with the planned times */
    public Timetable timetable() {
        return planned;
    }

    /** @return each train's plan, in the timetable's order */
    public List<Plan> plans() {
        return List.copyOf(plans);
    }

    private TimetableTrain plan(TimetableTrain t, Constraints c, TimetableRun.RawTrain r) {
        List<TimetablePoint> pts = t.points();
        double[] fastest = new double[pts.size()];
        double[] planned = new double[pts.size()];
        List<TimetablePoint> out = new ArrayList<>();
        double cursor = t.plannedEntryS();
        TimetableRun.RawEvent previous = r.events.get(0);
        int e = 1;
        for (int i = 0; i < pts.size(); i++) {
            TimetablePoint p = pts.get(i);
            TimetableRun.RawEvent at = r.events.get(e++);
            fastest[i] = at.actualS - previous.actualS;
            double metres = at.journeyM - previous.journeyM;
            double arrival = cursor + fastest[i] * (1.0 + c.percent[i] / 100.0) + c.secondsPerM[i] * metres;
            if (!Double.isNaN(c.fixedArrivalS[i])) {
                arrival = c.fixedArrivalS[i];
            }
            planned[i] = arrival;
            boolean terminates = i == pts.size() - 1 && t.exit() == null;
            if (p.stops()) {
                double departure = terminates ? arrival : arrival + p.minDwellS();
                out.add(new TimetablePoint(p.station(), p.platform(), p.direction(), true, arrival, departure,
                        terminates ? 0.0 : p.minDwellS(), p.extraDwellS()));
                cursor = departure;
                if (!terminates) {
                    previous = r.events.get(e++);
                }
            } else {
                out.add(new TimetablePoint(p.station(), p.platform(), p.direction(), false, arrival, arrival, 0.0, 0.0));
                cursor = arrival;
                previous = at;
            }
        }
        plans.add(new Plan(t.id(), fastest, planned));
        return new TimetableTrain(t.id(), t.type(), t.characteristics(), t.entry(), t.entrySpeedMps(),
                t.plannedEntryS(), t.extraEntryDelayS(), out, t.exit(), t.plannedExitS(), t.legs(), t.entryBody(),
                t.traction()).withPriority(t.priority());
    }

    @Override
    public String toString() {
        return "plan of " + planned.name() + ": " + plans.size() + " trains";
    }
}
