package org.traindyn.testing;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.lang.reflect.Method;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The seeds file names, for every kept case, a suite that exists and a test that exists and runs it. */
class RegressionSeedsTest {

    @Test
    void everyKeptSeedIsCoveredByATestThatExists() throws ClassNotFoundException {
        Set<String> seen = new HashSet<>();
        for (RegressionSeeds.Seed s : RegressionSeeds.all()) {
            assertTrue(seen.add(s.suite + " " + s.seed), s + " is kept twice");
            Class.forName(RegressionSeeds.className(s.suite + "#"));
            Class<?> test = Class.forName(RegressionSeeds.className(s.test));
            Method m = null;
            for (Method candidate : test.getDeclaredMethods()) {
                if (candidate.getName().equals(RegressionSeeds.methodName(s.test))) {
                    m = candidate;
                }
            }
            if (m == null) {
                fail(s + ": no test " + s.test);
            }
            assertTrue(m.isAnnotationPresent(Test.class), s + ": " + s.test + " is not a @Test");
            assertTrue(s.expects.equals(RegressionSeeds.ANY_OUTCOME) || s.expects.equals("ok")
                    || s.expects.startsWith("refused "), s + ": expects '" + s.expects + "'");
        }
        assertTrue(!RegressionSeeds.all().isEmpty());
    }
}
