/** Process blocks that trains flow through, as in AnyLogic: source, move to a target, delay, dispose. */
package org.traindyn.blocks;
