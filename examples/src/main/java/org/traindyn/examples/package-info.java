/** The entry point of {@code ./traindyn}: the examples, and the library's command line for every other command. */
package org.traindyn.examples;
