package com.anylogic.engine;

/** Test stand-in of AnyLogic's speed units (test code only): the one the adapter template uses. */
public enum SpeedUnits {
    /** Metres per second. */
    MPS
}
