/** Immutable quantities with their unit in the type (speed), for the public API's boundaries. */
package org.traindyn.units;
