/** The peers' scenarios (SUMO's rail tests, MATSim railsim's integration tests) on our network files, compared. */
package org.traindyn.examples.peers;
