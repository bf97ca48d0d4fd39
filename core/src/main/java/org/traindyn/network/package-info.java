/** The railway network: polylines, tracks, switches, positions and routes on track, and track occupancy. */
package org.traindyn.network;
