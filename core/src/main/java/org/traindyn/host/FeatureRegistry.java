package org.traindyn.host;

import java.util.IdentityHashMap;
import java.util.Map;
import org.traindyn.driving.Course;
import org.traindyn.driving.SpeedLimitProfile;
import org.traindyn.network.Direction;
import org.traindyn.network.TrackRoute;
import org.traindyn.physics.Checks;
import org.traindyn.physics.CurveResistanceFormula;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.TrackResistance;
import org.traindyn.physics.TrainModel;
import org.traindyn.physics.TunnelType;

/**
 * The curves, gradients, tunnels and speed limits registered track by track (on our polylines, or on a host tool's
 * track objects, by identity), and the courses made of them: along a train's route, or of the track under a host
 * that has no route. A version that changes with every registration tells a course made earlier to be made again.
 */
final class FeatureRegistry {

    private final Map<Object, TrackFeatures> features = new IdentityHashMap<>();
    /** Changes whenever a feature is registered or a setting a course depends on changes. */
    private long version;
    /** The last course built for each of the last few trains, whose closed forms a new course of the train shares. */
    private final TrainModel[] donorTrains = new TrainModel[8];
    private final Course[] donorCourses = new Course[8];
    private int nextDonor;

    /** @return a number that changes whenever a feature is registered or a setting a course depends on changes */
    long version() {
        return version;
    }

    /** A setting a course depends on changed (the mass model): courses are made again. */
    void changed() {
        version++;
    }

    void arc(Object track, int radius, CurveResistanceFormula formula) {
        Checks.notNull("track", track);
        try {
            featuresOf(track).curve(radius, formula);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("addArc: " + e.getMessage(), e);
        }
    }

    void gradient(Object track, double permille) {
        Checks.notNull("track", track);
        featuresOf(track).gradient(Checks.finite("addGradient: gradient (permille)", permille));
    }

    void tunnel(Object track, boolean singleTrack) {
        Checks.notNull("track", track);
        featuresOf(track).tunnel(singleTrack ? TunnelType.SINGLE_TRACK : TunnelType.DOUBLE_TRACK);
    }

    void speedLimit(Object track, double kmh) {
        Checks.notNull("track", track);
        featuresOf(track).speedLimit(Checks.positive("addSpeedLimit: speed limit (km/h)", kmh) / 3.6);
    }

    /** Every registered curve's resistance from a new formula. */
    void recomputeCurves(CurveResistanceFormula formula) {
        for (TrackFeatures f : features.values()) {
            f.recomputeCurve(formula);
        }
        version++;
    }

    private TrackFeatures featuresOf(Object track) {
        if (track instanceof CharSequence || track instanceof Number || track instanceof Boolean
                || track instanceof Character) {
            throw new IllegalArgumentException("a track feature must be registered on a track (a ShapePolyLine or"
                    + " the host tool's track object), not on the " + track.getClass().getSimpleName() + " '"
                    + track + "'");
        }
        version++;
        return features.computeIfAbsent(track, p -> new TrackFeatures());
    }

    /** The features of one route leg's track: registered on its polyline, or on the track itself. */
    private TrackFeatures on(TrackRoute.Leg leg) {
        TrackFeatures f = features.get(leg.track().shape());
        if (f == null) {
            f = features.get(leg.track());
        }
        return f;
    }

    /**
     * The course along a train's route: the features registered on each track (or carried by it),
     * with the gradient turned into a fall where the train runs against the track's direction.
     */
    Course routeCourse(HostedTrain st, TrackRoute route, TrainModel tc, DynamicsSettings settings) {
        if (st.course != null && st.courseKey == route && st.courseVersion == version
                && st.courseCharacteristics == tc) {
            return st.course;
        }
        TrackProfile.Builder profile = TrackProfile.builder(settings.curveFormula());
        for (int i = 0; i < route.legCount(); i++) {
            TrackRoute.Leg leg = route.leg(i);
            TrackFeatures f = on(leg);
            if (f == null) {
                continue;
            }
            boolean forward = leg.direction() == Direction.FORWARD;
            if (f.gradientPermille(forward) != 0.0) {
                profile.gradient(leg.startM(), leg.endM(), f.gradientPermille(forward));
            }
            if (f.radiusM() != 0) {
                profile.curve(leg.startM(), leg.endM(), f.radiusM());
            }
            if (f.tunnel() != TunnelType.NONE) {
                profile.tunnel(leg.startM(), leg.endM(), f.tunnel());
            }
        }
        TrackProfile built = profile.build();
        Course c = Course.of(tc, built, settings.massModel(),
                limitsAlong(route, tc.speedLimitTag(), tc.maxSpeedMps(), tc.lengthM()), new double[0]);
        shareClosedForms(c, tc);
        st.courseTrack = settings.massModel() == MassModel.POINT_MASS ? built.resistance(MassModel.POINT_MASS,
                tc.lengthM()) : null;
        st.courseKey = route;
        st.courseVersion = version;
        st.courseCharacteristics = tc;
        return c;
    }

    /**
     * Gives a new course the closed forms found on the last course built for the same train (kept for the last few
     * kinds of train: the trains of a simulation are mostly of a few), and makes it the one the next course shares.
     */
    private void shareClosedForms(Course c, TrainModel tc) {
        for (int i = 0; i < donorTrains.length; i++) {
            if (donorTrains[i] == tc) {
                c.shareClosedFormsOf(donorCourses[i]);
                donorCourses[i] = c;
                return;
            }
        }
        donorTrains[nextDonor] = tc;
        donorCourses[nextDonor] = c;
        nextDonor = (nextDonor + 1) % donorTrains.length;
    }

    /** The course of a host without a route: the track under its head, the same everywhere. */
    Course trackCourse(HostedTrain st, TrainHost train, TrainModel tc) {
        Object key = train.trackKey();
        boolean forward = train.headsTowardsTrackEnd();
        if (st.course != null && st.courseKey == key && key != null && st.courseForward == forward
                && st.courseVersion == version && st.courseCharacteristics == tc) {
            return st.course;
        }
        TrackFeatures f = key == null ? null : features.get(key);
        Course c = f == null ? Course.uniform(tc, 0.0, 0.0, 0.0, Double.POSITIVE_INFINITY)
                : Course.uniform(tc, f.gradientPermille(forward), f.curvePermille(), f.tunnelPermille(),
                        f.speedLimitMps());
        double permille = f == null ? 0.0 : f.gradientPermille(forward) + f.curvePermille() + f.tunnelPermille();
        st.courseTrack = new TrackResistance() {
            @Override
            public double specificResistance(double headPositionM) {
                return permille;
            }

            @Override
            public void components(double headPositionM, double[] out) {
                throw new UnsupportedOperationException("the total only");
            }
        };
        st.courseKey = key;
        st.courseForward = forward;
        st.courseVersion = version;
        st.courseCharacteristics = tc;
        return c;
    }

    /**
     * The line limits along a route: each track's own and the ones registered here.
     *
     * @param route the route
     * @param maxSpeedMps the train's own maximum, m/s
     * @param lengthM the train's length, m
     * @return the limits with the rear-clearing rule
     */
    SpeedLimitProfile lineLimits(TrackRoute route, double maxSpeedMps, double lengthM) {
        return limitsAlong(route, null, maxSpeedMps, lengthM);
    }

    /**
     * The limits along a route, leg by leg: each track's own for the direction (and the tag, where it gives one)
     * and the ones registered here, whichever is lower.
     */
    private SpeedLimitProfile limitsAlong(TrackRoute route, String tag, double maxSpeedMps, double lengthM) {
        int n = route.legCount();
        double[] starts = new double[n];
        double[] ends = new double[n];
        double[] limits = new double[n];
        for (int i = 0; i < n; i++) {
            TrackRoute.Leg leg = route.leg(i);
            starts[i] = leg.startM();
            ends[i] = leg.endM();
            limits[i] = leg.track().speedLimitMps(leg.direction(), tag);
            TrackFeatures f = on(leg);
            if (f != null) {
                limits[i] = Math.min(limits[i], f.speedLimitMps());
            }
        }
        return SpeedLimitProfile.of(starts, ends, limits, maxSpeedMps, lengthM);
    }
}
