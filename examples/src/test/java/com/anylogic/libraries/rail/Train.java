package com.anylogic.libraries.rail;

import com.anylogic.engine.AccelerationUnits;
import com.anylogic.engine.Agent;
import com.anylogic.engine.SpeedUnits;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Test stand-in of AnyLogic's train (test code only): one car, a speed the test sets, and a log of
 * the calls the adapter template makes. Like AnyLogic it refuses a zero speed while moving
 * ("You cannot manually stop the train while it is moving") and a cruise speed of 0.
 */
public class Train extends Agent {
    /** The head car. */
    public final RailCar head = new RailCar();
    /** The present speed, m/s, set by the test. */
    public double speedMps;
    /** Every call, as "name value unit". */
    public final List<String> calls = new ArrayList<>();

    /**
     * @param index 0 for the first car
     * @return the car
     */
    public Agent getCar(int index) {
        return head;
    }

    /**
     * @param units MPS
     * @return the speed
     */
    public double getSpeed(SpeedUnits units) {
        return speedMps;
    }

    /**
     * @param value acceleration
     * @param units MPS_SQ
     */
    public void setAcceleration(double value, AccelerationUnits units) {
        log("setAcceleration", value, units);
    }

    /**
     * @param value deceleration, positive
     * @param units MPS_SQ
     */
    public void setDeceleration(double value, AccelerationUnits units) {
        if (!(value > 0.0)) {
            throw new IllegalArgumentException("deceleration must be > 0, was " + value);
        }
        log("setDeceleration", value, units);
    }

    /**
     * @param value cruise speed, &gt; 0
     * @param units MPS
     */
    public void setCruiseSpeed(double value, SpeedUnits units) {
        if (!(value > 0.0)) {
            throw new IllegalArgumentException("cruise speed must be > 0, was " + value);
        }
        log("setCruiseSpeed", value, units);
    }

    /**
     * @param value target speed
     * @param units MPS
     */
    public void accelerateTo(double value, SpeedUnits units) {
        if (speedMps > 0.0 && !(value > 0.0)) {
            throw new IllegalStateException("You cannot manually stop the train while it is moving");
        }
        log("accelerateTo", value, units);
    }

    private void log(String name, double value, Object units) {
        calls.add(String.format(Locale.ROOT, "%s %.9f %s", name, value, units));
    }
}
