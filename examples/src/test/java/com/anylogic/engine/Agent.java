package com.anylogic.engine;

/** Test stand-in of AnyLogic's agent base class (test code only, never in a JAR), as small as the adapter template needs. */
public class Agent {
    /** Only for subclasses. */
    protected Agent() {
    }
}
