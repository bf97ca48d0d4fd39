/** The TrainDyn API of the paper: train characteristics, dynamic trains and the dynamics that moves them. */
package org.traindyn;
