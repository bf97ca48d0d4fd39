package org.traindyn.driving;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.traindyn.testing.Tolerances.EXACT;

import org.junit.jupiter.api.Test;
import org.traindyn.TrainCharacteristics;
import org.traindyn.physics.DavisResistance;
import org.traindyn.physics.DrivingMode;
import org.traindyn.physics.MotionEquation;
import org.traindyn.physics.integration.MotionEvent;
import org.traindyn.physics.integration.MotionIntegrator;
import org.traindyn.physics.integration.MotionPropagator;
import org.traindyn.physics.integration.RungeKutta4Integrator;
import org.traindyn.testing.TestTrains;

/**
 * The driver's detectors and handlers: a detector re-armed between steps watches its new threshold from the next
 * step on, the handler puts the state exactly on it and records why the piece ended. Expected times from constant
 * acceleration: a = (F − A)/(m·ρ), t = v/a, s = a·t²/2.
 */
class DrivingDetectorsTest {

    private static final double EFFORT_N = 200_000.0;
    private static final double RESISTANCE_N = 20_000.0;
    private static final double A_MPS2 = (EFFORT_N - RESISTANCE_N) / TestTrains.EQUIVALENT_MASS_KG;

    private static final TrainCharacteristics TRAIN = TestTrains.constantEffort(EFFORT_N,
            new DavisResistance(RESISTANCE_N, 0.0, 0.0), 0.5);
    private static final MotionEquation LEVEL = TestTrains.onLevelTrack(TRAIN);

    /** Steps of 1 s at full traction until the event ends one; the time taken, s. */
    private static double untilEvent(MotionPropagator p, double[] y, MotionEvent event) {
        double t = 0.0;
        for (int i = 0; i < 1000; i++) {
            t += p.advance(LEVEL, DrivingMode.ACCELERATING, y, 1.0, event);
            if (p.lastEvent() != null) {
                assertSame(event, p.lastEvent());
                return t;
            }
        }
        throw new AssertionError(event + " never happened");
    }

    @Test
    void aTargetSpeedReArmedBetweenStepsIsReachedExactlyAtEachNewTarget() {
        Piece piece = new Piece();
        TargetSpeedDetector limit = new TargetSpeedDetector("limit reached",
                new ReachTargetSpeed(piece, Piece.Ending.LIMIT_REACHED));
        MotionPropagator p = new MotionPropagator(new RungeKutta4Integrator());
        double[] y = {0.0, 0.0, 0.0};
        double t = 0.0;
        for (double target : new double[] {10.0, 20.0}) {
            piece.begin(y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED]);
            limit.rearm(target);
            t += untilEvent(p, y, limit);
            assertEquals(target, y[MotionIntegrator.SPEED], 0.0, "exactly the target, m/s");
            assertEquals(Piece.Ending.LIMIT_REACHED, piece.ending());
            // RK4 is exact for a constant acceleration, and Newton's method on g = v − target, linear in time, finds
            // the crossing at once: the time to the rounding of its sum over the steps.
            assertEquals(target / A_MPS2, t, EXACT, "time to reach " + target + " m/s, s");
        }
    }

    @Test
    void aBreakpointReArmedBetweenStepsIsReachedExactlyAtEachNewBreakpoint() {
        Piece piece = new Piece();
        BreakpointDetector breakpoint = new BreakpointDetector(new ReachBreakpoint(piece));
        MotionPropagator p = new MotionPropagator(new RungeKutta4Integrator());
        double[] y = {0.0, 0.0, 0.0};
        double t = 0.0;
        for (double at : new double[] {100.0, 400.0}) {
            piece.begin(y[MotionIntegrator.POSITION], y[MotionIntegrator.SPEED]);
            breakpoint.rearm(at);
            t += untilEvent(p, y, breakpoint);
            assertEquals(at, y[MotionIntegrator.POSITION], 0.0, "exactly on the breakpoint, m");
            assertEquals(Piece.Ending.BREAKPOINT, piece.ending());
            assertEquals(Math.sqrt(2.0 * at / A_MPS2), t, EXACT, "time to reach " + at + " m, s");
        }
    }

    @Test
    void aBrakingPointEndsThePieceWithTheStateAsLocated() {
        Piece piece = new Piece();
        piece.begin(0.0, 0.0);
        BrakingPointDetector detector = new BrakingPointDetector(new ReachBrakingPoint(piece));
        double[] y = {123.0, 4.5, 6.0};
        assertEquals(MotionEvent.Action.STOP, new ReachBrakingPoint(piece).eventOccurred(detector, y));
        assertEquals(Piece.Ending.BRAKING_POINT, piece.ending());
        assertEquals(123.0, y[MotionIntegrator.POSITION], 0.0);
        assertEquals(4.5, y[MotionIntegrator.SPEED], 0.0);
    }

    @Test
    void aLeadsBrakingPointIsNoEventWithoutAMovingStopPoint() {
        Course course = Course.uniform(TRAIN, 0.0, 0.0, 0.0, 30.0);
        LeadBrakingPointDetector detector = new LeadBrakingPointDetector(new ReachBrakingPoint(new Piece()));
        detector.rearm(course);
        assertEquals(-1.0, detector.g(0.0, 20.0), 0.0, "no stop point set");
        course.setStop(1000.0, Course.StopKind.EXACT, 0.0, 20.0);
        course.setMovingLeadS(1.0);
        assertEquals(-1.0, detector.g(0.0, 20.0), 0.0, "a stop point that does not move");
    }
}
