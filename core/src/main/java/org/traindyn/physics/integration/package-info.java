/** Numerical integrators of the equation of motion, and events located exactly by root finding. */
package org.traindyn.physics.integration;
