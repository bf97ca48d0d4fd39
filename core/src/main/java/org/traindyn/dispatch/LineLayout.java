package org.traindyn.dispatch;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.traindyn.network.RailwayNetwork;
import org.traindyn.network.RailwaySwitch;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackEnd;
import org.traindyn.network.TrackEndpoint;

/**
 * The network as a dispatcher reads a line: sections of track between switches (tracks joined end to end by
 * joints count as one), each a piece of single line (the only way between the switches at its ends), a track of a
 * passing place (a loop, a station, a double-track section: another way joins the same switches), or a dead end
 * (a terminal track, a siding). Made once per simulation from its network; read-only afterwards.
 */
final class LineLayout {

    /** What a section is to dispatching. */
    enum Kind {
        /** Single line between two places where trains can pass: a train enters it only to run through it. */
        LINE,
        /** A track of a passing place: a train may stand there while others pass it on another track. */
        PASSING,
        /** A track with a free end (a terminal track, a siding): trains end or begin there. */
        DEAD_END,
        /** A track with no switch at all: nothing to dispatch on it (the interlocking alone keeps trains apart). */
        ALONE
    }

    /** A section: tracks joined end to end, from one switch (or a free end) to the next. */
    static final class Section {
        final int index;
        final List<RailwayTrack> tracks;
        /** For each track, +1 if running from its START to its END runs from the section's start to its end. */
        final int[] signs;
        final double lengthM;
        /** The switches at the section's start and end (not joints), or null at a free end. */
        final RailwaySwitch startSwitch;
        final RailwaySwitch endSwitch;
        /** The track ends at the section's start and end. */
        final TrackEndpoint startEnd;
        final TrackEndpoint endEnd;
        Kind kind;

        Section(int index, List<RailwayTrack> tracks, int[] signs, TrackEndpoint startEnd, TrackEndpoint endEnd,
                RailwaySwitch startSwitch, RailwaySwitch endSwitch) {
            this.index = index;
            this.tracks = Collections.unmodifiableList(tracks);
            this.signs = signs;
            double len = 0.0;
            for (RailwayTrack t : tracks) {
                len += t.length();
            }
            this.lengthM = len;
            this.startEnd = startEnd;
            this.endEnd = endEnd;
            this.startSwitch = startSwitch;
            this.endSwitch = endSwitch;
        }

        /** @return the section's name for messages: its track, or its first and last track */
        String name() {
            return tracks.size() == 1 ? tracks.get(0).id()
                    : tracks.get(0).id() + " … " + tracks.get(tracks.size() - 1).id();
        }

        @Override
        public String toString() {
            return name() + " (" + kind + ")";
        }
    }

    private final Map<RailwayTrack, Section> sectionOf = new IdentityHashMap<>();
    private final Map<RailwayTrack, Integer> signOf = new IdentityHashMap<>();
    private final List<Section> sections = new ArrayList<>();
    /** The network while the layout is made (not kept: the cache of layouts holds networks weakly). */
    private RailwayNetwork network;
    private final int tracksSeen;
    private final int switchesSeen;

    private LineLayout(RailwayNetwork network) {
        this.network = network;
        this.tracksSeen = network.tracks().size();
        this.switchesSeen = network.switches().size();
        for (RailwayTrack t : network.tracks()) {
            if (!sectionOf.containsKey(t)) {
                build(t);
            }
        }
        for (Section s : sections) {
            s.kind = classify(s);
        }
    }



    /** Layouts made, by network: replications of one network on several threads share one. */
    private static final Map<RailwayNetwork, LineLayout> MADE = new java.util.WeakHashMap<>();

    /** @return the layout of a network as it is now (made once and shared while the network does not change) */
    static LineLayout of(RailwayNetwork network) {
        synchronized (MADE) {
            LineLayout l = MADE.get(network);
            if (l == null || l.outdated(network)) {
                l = new LineLayout(network);
                l.network = null;
                MADE.put(network, l);
            }
            return l;
        }
    }

    /** @return true if some section is not {@link Kind#ALONE}: there is something to dispatch */
    boolean anyToDispatch() {
        for (Section s : sections) {
            if (s.kind != Kind.ALONE) {
                return true;
            }
        }
        return false;
    }

    /** @return true if tracks or switches were added to the network since this layout was made */
    boolean outdated(RailwayNetwork network) {
        return network.tracks().size() != tracksSeen || network.switches().size() != switchesSeen;
    }

    /** @return the section a track belongs to */
    Section sectionOf(RailwayTrack track) {
        return sectionOf.get(track);
    }

    /** @return +1 if the track runs the same way as its section, −1 if against it */
    int signOf(RailwayTrack track) {
        return signOf.get(track);
    }

    private RailwaySwitch joint(TrackEndpoint e) {
        RailwaySwitch sw = network.switchAt(e).orElse(null);
        return sw != null && sw.kind() == RailwaySwitch.Kind.JOINT ? sw : null;
    }

    private static TrackEndpoint other(RailwaySwitch joint, TrackEndpoint e) {
        List<TrackEndpoint> ends = joint.endpoints();
        return ends.get(0).equals(e) ? ends.get(1) : ends.get(0);
    }

    /** Collects the section of a track: its neighbours through joints both ways, in order. */
    private void build(RailwayTrack first) {
        // Walk back from the track's START through joints to the section's start.
        RailwayTrack t = first;
        int sign = 1;
        Set<RailwayTrack> seen = Collections.newSetFromMap(new IdentityHashMap<>());
        seen.add(t);
        while (true) {
            TrackEndpoint back = t.endpoint(sign > 0 ? TrackEnd.START : TrackEnd.END);
            RailwaySwitch j = joint(back);
            if (j == null) {
                break;
            }
            TrackEndpoint o = other(j, back);
            if (!seen.add(o.track())) {
                break; // a ring of joints: any track may start it
            }
            t = o.track();
            // We arrive at o; running on towards the section's start leaves the track by its other end.
            sign = o.end() == TrackEnd.END ? 1 : -1;
        }
        List<RailwayTrack> tracks = new ArrayList<>();
        List<Integer> signs = new ArrayList<>();
        TrackEndpoint startEnd = t.endpoint(sign > 0 ? TrackEnd.START : TrackEnd.END);
        Set<RailwayTrack> inSection = Collections.newSetFromMap(new IdentityHashMap<>());
        TrackEndpoint endEnd;
        while (true) {
            tracks.add(t);
            signs.add(sign);
            inSection.add(t);
            TrackEndpoint ahead = t.endpoint(sign > 0 ? TrackEnd.END : TrackEnd.START);
            RailwaySwitch j = joint(ahead);
            if (j == null || inSection.contains(other(j, ahead).track())) {
                endEnd = ahead;
                break;
            }
            TrackEndpoint o = other(j, ahead);
            t = o.track();
            sign = o.end() == TrackEnd.START ? 1 : -1;
        }
        int[] sg = new int[signs.size()];
        for (int i = 0; i < sg.length; i++) {
            sg[i] = signs.get(i);
        }
        RailwaySwitch a = network.switchAt(startEnd).orElse(null);
        RailwaySwitch b = network.switchAt(endEnd).orElse(null);
        Section s = new Section(sections.size(), tracks, sg, startEnd,
                endEnd, a != null && a.kind() != RailwaySwitch.Kind.JOINT ? a : null,
                b != null && b.kind() != RailwaySwitch.Kind.JOINT ? b : null);
        sections.add(s);
        for (int i = 0; i < tracks.size(); i++) {
            sectionOf.put(tracks.get(i), s);
            signOf.put(tracks.get(i), sg[i]);
        }
    }

    private Kind classify(Section s) {
        if (s.startSwitch == null && s.endSwitch == null) {
            return Kind.ALONE;
        }
        if (s.startSwitch == null || s.endSwitch == null) {
            return Kind.DEAD_END;
        }
        return otherWayBetween(s) ? Kind.PASSING : Kind.LINE;
    }

    /**
     * Whether a train could run from the approach of a section's start to the continuation at its end without
     * using it: along the switches' legs, never reversing (a breadth-first search over track ends).
     */
    private boolean otherWayBetween(Section s) {
        ArrayDeque<TrackEndpoint> queue = new ArrayDeque<>();
        Set<TrackEndpoint> arrived = new HashSet<>();
        // Where a train arrives at the start switch before taking the section: the ends its legs join to it.
        for (TrackEndpoint e : s.startSwitch.connectedTo(s.startEnd)) {
            if (arrived.add(e)) {
                queue.add(e);
            }
        }
        while (!queue.isEmpty()) {
            TrackEndpoint at = queue.poll();
            RailwaySwitch sw = network.switchAt(at).orElse(null);
            if (sw == null) {
                continue;
            }
            for (TrackEndpoint next : sw.connectedTo(at)) {
                Section ns = sectionOf.get(next.track());
                if (ns == s) {
                    continue;
                }
                // Through the section entered at `next`, to the switch at its far end.
                TrackEndpoint far = next.equals(ns.startEnd) ? ns.endEnd : next.equals(ns.endEnd) ? ns.startEnd : null;
                if (far == null) {
                    continue;
                }
                if (network.switchAt(far).orElse(null) == s.endSwitch && sharesLegWithContinuation(far, s)) {
                    return true;
                }
                if (arrived.add(far)) {
                    queue.add(far);
                }
            }
        }
        return false;
    }

    /** Whether an end at the section's end switch has a leg to where a train leaving the section runs on. */
    private static boolean sharesLegWithContinuation(TrackEndpoint far, Section s) {
        List<TrackEndpoint> fromFar = s.endSwitch.connectedTo(far);
        for (TrackEndpoint e : s.endSwitch.connectedTo(s.endEnd)) {
            if (fromFar.contains(e)) {
                return true;
            }
        }
        return false;
    }

    /**
     * The sections a train may take instead of one on its way: those that join, by a leg of the same switches, the
     * track end it arrives from and the track end it runs on to (a loop's or a station's other tracks), the section
     * itself first.
     *
     * @param arriving the track end the train arrives at the first switch from (the exit of the track before)
     * @param leaving the track end it runs on into after the second switch (the entry of the track after)
     * @return the sections, each entered from {@code arriving}'s switch and left into {@code leaving}'s
     */
    List<Section> alternatives(RailwayNetwork network, TrackEndpoint arriving, TrackEndpoint leaving) {
        List<Section> out = new ArrayList<>();
        RailwaySwitch a = network.switchAt(arriving).orElse(null);
        RailwaySwitch b = network.switchAt(leaving).orElse(null);
        if (a == null || b == null) {
            return out;
        }
        for (TrackEndpoint e : a.connectedTo(arriving)) {
            Section s = sectionOf.get(e.track());
            TrackEndpoint far = e.equals(s.startEnd) ? s.endEnd : e.equals(s.endEnd) ? s.startEnd : null;
            if (far == null || s.kind != Kind.PASSING) {
                continue;
            }
            if (network.switchAt(far).orElse(null) == b && b.connects(far, leaving) && !out.contains(s)) {
                out.add(s);
            }
        }
        return out;
    }

    /** @return the sections, in the order of the network's tracks */
    List<Section> sections() {
        return Collections.unmodifiableList(sections);
    }
}
