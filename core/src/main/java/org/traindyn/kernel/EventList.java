package org.traindyn.kernel;

import java.util.Arrays;

/**
 * Binary heap of pending events ordered by time, ties by insertion order. Each event keeps its heap
 * slot so that cancelling is O(log n) instead of a linear search. The heap keeps each slot's time and
 * insertion number in arrays of its own beside the events: a sift compares along them without reading
 * the events (with ten thousand trains and their events the events are no longer in the caches, and
 * each level of a sift waited for one or two of them).
 */
final class EventList {

    private Event[] heap = new Event[16];
    private double[] times = new double[16];
    private long[] orders = new long[16];
    private int size;
    private long insertions;

    int size() {
        return size;
    }

    Event peek() {
        return size == 0 ? null : heap[0];
    }

    void add(Event e, double timeS) {
        e.timeS = timeS;
        if (size == heap.length) {
            heap = Arrays.copyOf(heap, size * 2);
            times = Arrays.copyOf(times, size * 2);
            orders = Arrays.copyOf(orders, size * 2);
        }
        int i = size++;
        heap[i] = e;
        times[i] = timeS;
        orders[i] = insertions++;
        e.heapIndex = i;
        siftUp(i);
    }

    /**
     * Moves a pending event to a new time, as removing and adding it again would (it also goes behind the
     * events already at that time), without taking it out of the heap.
     */
    void update(Event e, double timeS) {
        e.timeS = timeS;
        int i = e.heapIndex;
        times[i] = timeS;
        orders[i] = insertions++;
        siftDown(i);
        if (heap[i] == e) {
            siftUp(i);
        }
    }

    Event poll() {
        if (size == 0) {
            return null;
        }
        Event first = heap[0];
        removeAt(0);
        return first;
    }

    void remove(Event e) {
        removeAt(e.heapIndex);
    }

    private void removeAt(int i) {
        Event removed = heap[i];
        size--;
        Event last = heap[size];
        heap[size] = null;
        removed.heapIndex = -1;
        if (i < size) {
            put(i, last, times[size], orders[size]);
            siftDown(i);
            if (heap[i] == last) {
                siftUp(i);
            }
        }
    }

    /** Whether slot i comes before slot j. */
    private boolean before(int i, int j) {
        return precedes(times[i], orders[i], times[j], orders[j]);
    }

    /** Whether an entry (time a, insertion number a) comes before another: earlier, or as early and added before. */
    private static boolean precedes(double timeA, long orderA, double timeB, long orderB) {
        return timeA < timeB || (timeA == timeB && orderA < orderB);
    }

    private void put(int i, Event e, double timeS, long order) {
        heap[i] = e;
        times[i] = timeS;
        orders[i] = order;
        e.heapIndex = i;
    }

    private void siftUp(int i) {
        Event e = heap[i];
        double t = times[i];
        long o = orders[i];
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            if (!precedes(t, o, times[parent], orders[parent])) {
                break;
            }
            put(i, heap[parent], times[parent], orders[parent]);
            i = parent;
        }
        put(i, e, t, o);
    }

    private void siftDown(int i) {
        Event e = heap[i];
        double t = times[i];
        long o = orders[i];
        int half = size >>> 1;
        while (i < half) {
            int child = 2 * i + 1;
            int right = child + 1;
            if (right < size && before(right, child)) {
                child = right;
            }
            if (!precedes(times[child], orders[child], t, o)) {
                break;
            }
            put(i, heap[child], times[child], orders[child]);
            i = child;
        }
        put(i, e, t, o);
    }
}
