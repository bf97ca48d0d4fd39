/** The {@code traindyn} command line: the example topology and running-time calculation. */
package org.traindyn.cli;
