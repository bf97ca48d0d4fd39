/**
 * The scenario of SUMO's rail model that issue 11 measures against (one 100 km single track, 400 ICE1 one every
 * 30 s), through the library's public API; {@code bench/vs-sumo.sh} runs it beside SUMO.
 */
package org.traindyn.examples.sumo;
