/** Reading and writing train and route data: our JSON formats, railtoolkit YAML and OSRD rolling stock. */
package org.traindyn.io;
