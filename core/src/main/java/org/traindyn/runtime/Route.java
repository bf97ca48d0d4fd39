package org.traindyn.runtime;

import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import org.traindyn.driving.SpeedLimitProfile;
import org.traindyn.physics.Checks;
import org.traindyn.physics.CurveResistanceFormula;
import org.traindyn.physics.PhysicalRange;
import org.traindyn.physics.RocklCurveResistance;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.TunnelType;
import org.traindyn.units.Speed;

/**
 * A train's way for a running-time calculation: consecutive sections (each with a speed limit,
 * gradient, curve radius and tunnel), stops with dwell times, and points of interest. The run starts
 * at rest at the start of the first section and ends at rest at the end of the last. Immutable. Every
 * value must lie in its {@link PhysicalRange} (positions, lengths, limits, gradients, radii, dwell times,
 * the number of sections, stops and points of interest); points of interest lie on the route.
 */
public final class Route {

    private final String name;
    private final List<Section> sections;
    private final List<Stop> stops;
    private final List<PointOfInterest> points;
    private final CurveResistanceFormula curveFormula;
    /** The track profile, made when first asked for (every value it is made of is final). */
    private volatile TrackProfile profile;
    /** The limits last asked for, with the train's maximum and length they were made for. */
    private volatile TrainLimits lastLimits;

    /** A speed limit profile and what it was made for. */
    private static final class TrainLimits {
        final double maxSpeedMps;
        final double lengthM;
        final SpeedLimitProfile limits;

        TrainLimits(double maxSpeedMps, double lengthM, SpeedLimitProfile limits) {
            this.maxSpeedMps = maxSpeedMps;
            this.lengthM = lengthM;
            this.limits = limits;
        }
    }

    private Route(Builder b) {
        this.name = b.name;
        if (b.sections.isEmpty()) {
            throw new IllegalArgumentException("route '" + name + "': sections must list at least one section");
        }
        // The builder refuses the element past each maximum, so that no list grows without bound.
        for (int i = 1; i < b.sections.size(); i++) {
            Section prev = b.sections.get(i - 1);
            Section cur = b.sections.get(i);
            if (Math.abs(cur.startM - prev.endM) > 1e-9) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "route '%s': sections[%d] starts at %s m but sections[%d] ends at %s m (sections must be"
                                + " consecutive and sorted by position)", name, i, cur.startM, i - 1, prev.endM));
            }
        }
        this.sections = Collections.unmodifiableList(new ArrayList<>(b.sections));
        PhysicalRange.ROUTE_LENGTH_M.check("route '" + name + "': length (m)", endM() - startM());
        this.curveFormula = b.curveFormula;
        for (int i = 0; i < sections.size(); i++) {
            Section s = sections.get(i);
            if (s.curveRadiusM != 0.0) {
                try {
                    curveFormula.checkRadius(s.curveRadiusM);
                } catch (IllegalArgumentException e) {
                    throw new IllegalArgumentException("route '" + name + "': sections[" + i + "].curveRadius: "
                            + e.getMessage(), e);
                }
            }
        }
        List<Stop> st = new ArrayList<>(b.stops);
        st.sort(Comparator.comparingDouble(Stop::positionM));
        for (int i = 0; i < st.size(); i++) {
            Stop s = st.get(i);
            if (s.positionM <= startM() || s.positionM > endM()) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "route '%s': stop '%s' at %s m lies outside the route (%s m, %s m]", name, s.name,
                        s.positionM, startM(), endM()));
            }
            if (i > 0 && s.positionM == st.get(i - 1).positionM) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "route '%s': stops '%s' and '%s' are both at %s m (give one stop with the whole dwell)", name,
                        st.get(i - 1).name, s.name, s.positionM));
            }
        }
        this.stops = Collections.unmodifiableList(st);
        List<PointOfInterest> pts = new ArrayList<>(b.points);
        pts.sort(Comparator.comparingDouble(PointOfInterest::positionM));
        for (PointOfInterest p : pts) {
            if (p.positionM < startM() || p.positionM > endM()) {
                throw new IllegalArgumentException(String.format(Locale.ROOT,
                        "route '%s': point of interest '%s' at %s m lies outside the route [%s m, %s m]", name, p.name,
                        p.positionM, startM(), endM()));
            }
        }
        this.points = Collections.unmodifiableList(pts);
    }

    /**
     * Starts a route description.
     *
     * @param name a name for messages and output
     * @return a builder
     */
    public static Builder builder(String name) {
        return new Builder(name);
    }

    /** @return the route's name */
    public String name() {
        return name;
    }

    /** @return the sections in order of position */
    public List<Section> sections() {
        return sections;
    }

    /** @return the intermediate and final stops, in order of position (the end of the route is always a stop) */
    public List<Stop> stops() {
        return stops;
    }

    /** @return the points of interest, in order of position */
    public List<PointOfInterest> pointsOfInterest() {
        return points;
    }

    /** @return the formula that turns curve radii into resistance */
    public CurveResistanceFormula curveFormula() {
        return curveFormula;
    }

    /** @return position where the run starts, m */
    public double startM() {
        return sections.get(0).startM;
    }

    /** @return position where the run ends, m */
    public double endM() {
        return sections.get(sections.size() - 1).endM;
    }

    /** @return route length, m */
    public double lengthM() {
        return endM() - startM();
    }

    /** @return gradients, curves and tunnels of all sections as one profile (made once: it is immutable) */
    public TrackProfile trackProfile() {
        TrackProfile p = profile;
        if (p == null) {
            p = makeTrackProfile();
            profile = p;
        }
        return p;
    }

    private TrackProfile makeTrackProfile() {
        TrackProfile.Builder b = TrackProfile.builder(curveFormula);
        for (Section s : sections) {
            if (s.gradientPermille != 0.0) {
                b.gradient(s.startM, s.endM, s.gradientPermille);
            }
            if (s.curveRadiusM != 0.0) {
                b.curve(s.startM, s.endM, s.curveRadiusM);
            }
            if (s.tunnel != TunnelType.NONE) {
                b.tunnel(s.startM, s.endM, s.tunnel);
            }
        }
        return b.build();
    }

    /**
     * The limits a train may run at along this route: the sections' limits capped by the train's
     * maximum, each restriction held until the train's rear has cleared it.
     *
     * @param trainMaxSpeedMps the train's own limit, m/s
     * @param trainLengthM the train's length, m
     * @return the profile (the one made last if it was for the same maximum and length: it is immutable)
     */
    public SpeedLimitProfile speedLimitProfile(double trainMaxSpeedMps, double trainLengthM) {
        TrainLimits last = lastLimits;
        if (last != null && Double.compare(last.maxSpeedMps, trainMaxSpeedMps) == 0
                && Double.compare(last.lengthM, trainLengthM) == 0) {
            return last.limits;
        }
        SpeedLimitProfile made = makeSpeedLimitProfile(trainMaxSpeedMps, trainLengthM);
        lastLimits = new TrainLimits(trainMaxSpeedMps, trainLengthM, made);
        return made;
    }

    private SpeedLimitProfile makeSpeedLimitProfile(double trainMaxSpeedMps, double trainLengthM) {
        int n = sections.size();
        double[] a = new double[n];
        double[] b = new double[n];
        double[] v = new double[n];
        for (int i = 0; i < n; i++) {
            Section s = sections.get(i);
            a[i] = s.startM;
            b[i] = s.endM;
            v[i] = s.speedLimit.toMps();
        }
        return SpeedLimitProfile.of(a, b, v, trainMaxSpeedMps, trainLengthM);
    }

    /**
     * The same route run the other way: positions mirrored, gradients negated, stops and points
     * mirrored. Stops keep their dwell; the start of this route becomes the final stop.
     *
     * @return the reversed route
     */
    public Route reversed() {
        double a = startM();
        double e = endM();
        Builder b = builder(name + " (reversed)").curveFormula(curveFormula);
        for (int i = sections.size() - 1; i >= 0; i--) {
            Section s = sections.get(i);
            b.section(Section.of(a + e - s.endM, a + e - s.startM, s.speedLimit, -s.gradientPermille,
                    s.curveRadiusM, s.tunnel));
        }
        for (Stop s : stops) {
            if (s.positionM < e) {
                b.stop(s.name, a + e - s.positionM, s.dwellS);
            }
        }
        for (PointOfInterest p : points) {
            b.pointOfInterest(p.name, a + e - p.positionM, p.measuredAt);
        }
        return b.build();
    }

    /** One stretch of line with constant speed limit, gradient, curvature and tunnel. Immutable. */
    public static final class Section {
        private final double startM;
        private final double endM;
        private final Speed speedLimit;
        private final double gradientPermille;
        private final double curveRadiusM;
        private final TunnelType tunnel;

        private Section(double startM, double endM, Speed speedLimit, double gradientPermille, double curveRadiusM,
                        TunnelType tunnel) {
            this.startM = startM;
            this.endM = endM;
            this.speedLimit = speedLimit;
            this.gradientPermille = gradientPermille;
            this.curveRadiusM = curveRadiusM;
            this.tunnel = tunnel;
        }

        /**
         * A section.
         *
         * @param startM start position, m
         * @param endM end position, m, > start
         * @param speedLimit speed limit, > 0
         * @param gradientPermille gradient, ‰ (uphill positive)
         * @param curveRadiusM curve radius, m; 0 for straight track
         * @param tunnel tunnel type
         * @return the section
         */
        public static Section of(double startM, double endM, Speed speedLimit, double gradientPermille,
                                 double curveRadiusM, TunnelType tunnel) {
            PhysicalRange.POSITION_M.check("section start (m)", startM);
            PhysicalRange.POSITION_M.check("section end (m)", endM);
            if (!PhysicalRange.SECTION_LENGTH_M.contains(endM - startM)) {
                throw new IllegalArgumentException("section end " + endM + " m must be at least "
                        + PhysicalRange.SECTION_LENGTH_M.min() + " m after its start " + startM + " m");
            }
            Checks.notNull("section speed limit", speedLimit);
            PhysicalRange.SPEED_LIMIT_KMH.check("section speed limit (km/h)", speedLimit.toKmh());
            PhysicalRange.GRADIENT_PERMILLE.check("section gradient (permille)", gradientPermille);
            if (curveRadiusM != 0.0) {
                PhysicalRange.CURVE_RADIUS_M.check("section curve radius (m, 0 for straight track)", curveRadiusM);
            }
            return new Section(startM, endM, speedLimit, gradientPermille, curveRadiusM,
                    Checks.notNull("section tunnel", tunnel));
        }

        /**
         * A straight open section.
         *
         * @param startM start position, m
         * @param endM end position, m
         * @param speedLimit speed limit
         * @param gradientPermille gradient, ‰
         * @return the section
         */
        public static Section of(double startM, double endM, Speed speedLimit, double gradientPermille) {
            return of(startM, endM, speedLimit, gradientPermille, 0.0, TunnelType.NONE);
        }

        /** @return start position, m */
        public double startM() {
            return startM;
        }

        /** @return end position, m */
        public double endM() {
            return endM;
        }

        /** @return length, m */
        public double lengthM() {
            return endM - startM;
        }

        /** @return speed limit */
        public Speed speedLimit() {
            return speedLimit;
        }

        /** @return gradient, ‰ (uphill positive) */
        public double gradientPermille() {
            return gradientPermille;
        }

        /** @return curve radius, m; 0 on straight track */
        public double curveRadiusM() {
            return curveRadiusM;
        }

        /** @return tunnel type */
        public TunnelType tunnel() {
            return tunnel;
        }
    }

    /** A scheduled stop: the train halts with its head at the position and dwells. Immutable. */
    public static final class Stop {
        private final String name;
        private final double positionM;
        private final double dwellS;

        private Stop(String name, double positionM, double dwellS) {
            this.name = name;
            this.positionM = positionM;
            this.dwellS = dwellS;
        }

        /** @return the stop's name */
        public String name() {
            return name;
        }

        /** @return head position at the stop, m */
        public double positionM() {
            return positionM;
        }

        /** @return dwell time, s */
        public double dwellS() {
            return dwellS;
        }
    }

    /** Whether a point of interest is passed by the train's head or by its rear. */
    public enum Measure {
        /** The moment the head passes. */
        FRONT,
        /** The moment the rear passes (the head is one train length beyond). */
        REAR
    }

    /** A named position whose passing time is reported. Immutable. */
    public static final class PointOfInterest {
        private final String name;
        private final double positionM;
        private final Measure measuredAt;

        private PointOfInterest(String name, double positionM, Measure measuredAt) {
            this.name = name;
            this.positionM = positionM;
            this.measuredAt = measuredAt;
        }

        /** @return the point's name */
        public String name() {
            return name;
        }

        /** @return its position, m */
        public double positionM() {
            return positionM;
        }

        /** @return whether the head or the rear is timed there */
        public Measure measuredAt() {
            return measuredAt;
        }
    }

    /** Collects a route's data. */
    public static final class Builder {
        private final String name;
        private final List<Section> sections = new ArrayList<>();
        private final List<Stop> stops = new ArrayList<>();
        private final List<PointOfInterest> points = new ArrayList<>();
        private CurveResistanceFormula curveFormula = RocklCurveResistance.standardGauge();

        private Builder(String name) {
            this.name = name == null ? "route" : name;
        }

        /**
         * Appends a section; sections must follow each other without gaps.
         *
         * @param section the section
         * @return this builder
         */
        public Builder section(Section section) {
            Checks.notNull("section", section);
            if (sections.size() >= PhysicalRange.MAX_SECTIONS) {
                throw new IllegalArgumentException("route '" + name + "': more than " + PhysicalRange.MAX_SECTIONS
                        + " sections");
            }
            sections.add(section);
            return this;
        }

        /**
         * Appends a straight open section.
         *
         * @param startM start, m
         * @param endM end, m
         * @param speedLimit speed limit
         * @param gradientPermille gradient, ‰
         * @return this builder
         */
        public Builder section(double startM, double endM, Speed speedLimit, double gradientPermille) {
            return section(Section.of(startM, endM, speedLimit, gradientPermille));
        }

        /**
         * Adds an intermediate stop (the end of the route is always a stop).
         *
         * @param stopName name
         * @param positionM head position at the stop, m
         * @param dwellS dwell time, s, not negative
         * @return this builder
         */
        public Builder stop(String stopName, double positionM, double dwellS) {
            if (stops.size() >= PhysicalRange.MAX_STOPS) {
                throw new IllegalArgumentException("route '" + name + "': more than " + PhysicalRange.MAX_STOPS + " stops");
            }
            stops.add(new Stop(stopName, PhysicalRange.POSITION_M.check("stop position (m)", positionM),
                    PhysicalRange.DWELL_S.check("stop dwell (s)", dwellS)));
            return this;
        }

        /**
         * Adds a point of interest.
         *
         * @param pointName name
         * @param positionM position, m
         * @param measuredAt head or rear
         * @return this builder
         */
        public Builder pointOfInterest(String pointName, double positionM, Measure measuredAt) {
            if (points.size() >= PhysicalRange.MAX_POINTS_OF_INTEREST) {
                throw new IllegalArgumentException("route '" + name + "': more than "
                        + PhysicalRange.MAX_POINTS_OF_INTEREST + " points of interest");
            }
            points.add(new PointOfInterest(pointName, Checks.finite("point of interest position (m)", positionM),
                    Checks.notNull("point of interest measure", measuredAt)));
            return this;
        }

        /**
         * @param formula the curve resistance formula (Röckl standard gauge by default)
         * @return this builder
         */
        public Builder curveFormula(CurveResistanceFormula formula) {
            this.curveFormula = Checks.notNull("curve formula", formula);
            return this;
        }

        /** @return the validated route */
        public Route build() {
            return new Route(this);
        }
    }
}
