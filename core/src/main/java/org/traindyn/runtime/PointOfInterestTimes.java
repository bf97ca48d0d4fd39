package org.traindyn.runtime;

import java.util.Arrays;
import java.util.List;

/** Records when the head reaches each point of interest (for rear points: one train length beyond). */
final class PointOfInterestTimes {

    private final String[] names;
    private final double[] positions;
    private final double[] headPositions;
    private int next;

    PointOfInterestTimes(Route route, double trainLengthM) {
        List<Route.PointOfInterest> pts = route.pointsOfInterest();
        int n = pts.size();
        double[] head = new double[n];
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) {
            Route.PointOfInterest p = pts.get(i);
            head[i] = p.measuredAt() == Route.Measure.REAR ? p.positionM() + trainLengthM : p.positionM();
            if (head[i] < route.startM() || head[i] > route.endM()) {
                // RunningTimeCalculator refuses such points before a calculation starts.
                throw new IllegalArgumentException("point of interest '" + p.name() + "': the head is never at "
                        + head[i] + " m");
            }
            order[i] = i;
        }
        // A stable sort by head position (the route's points are sorted by their own position; rear points
        // move by the train's length): O(n log n), where an insertion sort took seconds for 100,000 points.
        Arrays.sort(order, (a, b) -> Double.compare(head[a], head[b]));
        names = new String[n];
        positions = new double[n];
        headPositions = new double[n];
        for (int i = 0; i < n; i++) {
            Route.PointOfInterest p = pts.get(order[i]);
            names[i] = p.name();
            positions[i] = p.positionM();
            headPositions[i] = head[order[i]];
        }
    }

    /** @return head positions at which points are timed, m, sorted */
    double[] headPositions() {
        return headPositions.clone();
    }

    /** Adds a timed point for every point the head has reached by now. */
    void passedUpTo(double headM, double timeS, double speedMps, List<TimedPoint> out) {
        while (next < headPositions.length && headPositions[next] <= headM + Math.max(1e-9, 8.0 * Math.ulp(headM))) {
            out.add(new TimedPoint(names[next], TimedPoint.Kind.POINT_OF_INTEREST, positions[next], timeS, speedMps,
                    timeS));
            next++;
        }
    }
}
