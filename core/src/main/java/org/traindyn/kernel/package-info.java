/** A discrete-event kernel: model clock in seconds, a reproducible event list, one-shot and cyclic events. */
package org.traindyn.kernel;
