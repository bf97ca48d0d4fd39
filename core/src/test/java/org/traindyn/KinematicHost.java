package org.traindyn;

import java.util.function.DoubleSupplier;
import org.traindyn.network.ShapePolyLine;

/**
 * A train of "another tool", as an AnyLogic Train subclass would be: it does not extend our Train,
 * it only implements {@link DynamicTrain} with AnyLogic-style getters and setters, and moves itself
 * between calculations with constant acceleration towards the speed it was set (then holds it).
 * It runs along a sequence of track shapes laid end to end.
 */
final class KinematicHost implements DynamicTrain {

    private final TrainCharacteristics characteristics;
    private final DoubleSupplier clock;
    private final ShapePolyLine[] shapes;
    private double t0;
    private double s0;
    private double v0;
    private double accel;
    private double target;
    private double stopAtM = Double.POSITIVE_INFINITY;

    KinematicHost(TrainCharacteristics characteristics, DoubleSupplier clock, ShapePolyLine... shapes) {
        this.characteristics = characteristics;
        this.clock = clock;
        this.shapes = shapes;
    }

    /** Distance run since the start, m, at a time. */
    double positionAt(double t) {
        double dt = t - t0;
        if (accel == 0.0 || v0 == target) {
            return s0 + v0 * dt;
        }
        double reach = (target - v0) / accel;
        if (dt <= reach) {
            return s0 + v0 * dt + 0.5 * accel * dt * dt;
        }
        return s0 + v0 * reach + 0.5 * accel * reach * reach + target * (dt - reach);
    }

    double speedAt(double t) {
        double dt = t - t0;
        if (accel == 0.0) {
            return v0 == target ? v0 : target;
        }
        double reach = (target - v0) / accel;
        return dt >= reach ? target : v0 + accel * dt;
    }

    double position() {
        return positionAt(clock.getAsDouble());
    }

    void stopAt(double positionM) {
        this.stopAtM = positionM;
    }

    @Override
    public TrainCharacteristics getTrainCharacteristics() {
        return characteristics;
    }

    @Override
    public double getSpeed() {
        return speedAt(clock.getAsDouble());
    }

    @Override
    public void setAcceleration(double accelerationMps2) {
        double t = clock.getAsDouble();
        s0 = positionAt(t);
        v0 = speedAt(t);
        t0 = t;
        target = v0;
        accel = accelerationMps2;
    }

    @Override
    public void setSpeed(double speedMps) {
        double t = clock.getAsDouble();
        if (t != t0) {
            setAcceleration(0.0);
        }
        target = speedMps;
        if (accel == 0.0) {
            v0 = speedMps;
        }
    }

    @Override
    public ShapePolyLine getTrackShape() {
        double s = position();
        for (ShapePolyLine shape : shapes) {
            if (s < shape.length()) {
                return shape;
            }
            s -= shape.length();
        }
        return null;
    }

    @Override
    public double getOffset() {
        double s = position();
        for (ShapePolyLine shape : shapes) {
            if (s < shape.length()) {
                return s;
            }
            s -= shape.length();
        }
        return s;
    }

    @Override
    public double getDistanceToStop() {
        return stopAtM - position();
    }

    @Override
    public String toString() {
        return "host train";
    }
}
