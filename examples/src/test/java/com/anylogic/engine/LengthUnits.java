package com.anylogic.engine;

/** Test stand-in of AnyLogic's length units (test code only): the one the adapter template uses. */
public enum LengthUnits {
    /** Metres. */
    METER
}
