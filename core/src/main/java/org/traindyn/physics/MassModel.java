package org.traindyn.physics;

/** Where the train's weight acts when the track under it changes. */
public enum MassModel {
    /** All of the train's mass at its head (the paper). */
    POINT_MASS,
    /** The mass spread evenly over the train's length: track resistance is averaged from tail to head. */
    HOMOGENEOUS_STRIP
}
