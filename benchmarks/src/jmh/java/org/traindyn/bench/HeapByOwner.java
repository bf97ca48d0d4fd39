package org.traindyn.bench;

import java.lang.reflect.Array;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.ArrayDeque;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.Locale;
import java.util.Map;

/**
 * Where a model's heap goes, per train: walks every object reachable from a {@link ScalingBenchmark.Model} after its
 * first second and sums their shallow sizes by class, an array (and a {@code java.util} object) by the field that
 * holds it, so that a copy kept by every train shows with its owner ({@code double[] @Course.breakpoints}). A class
 * histogram ({@code jcmd PID GC.class_histogram}) shows only that there are many {@code double[]}.
 *
 * <p>Sizes assume compressed references and a 12-byte header (a 64-bit JVM below 32 GB of heap), objects aligned to
 * 8 bytes. Run from the project directory after {@code mvn -Pjmh test-compile}, with the test class path and
 * {@code --add-opens java.base/java.util=ALL-UNNAMED --add-opens java.base/java.lang=ALL-UNNAMED}:
 * {@code java ... org.traindyn.bench.HeapByOwner TRAINS LAYOUT SUPERVISION [ROWS]}, e.g. {@code 10000 network
 * event-driven 30}.
 */
public final class HeapByOwner {

    private HeapByOwner() {
    }

    /**
     * @param args trains, layout ({@code line} or {@code network}), supervision ({@code cyclic}, {@code events} or
     *             {@code event-driven}), and the number of rows to print (30 if left out)
     * @throws Exception if the model cannot be built or a field cannot be read
     */
    public static void main(String[] args) throws Exception {
        ScalingBenchmark.Model m = new ScalingBenchmark.Model();
        m.trains = Integer.parseInt(args[0]);
        m.layout = args[1];
        m.supervision = args[2];
        int rows = args.length > 3 ? Integer.parseInt(args[3]) : 30;
        m.setUp();
        Map<String, long[]> byOwner = new HashMap<>();
        long total = walk(m, byOwner);
        double n = m.trains;
        System.out.printf(Locale.ROOT, "%d bytes reachable, %.0f a train%n", total, total / n);
        byOwner.entrySet().stream()
                .sorted((a, b) -> Long.compare(b.getValue()[0], a.getValue()[0]))
                .limit(rows)
                .forEach(e -> System.out.printf(Locale.ROOT, "%8.1f B %6.2f objects a train  %s%n",
                        e.getValue()[0] / n, e.getValue()[1] / n, e.getKey()));
    }

    /** Breadth first from the root; each object counted once, under the first field that reached it. */
    private static long walk(Object root, Map<String, long[]> byOwner) throws IllegalAccessException {
        IdentityHashMap<Object, Boolean> seen = new IdentityHashMap<>();
        ArrayDeque<Object[]> queue = new ArrayDeque<>();
        queue.add(new Object[] {root, "root"});
        long total = 0;
        while (!queue.isEmpty()) {
            Object[] next = queue.poll();
            Object o = next[0];
            String via = (String) next[1];
            if (o == null || o instanceof Class || o instanceof Thread || o instanceof ClassLoader
                    || seen.put(o, Boolean.TRUE) != null) {
                continue;
            }
            Class<?> c = o.getClass();
            long size = shallowBytes(o);
            total += size;
            // Arrays and collections are named by the field that holds them: that is whose copy it is.
            boolean util = c.getName().startsWith("java.util.");
            String key = c.isArray() || util ? c.getSimpleName() + " @" + via : c.getName();
            long[] sum = byOwner.computeIfAbsent(key, k -> new long[2]);
            sum[0] += size;
            sum[1]++;
            if (c.isArray()) {
                if (!c.getComponentType().isPrimitive()) {
                    for (int i = 0; i < Array.getLength(o); i++) {
                        queue.add(new Object[] {Array.get(o, i), via + "[]"});
                    }
                }
                continue;
            }
            for (Class<?> k = c; k != null; k = k.getSuperclass()) {
                for (Field f : k.getDeclaredFields()) {
                    if (Modifier.isStatic(f.getModifiers()) || f.getType().isPrimitive()) {
                        continue;
                    }
                    try {
                        f.setAccessible(true);
                    } catch (RuntimeException notOpen) {
                        continue;
                    }
                    queue.add(new Object[] {f.get(o), util ? via + ">" + f.getName()
                            : k.getSimpleName() + "." + f.getName()});
                }
            }
        }
        return total;
    }

    private static long shallowBytes(Object o) {
        Class<?> c = o.getClass();
        if (c.isArray()) {
            return aligned(16 + (long) Array.getLength(o) * bytes(c.getComponentType()));
        }
        long size = 12;
        for (Class<?> k = c; k != null; k = k.getSuperclass()) {
            for (Field f : k.getDeclaredFields()) {
                if (!Modifier.isStatic(f.getModifiers())) {
                    size += bytes(f.getType());
                }
            }
        }
        return aligned(size);
    }

    private static int bytes(Class<?> type) {
        if (!type.isPrimitive()) {
            return 4;
        }
        if (type == long.class || type == double.class) {
            return 8;
        }
        if (type == int.class || type == float.class) {
            return 4;
        }
        return type == short.class || type == char.class ? 2 : 1;
    }

    private static long aligned(long bytes) {
        return (bytes + 7) / 8 * 8;
    }
}
