/**
 * The passing-loop example ({@code ./traindyn example passing-loop}): a 20 km single line with an 800 m
 * passing loop in its middle, trains of two types from both ends, signals at the loop and the stations,
 * and no blocking logic in the model: the library's interlocking lets the trains cross at the loop.
 */
package org.traindyn.examples.passingloop;
