/** The library's {@code traindyn} command line: running-time calculation (the example is in the examples module). */
package org.traindyn.cli;
