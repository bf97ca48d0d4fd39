/** Replications and running-time batches as Apache Spark jobs: {@code ./traindyn-spark}, what goes to the executors and what comes back. */
package org.traindyn.spark;
