package org.traindyn.driving;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;

import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.MassModel;
import org.traindyn.physics.TrackProfile;
import org.traindyn.physics.integration.ClosedFormIntegrator;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.testing.TestTrains;

/**
 * The closed forms of a train's motion found on one course serve another course of the same train (they depend on
 * the train and the track resistance alone): a course built anew for the next route or the next train of its kind
 * shares them, drives to the same bits as one that finds them itself, and a course of another train keeps its own.
 */
class CourseClosedFormsTest {

    private static final double LINE_M = 20_000.0;

    private static Course course(TrainCharacteristics train, double gradientStartM) {
        TrackProfile profile = TrackProfile.builder().gradient(gradientStartM, gradientStartM + 3000.0, 6.0)
                .gradient(gradientStartM + 3000.0, gradientStartM + 5000.0, -4.0).build();
        SpeedLimitProfile limits = SpeedLimitProfile.of(new double[] {0.0}, new double[] {LINE_M},
                new double[] {train.maxSpeedMps()}, train.maxSpeedMps(), train.lengthM());
        return Course.of(train, profile, MassModel.POINT_MASS, limits, new double[0]);
    }

    /** Drives full power from rest for ten minutes at most, piece by piece; returns {position, speed, time}. */
    private static double[] drive(Course c) {
        Driver d = Driver.followingClosedForms(new ClosedFormIntegrator());
        double[] y = new double[MotionIntegrator.STATE_SIZE];
        c.setStop(LINE_M, Course.StopKind.EXACT, 0.0, 0.0);
        double t = 0.0;
        for (int k = 0; k < 10_000 && t < 600.0 && y[MotionIntegrator.POSITION] < LINE_M - 1.0; k++) {
            t += d.drive(c, y, Double.POSITIVE_INFINITY, 600.0 - t, 2.0).durationS();
        }
        return new double[] {y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED], t};
    }

    @Test
    void aCourseOfTheSameTrainSharesTheClosedFormsAndDrivesToTheSameBits() {
        TrainCharacteristics train = TestTrains.osrdStandard();
        Course first = course(train, 2000.0);
        drive(first);
        Course alone = course(train, 4000.0);
        Course sharing = course(train, 4000.0);
        sharing.shareClosedFormsOf(first);
        assertSame(first.closedFormLaws(), sharing.closedFormLaws(), "the same laws and runs");
        assertNotSame(first.closedFormLaws(), alone.closedFormLaws());
        double[] a = drive(alone);
        double[] b = drive(sharing);
        for (int i = 0; i < a.length; i++) {
            assertEquals(Double.doubleToLongBits(a[i]), Double.doubleToLongBits(b[i]), "state " + i + ": " + a[i]
                    + " alone, " + b[i] + " sharing");
        }
    }

    @Test
    void aCourseOfAnotherTrainKeepsItsOwnClosedForms() {
        Course first = course(TestTrains.osrdStandard(), 2000.0);
        Course other = course(TestTrains.osrdStandardForceBraking(), 2000.0);
        other.shareClosedFormsOf(first);
        assertNotSame(first.closedFormLaws(), other.closedFormLaws());
    }
}
