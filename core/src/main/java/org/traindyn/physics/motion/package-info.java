/** Motion in closed form on a piece of track where dv/dt = α + βv + γv²: speed, time and distance, braking curves and the events on them. */
package org.traindyn.physics.motion;
