package org.traindyn.examples.passingloop;

import java.util.Locale;
import java.util.Objects;
import org.traindyn.dispatch.DispatchingRules;

/**
 * The settings of a passing-loop run. There is no timetable: each end sends a train every {@link #headwayS},
 * both ends at the same times, so that opposing trains meet in the middle of the line, at the loop; each
 * departure is late by a random delay (uniform, up to {@link #maxDepartureDelayS}) drawn from the seeded
 * random source. Eastbound trains are regional, freight, regional, …; westbound trains freight, regional, …,
 * so that every crossing is between a fast and a slow train and each waits in the loop in turn.
 */
public final class LoopScenario {

    /** Time a run goes on after the last planned departure, s: the freight needs some 23 min from end to end. */
    public static final double RUN_OUT_S = 1800.0;
    /** The built-in defaults: seed 1, three trains each way every 30 min, 5400 s. */
    public static final LoopScenario DEFAULTS = of(1L, 3, 1800.0);

    /** Seed of the simulation's random source. */
    public final long seed;
    /** Simulated time, s. */
    public final double durationS;
    /** Trains sent from each end. */
    public final int trainsEachWay;
    /** Time between two departures from one end, s. */
    public final double headwayS;
    /** Planned time of the first departure from each end, s. */
    public final double firstDepartureS;
    /** The largest random delay of a departure, s. */
    public final double maxDepartureDelayS;
    /** Period of {@code calculateSpeeds} (and of the samples), s. */
    public final double calculationPeriodS;
    /** How the single line is dispatched (first come, first served unless set). */
    public final DispatchingRules dispatching;

    /**
     * @param seed random seed
     * @param durationS simulated time, s
     * @param trainsEachWay trains from each end
     * @param headwayS time between departures from one end, s
     * @param firstDepartureS first planned departure, s
     * @param maxDepartureDelayS largest random delay of a departure, s
     * @param calculationPeriodS calculation period, s
     */
    public LoopScenario(long seed, double durationS, int trainsEachWay, double headwayS, double firstDepartureS,
                        double maxDepartureDelayS, double calculationPeriodS) {
        this(seed, durationS, trainsEachWay, headwayS, firstDepartureS, maxDepartureDelayS, calculationPeriodS,
                DispatchingRules.firstComeFirstServed());
    }

    private LoopScenario(long seed, double durationS, int trainsEachWay, double headwayS, double firstDepartureS,
                         double maxDepartureDelayS, double calculationPeriodS, DispatchingRules dispatching) {
        this.dispatching = Objects.requireNonNull(dispatching, "dispatching");
        this.seed = seed;
        this.durationS = durationS;
        this.trainsEachWay = trainsEachWay;
        this.headwayS = headwayS;
        this.firstDepartureS = firstDepartureS;
        this.maxDepartureDelayS = maxDepartureDelayS;
        this.calculationPeriodS = calculationPeriodS;
    }

    /**
     * A scenario with the default delays and calculation period, run until {@link #RUN_OUT_S} after the
     * last planned departure.
     *
     * @param seed random seed
     * @param trainsEachWay trains from each end
     * @param headwayS time between departures from one end, s
     * @return the scenario
     */
    public static LoopScenario of(long seed, int trainsEachWay, double headwayS) {
        return new LoopScenario(seed, (trainsEachWay - 1) * headwayS + RUN_OUT_S, trainsEachWay, headwayS, 0.0, 120.0, 1.0);
    }

    /** @param newSeed a seed @return this scenario with it */
    public LoopScenario withSeed(long newSeed) {
        return new LoopScenario(newSeed, durationS, trainsEachWay, headwayS, firstDepartureS, maxDepartureDelayS,
                calculationPeriodS, dispatching);
    }

    /** @param newDurationS a simulated time, s @return this scenario with it */
    public LoopScenario withDuration(double newDurationS) {
        return new LoopScenario(seed, newDurationS, trainsEachWay, headwayS, firstDepartureS, maxDepartureDelayS,
                calculationPeriodS, dispatching);
    }

    /** @param s largest random departure delay, s @return this scenario with it */
    public LoopScenario withMaxDepartureDelay(double s) {
        return new LoopScenario(seed, durationS, trainsEachWay, headwayS, firstDepartureS, s, calculationPeriodS,
                dispatching);
    }

    /** @param rules how the single line is dispatched @return this scenario with them */
    public LoopScenario withDispatching(DispatchingRules rules) {
        return new LoopScenario(seed, durationS, trainsEachWay, headwayS, firstDepartureS, maxDepartureDelayS,
                calculationPeriodS, rules);
    }

    /**
     * @param index the train's number in its direction, from 0
     * @param eastbound its direction
     * @return true if it is a regional train, false for a freight
     */
    public static boolean isRegional(int index, boolean eastbound) {
        return (index + (eastbound ? 0 : 1)) % 2 == 0;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "seed %d, %d trains each way every %.0f min (departures up to %.0f s late),"
                + " %.0f s simulated%s", seed, trainsEachWay, headwayS / 60.0, maxDepartureDelayS, durationS,
                dispatching.equals(DispatchingRules.firstComeFirstServed()) ? "" : ", dispatching: " + dispatching);
    }
}
