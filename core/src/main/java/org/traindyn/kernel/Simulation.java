package org.traindyn.kernel;

import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Random;
import java.util.function.Supplier;

/**
 * One simulation run: the model clock in seconds, the event list, and one seeded random source.
 * Events with the same time fire in the order they were scheduled, so a run with a given seed is
 * always the same. Only the main loop ({@link #run()}, {@link #runUntil(double)}) advances the clock.
 *
 * <p>While the main loop runs, the simulation is {@linkplain #current() current} on the calling
 * thread; per-simulation singletons look it up there, so two simulations run in two threads never
 * see each other's objects. A simulation is not thread-safe: use it from one thread at a time.
 */
public final class Simulation {

    private static final ThreadLocal<Simulation> CURRENT = new ThreadLocal<>();

    private final long seed;
    private final Random random;
    private final EventList events = new EventList();
    private final Map<Class<?>, Object> attachments = new HashMap<>();
    private double timeS;
    private boolean running;
    private boolean stopRequested;
    private long firedEvents;

    /**
     * Creates a simulation at time 0 s.
     *
     * @param seed the seed of {@link #random()}
     */
    public Simulation(long seed) {
        this.seed = seed;
        this.random = new Random(mixed(seed));
    }

    /**
     * The simulation current on the calling thread: the one whose main loop is running here, or the
     * one made current with {@link #makeCurrent()}.
     *
     * @return the current simulation
     * @throws IllegalStateException if there is none
     */
    public static Simulation current() {
        Simulation s = CURRENT.get();
        if (s == null) {
            throw new IllegalStateException("no simulation is current on thread '" + Thread.currentThread().getName()
                    + "': call it from inside run()/runUntil() or after Simulation.makeCurrent()");
        }
        return s;
    }

    /**
     * The simulation current on the calling thread, if any.
     *
     * @return the current simulation, or empty
     */
    public static Optional<Simulation> currentIfAny() {
        return Optional.ofNullable(CURRENT.get());
    }

    /**
     * As {@link #currentIfAny}, without an {@code Optional}: for what runs every period.
     *
     * @return the simulation current on the calling thread, or null
     */
    public static Simulation currentOrNull() {
        return CURRENT.get();
    }

    /**
     * Makes this simulation current on the calling thread until the returned scope is closed, e.g.
     * to build a model before running it: {@code try (Simulation.Scope s = sim.makeCurrent()) { … }}.
     *
     * @return the scope; closing it restores the previously current simulation
     */
    public Scope makeCurrent() {
        Simulation previous = CURRENT.get();
        CURRENT.set(this);
        return new Scope(previous);
    }

    /**
     * Runs code with this simulation current on the calling thread, e.g. to set up a model.
     *
     * @param code what to run
     */
    public void runAsCurrent(Runnable code) {
        Scope s = makeCurrent();
        try {
            code.run();
        } finally {
            s.close();
        }
    }

    /**
     * Computes a value with this simulation current on the calling thread.
     *
     * @param code what to compute
     * @param <T> the type of the value
     * @return the value
     */
    public <T> T callAsCurrent(Supplier<T> code) {
        Scope s = makeCurrent();
        try {
            return code.get();
        } finally {
            s.close();
        }
    }

    /** Restores the previously current simulation when closed. */
    public static final class Scope implements AutoCloseable {

        private final Simulation previous;
        private boolean closed;

        private Scope(Simulation previous) {
            this.previous = previous;
        }

        /** Restores the simulation that was current before; closing twice does nothing. */
        @Override
        public void close() {
            if (!closed) {
                closed = true;
                restore(previous);
            }
        }
    }

    private static void restore(Simulation previous) {
        if (previous == null) {
            CURRENT.remove(); // no leak of the simulation through pooled threads
        } else {
            CURRENT.set(previous);
        }
    }

    /**
     * The model clock.
     *
     * @return the current model time in seconds
     */
    public double time() {
        return timeS;
    }

    /**
     * The seed scrambled (SplitMix64's finaliser, Steele, Lea and Flood 2014) before it seeds
     * java.util.Random, whose first draws from neighbouring seeds are nearly equal (seeds 1 to 5
     * give 0.7309, 0.7311, 0.7311, 0.7306, 0.7305): replications seeded 1, 2, 3, … must differ at once.
     */
    static long mixed(long seed) {
        long z = seed + 0x9E3779B97F4A7C15L;
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    /**
     * The seed given at construction.
     *
     * @return the seed
     */
    public long seed() {
        return seed;
    }

    /**
     * The random source of this simulation; draw all model randomness from it for reproducible runs.
     *
     * @return the random source seeded with {@link #seed()} (scrambled, so that neighbouring seeds differ from the first draw)
     */
    public Random random() {
        return random;
    }

    /**
     * Schedules a one-shot action after a delay.
     *
     * @param delayS the delay in seconds, finite and not negative
     * @param action what to do
     * @return the scheduled event, which can be cancelled
     */
    public TimeoutEvent schedule(double delayS, Runnable action) {
        TimeoutEvent e = new TimeoutEvent(this, action);
        e.schedule(delayS);
        return e;
    }

    /**
     * Schedules a one-shot action at an absolute time.
     *
     * @param timeS the time in seconds, not before the current time
     * @param action what to do
     * @return the scheduled event, which can be cancelled
     */
    public TimeoutEvent scheduleAt(double timeS, Runnable action) {
        TimeoutEvent e = new TimeoutEvent(this, action);
        e.scheduleAt(timeS);
        return e;
    }

    /**
     * Schedules an action that repeats: first after {@code firstDelayS}, then every {@code periodS}.
     *
     * @param firstDelayS the delay of the first occurrence from now, in seconds
     * @param periodS the time between occurrences in seconds, &gt; 0
     * @param action what to do at each occurrence
     * @return the scheduled event; {@link CyclicEvent#cancel()} ends the cycle
     */
    public CyclicEvent scheduleCyclic(double firstDelayS, double periodS, Runnable action) {
        CyclicEvent e = new CyclicEvent(this, periodS, action);
        e.schedule(firstDelayS);
        return e;
    }

    /**
     * How many events are pending.
     *
     * @return the number of scheduled events
     */
    public int pendingEvents() {
        return events.size();
    }

    /**
     * How many events have fired since the simulation was created.
     *
     * @return the count of fired events
     */
    public long firedEvents() {
        return firedEvents;
    }

    /**
     * The time of the next pending event.
     *
     * @return the time in seconds, or +∞ if nothing is pending
     */
    public double nextEventTime() {
        Event e = events.peek();
        return e == null ? Double.POSITIVE_INFINITY : e.timeS;
    }

    /** Runs events until none is left or {@link #stop()} is called; the clock stays at the last event. */
    public void run() {
        loop(Double.POSITIVE_INFINITY);
    }

    /**
     * Runs the events scheduled up to and including {@code timeS}, then sets the clock to exactly
     * {@code timeS}, unless {@link #stop()} was called first (the clock then stays at the stopping event).
     *
     * @param timeS the end time in seconds, finite and not before the current time
     */
    public void runUntil(double timeS) {
        if (!Double.isFinite(timeS) || timeS < this.timeS) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "runUntil: the end time must be a finite number of seconds >= the clock (%s s), was %s",
                    this.timeS, timeS));
        }
        if (!loop(timeS)) {
            this.timeS = timeS;
        }
    }

    /** Asks the main loop to return once the current event's actions are done. */
    public void stop() {
        stopRequested = true;
    }

    /**
     * Whether the main loop is running.
     *
     * @return true inside {@link #run()} or {@link #runUntil(double)}
     */
    public boolean isRunning() {
        return running;
    }

    /** Returns true if the loop ended because of stop(). */
    private boolean loop(double limitS) {
        if (running) {
            throw new IllegalStateException("the simulation is already running; run()/runUntil() cannot be nested");
        }
        running = true;
        stopRequested = false;
        Simulation previous = CURRENT.get();
        CURRENT.set(this);
        try {
            while (!stopRequested) {
                Event e = events.peek();
                if (e == null || e.timeS > limitS) {
                    break;
                }
                events.poll();
                timeS = e.timeS;
                firedEvents++;
                e.actions();
            }
            return stopRequested;
        } finally {
            running = false;
            restore(previous);
        }
    }

    /**
     * The object of type {@code key} attached to this simulation, created by {@code create} on first
     * use. Lets other packages keep per-simulation objects (such as a dynamics instance) here
     * without the kernel knowing them.
     *
     * @param key the type of the object, used as its key
     * @param create makes the object the first time
     * @param <T> its type
     * @return the attached object
     */
    public <T> T attachment(Class<T> key, Supplier<? extends T> create) {
        Objects.requireNonNull(key, "key");
        Object o = attachments.get(key);
        if (o == null) {
            // Not computeIfAbsent: the supplier may itself attach other objects.
            T created = Objects.requireNonNull(create.get(), "attachment supplier for " + key.getName());
            Object raced = attachments.putIfAbsent(key, created);
            o = raced == null ? created : raced;
        }
        return key.cast(o);
    }

    /**
     * The object of type {@code key} attached to this simulation, if any.
     *
     * @param key the type of the object
     * @param <T> its type
     * @return the object, or empty
     */
    public <T> Optional<T> findAttachment(Class<T> key) {
        return Optional.ofNullable(attachmentOrNull(key));
    }

    /**
     * As {@link #findAttachment}, without an {@code Optional}: for what runs every period.
     *
     * @param key the type of the object
     * @param <T> its type
     * @return the object, or null
     */
    public <T> T attachmentOrNull(Class<T> key) {
        return key.cast(attachments.get(key));
    }

    void enqueue(Event e, double atS) {
        if (e.simulation() != this) {
            throw new IllegalArgumentException(e + " belongs to another simulation");
        }
        if (!Double.isFinite(atS) || atS < timeS) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "cannot schedule %s at t=%s s: the time must be finite and not before the clock (%s s)",
                    e, atS, timeS));
        }
        if (e.isScheduled()) {
            throw new IllegalStateException(String.format(Locale.ROOT,
                    "cannot schedule %s again: it is already pending; cancel it first or use reschedule()", e));
        }
        events.add(e, atS);
    }

    /** Schedules an event at a time whether it is pending or not (a pending one is moved). */
    void requeue(Event e, double atS) {
        if (!e.isScheduled()) {
            enqueue(e, atS);
            return;
        }
        if (e.simulation() != this) {
            throw new IllegalArgumentException(e + " belongs to another simulation");
        }
        if (!Double.isFinite(atS) || atS < timeS) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "cannot schedule %s at t=%s s: the time must be finite and not before the clock (%s s)",
                    e, atS, timeS));
        }
        events.update(e, atS);
    }

    void dequeue(Event e) {
        events.remove(e);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "Simulation[t=%s s, %d pending, seed %d]", timeS, events.size(), seed);
    }
}
