package org.traindyn.testing;

import java.util.function.DoubleSupplier;
import org.traindyn.TrainCharacteristics;
import org.traindyn.host.HostCapabilities;
import org.traindyn.host.TrainHost;
import org.traindyn.network.ShapePolyLine;

/**
 * A train of "another tool", as an AnyLogic Train subclass would be: it does not extend our Train,
 * it only implements {@link TrainHost} (the paper's host: one acceleration a period), and moves itself
 * between calculations with constant acceleration towards the speed it was set (then holds it).
 * It runs along a sequence of track shapes laid end to end.
 */
public final class KinematicHost implements TrainHost {

    private final TrainCharacteristics characteristics;
    private final DoubleSupplier clock;
    private final ShapePolyLine[] shapes;
    private double t0;
    private double s0;
    private double v0;
    private double accel;
    private double target;
    private double stopAtM = Double.POSITIVE_INFINITY;

    /**
     * @param characteristics the train it carries
     * @param clock the host tool's clock, s
     * @param shapes the tracks it runs along, laid end to end
     */
    public KinematicHost(TrainCharacteristics characteristics, DoubleSupplier clock, ShapePolyLine... shapes) {
        this.characteristics = characteristics;
        this.clock = clock;
        this.shapes = shapes;
    }

    /**
     * @param t a time, s
     * @return the distance run since the start at that time, m
     */
    public double positionAt(double t) {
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

    /**
     * @param t a time, s
     * @return its speed at that time, m/s
     */
    public double speedAt(double t) {
        double dt = t - t0;
        if (accel == 0.0) {
            return v0 == target ? v0 : target;
        }
        double reach = (target - v0) / accel;
        return dt >= reach ? target : v0 + accel * dt;
    }

    /** @return the distance run since the start, m, now */
    public double position() {
        return positionAt(clock.getAsDouble());
    }

    /** @param positionM where it must stop, m from the start (what {@link #stopDistanceM()} measures to) */
    public void stopAt(double positionM) {
        this.stopAtM = positionM;
    }

    @Override
    public TrainCharacteristics trainCharacteristics() {
        return characteristics;
    }

    @Override
    public HostCapabilities hostCapabilities() {
        return HostCapabilities.paperHost();
    }

    @Override
    public double speedMps() {
        return speedAt(clock.getAsDouble());
    }

    @Override
    public void driveMps(double accelerationMps2, double speedMps) {
        double t = clock.getAsDouble();
        s0 = positionAt(t);
        v0 = speedAt(t);
        t0 = t;
        accel = accelerationMps2;
        target = speedMps;
        if (accel == 0.0) {
            v0 = speedMps;
        }
    }

    @Override
    public Object trackKey() {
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
    public double headOffsetM() {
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
    public double stopDistanceM() {
        return stopAtM - position();
    }

    @Override
    public String toString() {
        return "host train";
    }
}
