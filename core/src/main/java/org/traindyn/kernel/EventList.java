package org.traindyn.kernel;

import java.util.Arrays;

/**
 * Binary heap of pending events ordered by time, ties by insertion order. Each event keeps its heap
 * slot so that cancelling is O(log n) instead of a linear search.
 */
final class EventList {

    private Event[] heap = new Event[16];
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
        e.order = insertions++;
        if (size == heap.length) {
            heap = Arrays.copyOf(heap, size * 2);
        }
        heap[size] = e;
        e.heapIndex = size;
        size++;
        siftUp(size - 1);
    }

    /**
     * Moves a pending event to a new time, as removing and adding it again would (it also goes behind the
     * events already at that time), without taking it out of the heap.
     */
    void update(Event e, double timeS) {
        e.timeS = timeS;
        e.order = insertions++;
        int i = e.heapIndex;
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
            heap[i] = last;
            last.heapIndex = i;
            siftDown(i);
            if (heap[i] == last) {
                siftUp(i);
            }
        }
    }

    private static boolean before(Event a, Event b) {
        return a.timeS < b.timeS || (a.timeS == b.timeS && a.order < b.order);
    }

    private void siftUp(int i) {
        Event e = heap[i];
        while (i > 0) {
            int parent = (i - 1) >>> 1;
            Event p = heap[parent];
            if (!before(e, p)) {
                break;
            }
            heap[i] = p;
            p.heapIndex = i;
            i = parent;
        }
        heap[i] = e;
        e.heapIndex = i;
    }

    private void siftDown(int i) {
        Event e = heap[i];
        int half = size >>> 1;
        while (i < half) {
            int child = 2 * i + 1;
            int right = child + 1;
            if (right < size && before(heap[right], heap[child])) {
                child = right;
            }
            Event c = heap[child];
            if (!before(c, e)) {
                break;
            }
            heap[i] = c;
            c.heapIndex = i;
            i = child;
        }
        heap[i] = e;
        e.heapIndex = i;
    }
}
