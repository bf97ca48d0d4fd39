/** The driving strategy, written once for the running-time calculation and for the simulation: modes, events, braking curves, line limits. */
package org.traindyn.driving;
