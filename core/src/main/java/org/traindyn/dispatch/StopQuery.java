package org.traindyn.dispatch;

import org.traindyn.network.TrackRoute;

/** An answer of {@link MovementAuthority#distanceToStopM(double)} and the state it holds for. */
final class StopQuery {
    double timeS = Double.NaN;
    long occupancyChanges;
    long interlockingChanges;
    TrackRoute route;
    double targetM;
    double authorityM;
    boolean authorityFixed;
    double marginM;
    double distanceM;

    boolean sameAs(MovementAuthority a, double now, double stopTargetM) {
        Dispatcher d = a.dispatcher();
        return now == timeS && d.occupancy().changes() == occupancyChanges
                && d.interlocking().changes() == interlockingChanges && a.running().route() == route
                && stopTargetM == targetM && a.distanceM() == authorityM && a.endsAtFixedPlace() == authorityFixed
                && d.safetyMarginM() == marginM;
    }

    void remember(MovementAuthority a, double now, double stopTargetM, double distance) {
        Dispatcher d = a.dispatcher();
        timeS = now;
        occupancyChanges = d.occupancy().changes();
        interlockingChanges = d.interlocking().changes();
        route = a.running().route();
        targetM = stopTargetM;
        authorityM = a.distanceM();
        authorityFixed = a.endsAtFixedPlace();
        marginM = d.safetyMarginM();
        distanceM = distance;
    }
}
