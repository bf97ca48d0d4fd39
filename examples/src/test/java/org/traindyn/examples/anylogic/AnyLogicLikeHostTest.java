package org.traindyn.examples.anylogic;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.traindyn.testing.Tolerances.POSITION_ROUNDING_M;
import static org.traindyn.testing.Tolerances.RELATIVE_ROUNDING;
import static org.traindyn.testing.Tolerances.SPEED_ROUNDING_MPS;
import static org.traindyn.testing.Tolerances.STOP_M;
import static org.traindyn.testing.Tolerances.TIME_ROUNDING_S;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.traindyn.DynTrain;
import org.traindyn.RailModel;
import org.traindyn.TrainCharacteristics;
import org.traindyn.TrainDynamics;
import org.traindyn.blocks.TrainBlock;
import org.traindyn.blocks.TrainDelay;
import org.traindyn.blocks.TrainDispose;
import org.traindyn.blocks.TrainMoveTo;
import org.traindyn.blocks.TrainSource;
import org.traindyn.examples.casestudy.Topology;
import org.traindyn.examples.casestudy.TrainCatalog;
import org.traindyn.examples.casestudy.TrainType;
import org.traindyn.host.HostCapabilities;
import org.traindyn.kernel.Simulation;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackRoute;
import org.traindyn.physics.BrakingModel;
import org.traindyn.physics.ConstantDecelerationBraking;

/**
 * The paper's recipe run through a host that behaves like an AnyLogic train ({@link AnyLogicLikeHost}:
 * no 0 m/s while moving, one command per period, a stop only by its own "decelerate and stop",
 * offsets in pixels), on the case study's line ({@link Topology}), against a {@link DynTrain} doing
 * the same moves: entry (head 400 m in) to station A (platform A2), B and C, each stop 10 m before
 * the end of the platform, 30 s dwell, each train type of the case study. Stop errors and arrival
 * times are printed; the tolerances are stated where they are checked.
 */
class AnyLogicLikeHostTest {

    private static final double DWELL_S = 30.0;
    /** Pixels per metre of the host's drawing: AnyLogic's default Scale element is 10 pixels per metre (to be checked per model). */
    private static final double PIXELS_PER_METRE = 10.0;
    private static TrainCatalog catalog;

    @BeforeAll
    static void load() {
        catalog = TrainCatalog.load();
    }

    /** The moves of one run: the route's tracks (by id), the target track and its offset. */
    private static final class Move {
        final List<RailwayTrack> tracks = new ArrayList<>();
        RailwayTrack target;
        double offsetM;
    }

    private static List<Move> moves(Topology topo) {
        RailwayNetwork net = topo.network();
        String[][] ids = {
            {"entry", "A2"},
            {"A2", "A-B 1", "A-B curve 1", "A-B climb", "A-B tunnel", "A-B curve 2", "A-B 3", "B"},
            {"B", "B-C fall", "B-C 2", "C"},
        };
        List<Move> moves = new ArrayList<>();
        for (String[] route : ids) {
            Move m = new Move();
            for (String id : route) {
                m.tracks.add(net.track(id));
            }
            m.target = m.tracks.get(m.tracks.size() - 1);
            m.offsetM = m.target.length() - Topology.STOP_BEFORE_END_M;
            moves.add(m);
        }
        return moves;
    }

    /** What one run gives: per stop, the arrival time and where the head stands relative to the target. */
    static final class Run {
        final double[] arrivalS = new double[3];
        final double[] stopErrorM = new double[3];
        double minSpeedMps = Double.POSITIVE_INFINITY;
        double maxSpeedMps;
        long commands;
        double largestOwnDecelerationMps2;
        double largestArrivalSpeedMps;
        int arrivals;
    }

    /** The recipe through the AnyLogic-like host, with TrainDynamics as a model variable. */
    static Run hostRun(TrainCharacteristics tc, double periodS, AnyLogicLikeHost.Motion motion, HostCapabilities caps) {
        Topology topo = new Topology();
        List<Move> moves = moves(topo);
        Simulation sim = new Simulation(1);
        TrainDynamics td = new TrainDynamics();          // Main's variable: "TrainDynamics td = new TrainDynamics();"
        topo.registerTrackFeatures(td);                  // Startup code
        td.setCalculationPeriod(periodS);
        AnyLogicLikeHost host = new AnyLogicLikeHost("host " + tc.name(), tc, caps, sim, periodS, motion);
        RailwayNetwork net = topo.network();
        Run run = new Run();
        Runnable[] begin = new Runnable[3];
        for (int i = 0; i < 3; i++) {
            int k = i;
            begin[k] = () -> {
                Move m = moves.get(k);
                TrackRoute route = net.route(m.tracks);
                double start = k == 0 ? route.distanceOf(topo.entry(), Topology.ENTRY_OFFSET_M)
                        : route.distanceOf(m.tracks.get(0), moves.get(k - 1).offsetM);
                host.startMove(route, start, m.target, m.offsetM, () -> {
                    run.arrivalS[k] = sim.time();
                    run.stopErrorM[k] = host.haltErrorM();
                    run.largestArrivalSpeedMps = Math.max(run.largestArrivalSpeedMps, host.arrivalSpeedMps());
                    run.arrivals++;
                    // No creeping: the host's own braking begins within the period of the hand-over (at
                    // its braking point) and goes on at one deceleration to the halt.
                    if (caps.stopAtTargetByDeceleration()) {
                        assertTrue(host.lastBrakeStartS() - host.handedOverS() <= periodS + TIME_ROUNDING_S,
                                String.format(
                                Locale.ROOT, "stop %d: braking began %.3f s after the hand-over, period %.1f s", k,
                                host.lastBrakeStartS() - host.handedOverS(), periodS));
                    }
                    if (k < 2) {
                        // TrainDelay (dwell), then the next TrainMoveTo whose On enter sets the required speed.
                        sim.schedule(DWELL_S, () -> {
                            begin[k + 1].run();
                            td.accelerate(host, tc.maxSpeedMps());
                        });
                    } else {
                        td.removeTrain(host);                // TrainDispose's On enter
                    }
                });
            };
        }
        sim.schedule(0.0, () -> {                             // TrainSource's On exit
            begin[0].run();
            td.addTrain(host);
            td.accelerate(host, tc.maxSpeedMps());
        });
        double[] last = {Double.NaN, Double.NaN};
        sim.scheduleCyclic(0.0, periodS, () -> {              // the cyclic Event: calculateSpeeds(time(SECOND))
            if (td.contains(host)) {
                double v = host.speedMps();
                run.minSpeedMps = Math.min(run.minSpeedMps, v);
                run.maxSpeedMps = Math.max(run.maxSpeedMps, v);
                td.calculateSpeeds(sim.time());
            }
            last[0] = sim.time();
        });
        sim.runUntil(3600.0);
        run.commands = host.commands();
        run.largestOwnDecelerationMps2 = host.largestOwnStopDecelerationMps2();
        assertEquals(3, run.arrivals, "the host reached all three targets within the hour");
        return run;
    }

    /** The same moves with a DynTrain in our kernel (TrainSource, TrainMoveTo, TrainDelay, TrainDispose). */
    static Run dynTrainRun(TrainCharacteristics tc, double periodS) {
        Topology topo = new Topology();
        List<Move> moves = moves(topo);
        Simulation sim = new Simulation(1);
        RailModel model = RailModel.create(sim, topo.network());
        Run run = new Run();
        TrainSource<DynTrain> source = new TrainSource<>(model, "source", () -> new DynTrain(model, tc.name(), tc))
                .entry(topo.entry(), Topology.ENTRY_OFFSET_M, Direction.FORWARD).arrivalTimes(0.0)
                .onExit(t -> TrainDynamics.getInstance().addTrain(t));
        TrainBlock<DynTrain> last = source;
        for (int i = 0; i < 3; i++) {
            int k = i;
            Move m = moves.get(k);
            TrainMoveTo<DynTrain> move = new TrainMoveTo<DynTrain>(model, "to " + m.target.id()).route(m.tracks)
                    .target(m.target, m.offsetM).onArrival(t -> {
                        run.arrivalS[k] = sim.time();
                        run.stopErrorM[k] = t.getOffset() - m.offsetM;
                        run.arrivals++;
                    });
            last = last.connect(move);
            if (k < 2) {
                last = last.connect(new TrainDelay<DynTrain>(model, "dwell " + k, DWELL_S));
            }
        }
        last.connect(new TrainDispose<DynTrain>(model, "exit").onEnter(t -> TrainDynamics.getInstance().removeTrain(t)));
        sim.runAsCurrent(topo::registerTrackFeatures);
        sim.scheduleCyclic(0.0, periodS, () -> TrainDynamics.getInstance().calculateSpeeds(sim.time()));
        sim.runUntil(3600.0);
        assertEquals(3, run.arrivals, "the DynTrain reached all three targets within the hour");
        return run;
    }

    private static double serviceDecelerationMps2(TrainCharacteristics tc) {
        BrakingModel b = tc.braking();
        return ((ConstantDecelerationBraking) b).decelerationMps2();
    }

    private static String row(String what, TrainType type, double period, Run host, Run dyn) {
        StringBuilder sb = new StringBuilder(String.format(Locale.ROOT, "| %-22s | %-9s | %3.1f |", what, type.label(),
                period));
        for (int k = 0; k < 3; k++) {
            sb.append(String.format(Locale.ROOT, " %8.3f | %+7.3f | %+.1e |", host.arrivalS[k],
                    host.arrivalS[k] - dyn.arrivalS[k], host.stopErrorM[k]));
        }
        return sb.toString();
    }

    private static final String HEADER = "| host                   | train     | T s |"
            + " arr A s | vs DynTrain s | stop err A m | arr B s | vs DynTrain s | stop err B m | arr C s |"
            + " vs DynTrain s | stop err C m |";

    @Test
    void theRecipeStopsAnAnyLogicLikeHostAtEveryTargetAndRunsCloseToADynTrain() {
        Map<TrainType, Map<Double, Run>> dyn = new EnumMap<>(TrainType.class);
        StringBuilder table = new StringBuilder(HEADER).append('\n');
        double[] periods = {0.5, 1.0, 2.0};
        double worstLagS = 0.0;
        double worstLeadS = 0.0;
        for (TrainType type : TrainType.values()) {
            TrainCharacteristics tc = catalog.characteristics(type);
            dyn.put(type, new java.util.HashMap<>());
            for (double period : periods) {
                Run d = dynTrainRun(tc, period);
                dyn.get(type).put(period, d);
                Run h = hostRun(tc, period, AnyLogicLikeHost.Motion.ONE_ACCELERATION_PER_PERIOD,
                        HostCapabilities.anyLogicTrain(PIXELS_PER_METRE));
                table.append(row("AnyLogic-like", type, period, h, d)).append('\n');
                for (int k = 0; k < 3; k++) {
                    // The host stands where its own decelerate-and-stop puts it: at the target to rounding
                    // (measured at most 2.3e-12 m); DynTrain to a micrometre (DESIGN §4.3).
                    assertEquals(0.0, h.stopErrorM[k], POSITION_ROUNDING_M,
                            type + " host, stop " + k + ", period " + period);
                    assertEquals(0.0, d.stopErrorM[k], STOP_M, type + " DynTrain, stop " + k + ", period " + period);
                    worstLagS = Math.max(worstLagS, h.arrivalS[k] - d.arrivalS[k]);
                    worstLeadS = Math.min(worstLeadS, h.arrivalS[k] - d.arrivalS[k]);
                }
                assertTrue(h.minSpeedMps >= 0.0, "no negative speed");
                assertTrue(h.maxSpeedMps <= tc.maxSpeedMps() * (1 + RELATIVE_ROUNDING),
                        "never above the train's maximum");
                // The host's own stop brakes no harder than the service brake: the hand-over comes
                // in the period whose braking point lies ahead.
                assertTrue(h.largestOwnDecelerationMps2 <= serviceDecelerationMps2(tc) * (1 + RELATIVE_ROUNDING),
                        type + ": own stop at " + h.largestOwnDecelerationMps2 + " m/s2");
            }
        }
        // Paper's constant speed between calculations: the same host, changing its speed at once.
        double paperLag = 0.0;
        double paperLead = 0.0;
        for (TrainType type : TrainType.values()) {
            TrainCharacteristics tc = catalog.characteristics(type);
            for (double period : new double[] {1.0, 2.0}) {
                Run d = dyn.get(type).get(period);
                Run h = hostRun(tc, period, AnyLogicLikeHost.Motion.CONSTANT_SPEED_PER_PERIOD,
                        HostCapabilities.anyLogicTrain(PIXELS_PER_METRE));
                table.append(row("constant speed (paper)", type, period, h, d)).append('\n');
                for (int k = 0; k < 3; k++) {
                    assertEquals(0.0, h.stopErrorM[k], POSITION_ROUNDING_M,
                            type + " paper host, stop " + k + ", period " + period);
                    paperLag = Math.max(paperLag, h.arrivalS[k] - d.arrivalS[k]);
                    paperLead = Math.min(paperLead, h.arrivalS[k] - d.arrivalS[k]);
                }
                assertTrue(h.minSpeedMps >= 0.0, "no negative speed");
            }
        }
        System.out.println("The paper's recipe through an AnyLogic-like host (own decelerate-and-stop, pixel offsets)"
                + " against DynTrain, case-study line, 30 s dwells; arrival times and their difference to DynTrain's");
        System.out.print(table);
        System.out.printf(Locale.ROOT, "one acceleration per period: arrivals %+.3f s to %+.3f s from DynTrain's;"
                + " constant speed per period (paper): %+.3f s to %+.3f s%n", worstLeadS, worstLagS, paperLead, paperLag);
        // Measured (this table): up to 1.7 s later, 0.4 s earlier; each departure waits up to one period for
        // the next calculation, and the host feels only the track under its head (no look-ahead).
        assertTrue(worstLagS <= 1.8 && worstLeadS >= -0.5, worstLeadS + " .. " + worstLagS);
        // The paper's host runs ahead: it holds each period's end speed from the period's start (half a
        // period early per acceleration), measured up to 2.5 s earlier and 0.3 s later.
        assertTrue(paperLag <= 0.4 && paperLead >= -2.6, paperLead + " .. " + paperLag);
    }

    @Test
    void offsetsInPixelsAndInMetresGiveTheSameRun() {
        TrainCharacteristics tc = catalog.characteristics(TrainType.REGIONAL);
        Run px = hostRun(tc, 1.0, AnyLogicLikeHost.Motion.ONE_ACCELERATION_PER_PERIOD,
                HostCapabilities.anyLogicTrain(PIXELS_PER_METRE));
        Run m = hostRun(tc, 1.0, AnyLogicLikeHost.Motion.ONE_ACCELERATION_PER_PERIOD,
                HostCapabilities.anyLogicTrain(PIXELS_PER_METRE).withOffsetsInMetres());
        Run coarseScale = hostRun(tc, 1.0, AnyLogicLikeHost.Motion.ONE_ACCELERATION_PER_PERIOD,
                HostCapabilities.anyLogicTrain(0.37));
        for (int k = 0; k < 3; k++) {
            // Only the conversion of the offsets differs: its rounding moves a braking point by far less than 1 µs.
            assertEquals(m.arrivalS[k], px.arrivalS[k], 1e-6, "stop " + k);
            assertEquals(m.arrivalS[k], coarseScale.arrivalS[k], 1e-6, "stop " + k);
        }
    }

    @Test
    void aHostWithoutAStopOfItsOwnReachesEachTargetAtItsCrawlSpeedAndIsNeverToldZeroWhileMoving() {
        // The alternative to "decelerate and stop": TrainMoveTo without it ends the move where the head
        // reaches the target, and the train stands at once; the dynamics brings it there at the crawl speed.
        for (TrainType type : TrainType.values()) {
            TrainCharacteristics tc = catalog.characteristics(type);
            Run d = dynTrainRun(tc, 1.0);
            Run h = hostRun(tc, 1.0, AnyLogicLikeHost.Motion.ONE_ACCELERATION_PER_PERIOD,
                    HostCapabilities.anyLogicTrain(PIXELS_PER_METRE).withStopAtTargetByDeceleration(false));
            System.out.println(row("crawl 0.5 m/s, no own stop", type, 1.0, h, d));
            for (int k = 0; k < 3; k++) {
                assertEquals(0.0, h.stopErrorM[k], POSITION_ROUNDING_M, type + " stop " + k);
                // Each leg later than DynTrain's: it leaves the braking curve to arrive at the crawl speed
                // (0.5 m/s) and starts at the next calculation; measured +0.3 s to +2.1 s per leg.
                double leg = k == 0 ? h.arrivalS[0] - d.arrivalS[0]
                        : (h.arrivalS[k] - h.arrivalS[k - 1]) - (d.arrivalS[k] - d.arrivalS[k - 1]);
                assertTrue(leg >= 0.0 && leg < 2.5, type + " leg to stop " + k + ": " + leg + " s");
            }
            assertTrue(h.largestArrivalSpeedMps > 0.0
                    && h.largestArrivalSpeedMps <= HostCapabilities.DEFAULT_CRAWL_SPEED_MPS + SPEED_ROUNDING_MPS,
                    type + ": reaches its targets at " + h.largestArrivalSpeedMps + " m/s");
            assertTrue(h.minSpeedMps >= 0.0);
        }
    }
}
