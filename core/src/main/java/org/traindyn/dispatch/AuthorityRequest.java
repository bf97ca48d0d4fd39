package org.traindyn.dispatch;

import org.traindyn.network.TrackRoute;

/**
 * A request for authority and what it met: asked again at the same instant, with the same authority and horizon,
 * and with nothing moved or released anywhere since (what others reserve meanwhile can only refuse more), it
 * meets the same.
 */
final class AuthorityRequest {
    double timeS = Double.NaN;
    double horizonM;
    double authorityM;
    boolean authorityFixed;
    TrackRoute route;
    long occupancyChanges;
    long releases;
    boolean blocked;

    boolean sameAs(MovementAuthority a, TrackRoute r, double now, double horizon) {
        Dispatcher d = a.dispatcher();
        return now == timeS && horizon == horizonM && a.distanceM() == authorityM
                && a.endsAtFixedPlace() == authorityFixed && r == route
                && d.occupancy().changes() == occupancyChanges
                && d.interlocking().releases() == releases;
    }

    void remember(MovementAuthority a, TrackRoute r, double now, double horizon, boolean wasBlocked) {
        Dispatcher d = a.dispatcher();
        timeS = now;
        horizonM = horizon;
        authorityM = a.distanceM();
        authorityFixed = a.endsAtFixedPlace();
        route = r;
        occupancyChanges = d.occupancy().changes();
        releases = d.interlocking().releases();
        blocked = wasBlocked;
    }
}
