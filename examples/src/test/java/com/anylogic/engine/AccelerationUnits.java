package com.anylogic.engine;

/** Test stand-in of AnyLogic's acceleration units (test code only): the one the adapter template uses. */
public enum AccelerationUnits {
    /** Metres per second squared. */
    MPS_SQ
}
