package org.traindyn;

/**
 * How a train's motion is planned: at constant rates by the train itself (a plain {@link Train}, and a
 * {@link DynTrain} until the dynamics take it over), or by the dynamics ({@link TrainDynamics} calculates its
 * speeds). Chosen when the train is made and again when the dynamics take it over or let it go, so that the train
 * never asks which it is.
 */
abstract class MotionPlanning {

    /** @return true if the dynamics plan the train */
    abstract boolean byDynamics();

    /** Something the plan depends on changed (a move, the cruise speed, an arrival that ran onto nothing). */
    abstract void changed(Train train);

    /** The cyclic supervision has brought the train's movement authority up to date. */
    abstract void supervised(Train train, boolean authorityGrew);

    /** The train was waiting for a route, and releases of other trains let its authority grow. */
    abstract void authorityGrewOnRetry(Train train);

    /** The train's milestone event: the end of its piece, a halt, the head at a target it runs on past. */
    abstract void milestone(Train train);

    /** Planning at constant rates: every change plans the train again, to its next milestone. */
    static final class ConstantRates extends MotionPlanning {

        /** Made when the train is first planned (its course along the route is a kilobyte or more). */
        private ConstantRateDriver driver;

        @Override
        boolean byDynamics() {
            return false;
        }

        @Override
        void changed(Train train) {
            replan(train);
        }

        @Override
        void supervised(Train train, boolean authorityGrew) {
            replan(train);
        }

        @Override
        void authorityGrewOnRetry(Train train) {
            replan(train);
        }

        @Override
        void milestone(Train train) {
            replan(train);
        }

        private void replan(Train t) {
            RailModel model = t.getModel();
            double now = model.time();
            // Without a move under way a train never speeds up: it stands, or rolls on to where it must stop.
            double v = t.motion.speedAt(now);
            double cruise = t.onArrival == null ? Math.min(t.getMoveCruiseSpeedMps(), v) : t.getMoveCruiseSpeedMps();
            double s = t.headAt(now);
            double stop = t.distanceToStopM();
            boolean moves = stop < t.distanceToStopTargetM() - 1e-6;
            TrainDynamics td = model.simulation().attachmentOrNull(TrainDynamics.class);
            if (driver == null) {
                driver = new ConstantRateDriver(model.constantRateDriving());
            }
            driver.plan(now, t.route, s, v, stop, moves, cruise, t.getAccelerationMps2(), t.getDecelerationMps2(),
                    t.getLengthM(), td == null ? null : td.lineLimits(t.route, Double.MAX_VALUE, t.getLengthM()),
                    td == null ? 0 : td.featuresVersion());
            t.motion = driver.motion;
            t.getMovementAuthority().motionChanged();
            t.scheduleMilestone(driver.replanAtS);
            t.getMovementAuthority().scheduleRelease();
            t.checkArrival();
        }
    }

    /** Planning by the dynamics: the train runs the pieces it is given and looks for its arrival. */
    static final class ByDynamics extends MotionPlanning {

        /** The one instance: it keeps nothing of a train. */
        static final ByDynamics INSTANCE = new ByDynamics();

        private ByDynamics() {
        }

        @Override
        boolean byDynamics() {
            return true;
        }

        @Override
        void changed(Train train) {
            // The next calculation plans the train from what changed.
        }

        @Override
        void supervised(Train train, boolean authorityGrew) {
            if (authorityGrew) {
                train.authorityGrew();
            } else {
                train.lookedAtUnchanged();
            }
            train.checkArrival();
        }

        @Override
        void authorityGrewOnRetry(Train train) {
            train.authorityGrew();
        }

        @Override
        void milestone(Train train) {
            train.checkArrival();
            train.scheduleMilestoneIfNone();
        }
    }
}
