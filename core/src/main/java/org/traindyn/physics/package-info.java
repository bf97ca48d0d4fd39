/** The forces acting on one train and its equation of motion (paper eq. 16), with no knowledge of any simulation kernel. */
package org.traindyn.physics;
