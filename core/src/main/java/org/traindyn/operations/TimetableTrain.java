package org.traindyn.operations;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import org.traindyn.TrainCharacteristics;
import org.traindyn.network.RailwayTrack;
import org.traindyn.network.TrackPosition;

/**
 * A train of a timetable: its id and type, the characteristics it runs with, where and when it enters,
 * its path of stops and passes, where it leaves the network, and the tracks it runs on to each stop
 * (found when the timetable is read, so that a path that cannot be run is refused before any run), and its priority,
 * which dispatching by priorities orders trains by. Immutable; {@link #withPriority} copies.
 */
public final class TimetableTrain {

    /** The lowest priority a train may have. */
    public static final int MIN_PRIORITY = -1000;
    /** The highest priority a train may have. */
    public static final int MAX_PRIORITY = 1000;

    private final String id;
    private final String type;
    private final TrainCharacteristics characteristics;
    private final TrackPosition entry;
    private final double entrySpeedMps;
    private final double plannedEntryS;
    private final double extraEntryDelayS;
    private final List<TimetablePoint> points;
    private final RailwayTrack exit;
    private final double plannedExitS;
    private final List<List<RailwayTrack>> legs;
    private final List<RailwayTrack> entryBody;
    private final TractionModes traction;
    private final int priority;

    /**
     * Creates a timetabled train (its legs found by the reader).
     *
     * @param id the train's id, unique in its timetable
     * @param type its train type (perturbations may apply by type)
     * @param characteristics what it runs with (its type's performance factor applied)
     * @param entry where its head is put on the network, with its direction of travel
     * @param entrySpeedMps its speed there, m/s
     * @param plannedEntryS its planned entry, model time s
     * @param extraEntryDelayS an entry delay given in the timetable (a primary delay), s
     * @param points its path, in running order, at least one point
     * @param exit the track it leaves the network at the far end of, or null: it leaves on arrival at its last stop
     * @param plannedExitS its planned exit, model time s, NaN if not planned
     * @param legs for each stop, and for the exit, the tracks it runs on from where it stands (its head's track
     *             first) to that stop's platform or the exit track
     */
    public TimetableTrain(String id, String type, TrainCharacteristics characteristics, TrackPosition entry,
                          double entrySpeedMps, double plannedEntryS, double extraEntryDelayS, List<TimetablePoint> points,
                          RailwayTrack exit, double plannedExitS, List<List<RailwayTrack>> legs) {
        this(id, type, characteristics, entry, entrySpeedMps, plannedEntryS, extraEntryDelayS, points, exit,
                plannedExitS, legs, List.of(entry.track()), null);
    }

    /**
     * Creates a timetabled train whose body may lie over several tracks at its entry and which may have
     * traction modes (its legs found by the reader).
     *
     * @param id the train's id, unique in its timetable
     * @param type its train type
     * @param characteristics what it enters with (for a train with traction modes: its mode on the entry track)
     * @param entry where its head is put on the network, with its direction of travel
     * @param entrySpeedMps its speed there, m/s
     * @param plannedEntryS its planned entry, model time s
     * @param extraEntryDelayS an entry delay given in the timetable, s
     * @param points its path, in running order
     * @param exit the exit track, or null
     * @param plannedExitS its planned exit, model time s, NaN if not planned
     * @param legs the tracks of each move, as for the shorter constructor
     * @param entryBody the tracks under the train at its entry, from the one under its tail to the head's
     *                  (the head's alone when the train fits on it), each joined to the next ahead
     * @param traction its traction modes, or null: it runs with {@code characteristics} throughout
     */
    public TimetableTrain(String id, String type, TrainCharacteristics characteristics, TrackPosition entry,
                          double entrySpeedMps, double plannedEntryS, double extraEntryDelayS, List<TimetablePoint> points,
                          RailwayTrack exit, double plannedExitS, List<List<RailwayTrack>> legs,
                          List<RailwayTrack> entryBody, TractionModes traction) {
        this.id = Objects.requireNonNull(id, "id");
        this.type = Objects.requireNonNull(type, "type");
        this.characteristics = Objects.requireNonNull(characteristics, "characteristics");
        this.entry = Objects.requireNonNull(entry, "entry");
        this.entrySpeedMps = entrySpeedMps;
        this.plannedEntryS = plannedEntryS;
        this.extraEntryDelayS = extraEntryDelayS;
        if (points.isEmpty()) {
            throw new IllegalArgumentException("train '" + id + "' needs at least one timetable point");
        }
        this.points = Collections.unmodifiableList(new ArrayList<>(points));
        this.exit = exit;
        this.plannedExitS = plannedExitS;
        List<List<RailwayTrack>> copy = new ArrayList<>();
        for (List<RailwayTrack> l : legs) {
            copy.add(List.copyOf(l));
        }
        this.legs = Collections.unmodifiableList(copy);
        this.entryBody = List.copyOf(entryBody);
        if (this.entryBody.isEmpty() || this.entryBody.get(this.entryBody.size() - 1) != entry.track()) {
            throw new IllegalArgumentException("train '" + id + "': the tracks under it at its entry must end with the"
                    + " head's track " + entry.track().id());
        }
        this.traction = traction;
        long stops = points.stream().filter(TimetablePoint::stops).count();
        if (exit == null && !points.get(points.size() - 1).stops()) {
            throw new IllegalArgumentException("train '" + id + "' has no exit, so its last point must be a stop");
        }
        if (this.legs.size() != stops + (exit == null ? 0 : 1)) {
            throw new IllegalArgumentException("train '" + id + "': one leg per stop and one for the exit, found "
                    + this.legs.size());
        }
        this.priority = 0;
    }

    private TimetableTrain(TimetableTrain t, int priority) {
        this.id = t.id;
        this.type = t.type;
        this.characteristics = t.characteristics;
        this.entry = t.entry;
        this.entrySpeedMps = t.entrySpeedMps;
        this.plannedEntryS = t.plannedEntryS;
        this.extraEntryDelayS = t.extraEntryDelayS;
        this.points = t.points;
        this.exit = t.exit;
        this.plannedExitS = t.plannedExitS;
        this.legs = t.legs;
        this.entryBody = t.entryBody;
        this.traction = t.traction;
        this.priority = priority;
    }

    /**
     * The same train with another priority.
     *
     * @param priority its priority when dispatching orders trains by priorities: higher goes first, 0 by default;
     *     {@value #MIN_PRIORITY} to {@value #MAX_PRIORITY}
     * @return the copy
     * @throws IllegalArgumentException for a priority out of that range
     */
    public TimetableTrain withPriority(int priority) {
        if (priority < MIN_PRIORITY || priority > MAX_PRIORITY) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%s: a priority must lie between %d and %d, was %d", this, MIN_PRIORITY, MAX_PRIORITY, priority));
        }
        return priority == this.priority ? this : new TimetableTrain(this, priority);
    }

    /** @return its priority when dispatching orders trains by priorities, higher first (0 unless set) */
    public int priority() {
        return priority;
    }

    /** @return the id */
    public String id() {
        return id;
    }

    /** @return the train type */
    public String type() {
        return type;
    }

    /** @return the characteristics it runs with */
    public TrainCharacteristics characteristics() {
        return characteristics;
    }

    /** @return where its head enters, with the direction of travel */
    public TrackPosition entry() {
        return entry;
    }

    /** @return its speed at the entry, m/s */
    public double entrySpeedMps() {
        return entrySpeedMps;
    }

    /** @return its planned entry, model time s */
    public double plannedEntryS() {
        return plannedEntryS;
    }

    /** @return the entry delay the timetable gives it, s */
    public double extraEntryDelayS() {
        return extraEntryDelayS;
    }

    /** @return its path */
    public List<TimetablePoint> points() {
        return points;
    }

    /** @return the exit track, or null if it leaves at its last stop */
    public RailwayTrack exit() {
        return exit;
    }

    /** @return its planned exit, model time s, NaN if not planned */
    public double plannedExitS() {
        return plannedExitS;
    }

    /** @return the tracks of each move: to each stop, then to the exit */
    public List<List<RailwayTrack>> legs() {
        return legs;
    }

    /** @return the tracks under it at its entry, tail's first, the head's last */
    public List<RailwayTrack> entryBody() {
        return entryBody;
    }

    /** @return its traction modes, or null when it has one characteristic throughout */
    public TractionModes traction() {
        return traction;
    }

    @Override
    public String toString() {
        return "train '" + id + "'";
    }
}
