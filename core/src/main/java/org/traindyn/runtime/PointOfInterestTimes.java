package org.traindyn.runtime;

import java.util.List;

/** Records when the head reaches each point of interest (for rear points: one train length beyond). */
final class PointOfInterestTimes {

    private final String[] names;
    private final double[] positions;
    private final double[] headPositions;
    private int next;

    PointOfInterestTimes(Route route, double trainLengthM) {
        List<Route.PointOfInterest> pts = route.pointsOfInterest();
        int n = 0;
        for (Route.PointOfInterest p : pts) {
            if (head(p, trainLengthM) >= route.startM() && head(p, trainLengthM) <= route.endM()) {
                n++;
            }
        }
        names = new String[n];
        positions = new double[n];
        headPositions = new double[n];
        int i = 0;
        for (Route.PointOfInterest p : pts) {
            double h = head(p, trainLengthM);
            if (h >= route.startM() && h <= route.endM()) {
                names[i] = p.name();
                positions[i] = p.positionM();
                headPositions[i] = h;
                i++;
            }
        }
        sortByHead();
    }

    private static double head(Route.PointOfInterest p, double lengthM) {
        return p.measuredAt() == Route.Measure.REAR ? p.positionM() + lengthM : p.positionM();
    }

    private void sortByHead() {
        for (int i = 1; i < headPositions.length; i++) {
            for (int j = i; j > 0 && headPositions[j - 1] > headPositions[j]; j--) {
                swap(j, j - 1);
            }
        }
    }

    private void swap(int a, int b) {
        double h = headPositions[a];
        headPositions[a] = headPositions[b];
        headPositions[b] = h;
        double p = positions[a];
        positions[a] = positions[b];
        positions[b] = p;
        String n = names[a];
        names[a] = names[b];
        names[b] = n;
    }

    /** @return head positions at which points are timed, m, sorted */
    double[] headPositions() {
        return headPositions.clone();
    }

    /** Adds a timed point for every point the head has reached by now. */
    void passedUpTo(double headM, double timeS, double speedMps, List<TimedPoint> out) {
        while (next < headPositions.length && headPositions[next] <= headM + 1e-9) {
            out.add(new TimedPoint(names[next], TimedPoint.Kind.POINT_OF_INTEREST, positions[next], timeS, speedMps,
                    timeS));
            next++;
        }
    }
}
