package org.traindyn.examples.passingloop;

import java.util.List;
import org.traindyn.network.Direction;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.ShapePolyLine;
import org.traindyn.network.TrackPosition;
import org.traindyn.units.Speed;

/**
 * The network of the example, built with the public API only: station West (two tracks), 9.6 km of single
 * line, the passing loop (an 800 m main track and a siding beside it, 60 km/h), 9.6 km of single line and
 * station East (two tracks), joined by four turnouts, with ten signals, five for each direction of travel.
 * Every polyline runs west to east, so a point's x is its place along the line (the line coordinate, m).
 *
 * <p>Signal ids: WD and ED, the starting signals of West track 1 and East track 2; LE and LW, the loop's home
 * signals for eastbound and westbound trains; ME, SE, MW, SW, the exit signals of the main track and the siding
 * for each direction; EH and WH, the home signals of East and West.
 *
 * <p>Eastbound trains run on the straight tracks (West 1, loop main, East 1), westbound trains on the
 * diverging ones (East 2, loop siding, West 2): each direction has its own loop track, given as its route.
 */
public final class LoopLine {

    /** Where the west station's tracks meet the single line (the west throat), m on the line coordinate. */
    public static final double WEST_THROAT_M = 1000.0;
    /** The loop's west turnout, m on the line coordinate. */
    public static final double LOOP_WEST_M = 10_600.0;
    /** The loop's east turnout, m on the line coordinate. */
    public static final double LOOP_EAST_M = 11_400.0;
    /** Where the east station's tracks meet the single line (the east throat), m on the line coordinate. */
    public static final double EAST_THROAT_M = 21_000.0;
    /** The end of the network, m on the line coordinate. */
    public static final double LENGTH_M = 22_000.0;
    /** How far the siding lies beside the main track, m (drawn, and it sets the siding's length). */
    public static final double SIDING_SPACING_M = 30.0;
    /** How far the second station track lies beside the first, m. */
    public static final double STATION_SPACING_M = 20.0;
    /** Speed limit on the diverging tracks (the siding and the westbound station tracks), km/h. */
    public static final double DIVERGING_LIMIT_KMH = 60.0;
    /** Signals stand this far inside their tracks, m, so that the block beyond one begins on its own track. */
    public static final double SIGNAL_INSET_M = 10.0;
    /**
     * The loop's exit signals stand this far inside the loop tracks, m: a train waiting at one stands clear of
     * the turnout, so that a train of the other direction can pass it on the other loop track.
     */
    public static final double LOOP_EXIT_SIGNAL_INSET_M = 50.0;
    /** Where trains are put on the network: their head this far from the departure track's throat end, m. */
    public static final double DEPARTURE_FROM_THROAT_M = 100.0;

    private final RailwayNetwork network = new RailwayNetwork();
    private final Speed diverging = Speed.ofKmh(DIVERGING_LIMIT_KMH);
    /** Station West, track 1: eastbound trains depart from it. */
    private final RailwayTrack west1 = network.addTrack("West 1", ShapePolyLine.of(0, 0, WEST_THROAT_M, 0));
    /** Station West, track 2: westbound trains arrive on it and leave the model at its end. */
    private final RailwayTrack west2 = network.addTrack("West 2", ShapePolyLine.of(0, -STATION_SPACING_M,
            WEST_THROAT_M - 100, -STATION_SPACING_M, WEST_THROAT_M, 0), diverging);
    private final RailwayTrack lineWest = network.addTrack("line west", ShapePolyLine.of(WEST_THROAT_M, 0, LOOP_WEST_M, 0));
    private final RailwayTrack main = network.addTrack("loop main", ShapePolyLine.of(LOOP_WEST_M, 0, LOOP_EAST_M, 0));
    private final RailwayTrack siding = network.addTrack("loop siding", ShapePolyLine.of(LOOP_WEST_M, 0,
            LOOP_WEST_M + 100, SIDING_SPACING_M, LOOP_EAST_M - 100, SIDING_SPACING_M, LOOP_EAST_M, 0), diverging);
    private final RailwayTrack lineEast = network.addTrack("line east", ShapePolyLine.of(LOOP_EAST_M, 0, EAST_THROAT_M, 0));
    /** Station East, track 1: eastbound trains arrive on it and leave the model at its end. */
    private final RailwayTrack east1 = network.addTrack("East 1", ShapePolyLine.of(EAST_THROAT_M, 0, LENGTH_M, 0));
    /** Station East, track 2: westbound trains depart from it. */
    private final RailwayTrack east2 = network.addTrack("East 2", ShapePolyLine.of(EAST_THROAT_M, 0,
            EAST_THROAT_M + 100, -STATION_SPACING_M, LENGTH_M, -STATION_SPACING_M), diverging);

    /** Builds the network: tracks, turnouts and signals. */
    public LoopLine() {
        network.addTurnout("west throat", lineWest.start(), west1.end(), west2.end());
        network.addTurnout("loop west", lineWest.end(), main.start(), siding.start());
        network.addTurnout("loop east", lineEast.start(), main.end(), siding.end());
        network.addTurnout("east throat", lineEast.end(), east1.start(), east2.start());
        Direction east = Direction.FORWARD;
        Direction west = Direction.BACKWARD;
        // Eastbound: West's starting signal, the loop's home signal, the two exit signals of the loop, East's home signal.
        network.addSignal("WD", west1, west1.length() - SIGNAL_INSET_M, east);
        network.addSignal("LE", lineWest, lineWest.length() - SIGNAL_INSET_M, east);
        network.addSignal("ME", main, main.length() - LOOP_EXIT_SIGNAL_INSET_M, east);
        network.addSignal("SE", siding, siding.length() - LOOP_EXIT_SIGNAL_INSET_M, east);
        network.addSignal("EH", lineEast, lineEast.length() - SIGNAL_INSET_M, east);
        // Westbound, the same from the other end.
        network.addSignal("ED", east2, SIGNAL_INSET_M, west);
        network.addSignal("LW", lineEast, SIGNAL_INSET_M, west);
        network.addSignal("MW", main, LOOP_EXIT_SIGNAL_INSET_M, west);
        network.addSignal("SW", siding, LOOP_EXIT_SIGNAL_INSET_M, west);
        network.addSignal("WH", lineWest, SIGNAL_INSET_M, west);
    }

    /** @return the network */
    public RailwayNetwork network() {
        return network;
    }

    /**
     * @param eastbound the direction of travel
     * @return the route of every train of that direction, as given to its move: departure track, single line,
     *         its own loop track, single line, arrival track
     */
    public List<RailwayTrack> route(boolean eastbound) {
        return eastbound ? List.of(west1, lineWest, main, lineEast, east1) : List.of(east2, lineEast, siding, lineWest, west2);
    }

    /**
     * @param eastbound the direction of travel
     * @return where a train of that direction is put on the network, standing at its departure track
     */
    public TrackPosition departure(boolean eastbound) {
        return eastbound ? TrackPosition.of(west1, west1.length() - DEPARTURE_FROM_THROAT_M, Direction.FORWARD)
                : TrackPosition.of(east2, DEPARTURE_FROM_THROAT_M, Direction.BACKWARD);
    }

    /**
     * @param eastbound the direction of travel
     * @return the loop track that direction runs through
     */
    public RailwayTrack loopTrack(boolean eastbound) {
        return eastbound ? main : siding;
    }

    /** @return the loop's main track (eastbound) */
    public RailwayTrack loopMain() {
        return main;
    }

    /** @return the loop's siding (westbound) */
    public RailwayTrack loopSiding() {
        return siding;
    }

    /**
     * @param track a track of this network
     * @return true for the two tracks of the loop
     */
    public boolean isLoopTrack(RailwayTrack track) {
        return track == main || track == siding;
    }

    /**
     * @param p a place on the network
     * @return its place along the line, m from the west end (every polyline runs west to east)
     */
    public static double lineCoordinateM(TrackPosition p) {
        return p.track().pointAt(p.offsetM()).x();
    }
}
