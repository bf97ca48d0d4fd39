package org.traindyn.examples.peers;

import java.util.List;
import java.util.Map;

/**
 * A scenario of a peer's test suite rebuilt on our network files: the peer's test and its published outputs, the
 * network file, the trains, and what the peer's outputs say of each train (when it arrived, how long it waited and
 * where) and of the order in which the trains took the contested track. Immutable.
 */
public final class PeerScenario {

    /** What the peer's outputs say of one train. */
    public static final class Expected {
        /** When it arrived at its end, s (the peer's own figure). */
        public final double arrivalS;
        /** How long it stood waiting, s. */
        public final double waitedS;
        /** Where it waited, in words (empty: nowhere). */
        public final String waitedWhere;

        Expected(double arrivalS, double waitedS, String waitedWhere) {
            this.arrivalS = arrivalS;
            this.waitedS = waitedS;
            this.waitedWhere = waitedWhere;
        }
    }

    final String id;
    final String peer;
    final String source;
    final String networkFile;
    final List<PeerTrain> trains;
    final Map<String, Expected> expected;
    /** The track whose order of use is compared, and the peer's order. */
    final String contested;
    final List<String> peerOrder;
    /** The tracks where the peer says trains wait, each with the trains waiting there. */
    final Map<String, List<String>> peerWaits;
    final String note;

    PeerScenario(String id, String peer, String source, String networkFile, List<PeerTrain> trains,
                 Map<String, Expected> expected, String contested, List<String> peerOrder,
                 Map<String, List<String>> peerWaits, String note) {
        this.id = id;
        this.peer = peer;
        this.source = source;
        this.networkFile = networkFile;
        this.trains = List.copyOf(trains);
        this.expected = Map.copyOf(expected);
        this.contested = contested;
        this.peerOrder = List.copyOf(peerOrder);
        this.peerWaits = Map.copyOf(peerWaits);
        this.note = note;
    }

    /** @return its name, e.g. {@code sumo-headonconflict} */
    public String id() {
        return id;
    }

    /** @return the peer's order of the trains through the contested track */
    public List<String> peerOrder() {
        return peerOrder;
    }

    /** @return the contested track */
    public String contested() {
        return contested;
    }

    /** @return for each track where the peer's trains wait, the trains waiting there (a train's wait at most once) */
    public Map<String, List<String>> peerWaits() {
        return peerWaits;
    }
}
