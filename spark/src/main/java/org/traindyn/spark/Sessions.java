package org.traindyn.spark;

import org.apache.spark.SparkConf;
import org.apache.spark.sql.SparkSession;

/**
 * Starts the Spark session of a command: on the master given with {@code --master}, else on the one that
 * {@code spark-submit} configured, else on all the cores of this machine ({@code local[*]}).
 */
final class Sessions {

    /** The master when neither {@code --master} nor {@code spark-submit} names one. */
    static final String DEFAULT_MASTER = "local[*]";

    private Sessions() {
    }

    /**
     * The master a command runs on.
     *
     * @param option the {@code --master} option, or null
     * @return the master URL
     * @throws BadUsageException if {@code --master} differs from the master that spark-submit was given
     */
    static String master(String option) {
        // spark-submit hands its --master to the application as the spark.master property.
        SparkConf conf = new SparkConf();
        String submitted = conf.contains("spark.master") ? conf.get("spark.master") : null;
        if (option != null && submitted != null && !option.equals(submitted)) {
            throw new BadUsageException("--master " + option + " differs from the master spark-submit was given ("
                    + submitted + "); give it once");
        }
        return option != null ? option : submitted != null ? submitted : DEFAULT_MASTER;
    }

    /**
     * Starts a session, or takes the one running in this JVM.
     *
     * @param appName the application's name in Spark's UI and logs
     * @param master the master URL
     * @return the session
     */
    static SparkSession start(String appName, String master) {
        SparkSession.Builder b = SparkSession.builder().appName(appName).master(master);
        if (!new SparkConf().contains("spark.driver.maxResultSize")) {
            // Every record comes back to the driver, for the files that hold them all (as on one machine): Spark's
            // default cap of 1 GiB would stop a run of some thousand case-study days that the driver's memory holds.
            b = b.config("spark.driver.maxResultSize", "0");
        }
        if (master.startsWith("local")) {
            // A local run needs no network: the driver's endpoints stay on the loopback interface.
            b = b.config("spark.driver.host", "127.0.0.1").config("spark.driver.bindAddress", "127.0.0.1");
        }
        return b.getOrCreate();
    }
}
