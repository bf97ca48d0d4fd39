/**
 * Operations on top of the simulation: stations and platforms of a network, timetables with planned
 * arrival and departure and minimum dwells, seeded perturbations (entry delays, dwell extensions, a train
 * type's performance factor), replications in parallel threads, the recorder of what happened (events
 * with plan and actual, trajectories) and punctuality statistics with the propagation of delays.
 */
package org.traindyn.operations;
