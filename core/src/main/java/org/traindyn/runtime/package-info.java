/** Running-time calculation: the fastest run of one train over a route with speed limits, gradients, curves and stops. */
package org.traindyn.runtime;
