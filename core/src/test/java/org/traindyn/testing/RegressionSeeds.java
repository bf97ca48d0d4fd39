package org.traindyn.testing;

import static org.junit.jupiter.api.Assertions.assertFalse;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.stream.Collectors;
import org.junit.jupiter.api.TestInfo;

/**
 * The seeds of the random suites' kept regression cases, read from {@code regression-seeds.tsv} beside this class:
 * each row a seed, the suite whose generator draws its case, the outcome it must have, the test that covers it and
 * what it found. A covering test asks for its own rows ({@link #coveredBy}); {@code RegressionSeedsTest} checks that
 * every row names a test that exists.
 */
public final class RegressionSeeds {

    /** The outcome of a case that may end either way, as long as no invariant breaks. */
    public static final String ANY_OUTCOME = "any";

    private static final String FILE = "regression-seeds.tsv";
    private static final String HEADER = "seed\tsuite\texpects\ttest\tfound";
    private static final String ROOT_PACKAGE = "org.traindyn.";
    private static final List<Seed> ALL = read();

    private RegressionSeeds() {
    }

    /** One kept regression case. */
    public static final class Seed {
        /** The suite's seed. */
        public final long seed;
        /** The suite whose generator draws the case, e.g. {@code runtime.RandomRunsTest}. */
        public final String suite;
        /** The outcome the case must have ("ok", "refused STALL", ...) or {@link #ANY_OUTCOME}. */
        public final String expects;
        /** The covering test, {@code package.Class#method} under {@code org.traindyn}. */
        public final String test;
        /** What the seed found, in short. */
        public final String found;

        Seed(long seed, String suite, String expects, String test, String found) {
            this.seed = seed;
            this.suite = suite;
            this.expects = expects;
            this.test = test;
            this.found = found;
        }

        /** @return true if the case must have one outcome, false if any outcome will do */
        public boolean expectsAnOutcome() {
            return !expects.equals(ANY_OUTCOME);
        }

        @Override
        public String toString() {
            return "seed " + seed + " of " + suite + " (" + found + ")";
        }
    }

    /** @return every kept case, in the file's order */
    public static List<Seed> all() {
        return ALL;
    }

    /**
     * The kept cases of one test; the test fails if the file gives it none, so that a renamed test cannot silently
     * run nothing.
     *
     * @param test the running test (JUnit's {@link TestInfo})
     * @return its cases, in the file's order
     */
    public static List<Seed> coveredBy(TestInfo test) {
        String name = testName(test.getTestClass().orElseThrow(), test.getTestMethod().orElseThrow().getName());
        List<Seed> mine = ALL.stream().filter(s -> s.test.equals(name)).collect(Collectors.toList());
        assertFalse(mine.isEmpty(), FILE + " gives no seed to " + name);
        return mine;
    }

    /**
     * @param testClass a test class of the library
     * @param method one of its test methods
     * @return how the file names it, {@code package.Class#method} under {@code org.traindyn}
     */
    public static String testName(Class<?> testClass, String method) {
        return testClass.getName().substring(ROOT_PACKAGE.length()) + "#" + method;
    }

    /**
     * @param test how the file names a test
     * @return the test class's full name
     */
    public static String className(String test) {
        return ROOT_PACKAGE + test.substring(0, test.indexOf('#'));
    }

    /**
     * @param test how the file names a test
     * @return the test method's name
     */
    public static String methodName(String test) {
        return test.substring(test.indexOf('#') + 1);
    }

    private static List<Seed> read() {
        List<Seed> seeds = new ArrayList<>();
        try (InputStream in = RegressionSeeds.class.getResourceAsStream(FILE)) {
            if (in == null) {
                throw new IllegalStateException(FILE + " is not on the test class path");
            }
            BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
            boolean header = false;
            int lineNo = 0;
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                lineNo++;
                if (line.isEmpty() || line.startsWith("#")) {
                    continue;
                }
                if (!header) {
                    if (!line.equals(HEADER)) {
                        throw new IllegalStateException(FILE + ":" + lineNo + ": the header must be '" + HEADER + "'");
                    }
                    header = true;
                    continue;
                }
                String[] f = line.split("\t", -1);
                if (f.length != 5 || f[1].isEmpty() || f[2].isEmpty() || !f[3].contains("#") || f[4].isEmpty()) {
                    throw new IllegalStateException(FILE + ":" + lineNo + ": five tab-separated fields are needed"
                            + " (seed, suite, expects, test as Class#method, found), was '" + line + "'");
                }
                seeds.add(new Seed(Long.parseLong(f[0]), f[1], f[2], f[3], f[4]));
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return Collections.unmodifiableList(seeds);
    }
}
