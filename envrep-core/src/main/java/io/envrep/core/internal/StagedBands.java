package io.envrep.core.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.ForkJoinTask;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Supplier;

/**
 * Stages of bands run one after the other, each band of a stage once, with one task per pool worker that claims
 * bands: a stage starts when every band of the one before it is done, so a band may read what any band of an
 * earlier stage wrote. Bands of a stage must write disjoint output, which makes the result independent of which
 * task ran which band. Without a pool everything runs in order on the calling thread.
 *
 * <p>DESIGN NOTE: this replaced a fork-join per stage ({@link Bands#run}) in the EDT: on the 2-core VM a parked
 * thread often took 0.1-2 ms to start again (the second of two unparked threads: median 80-90 us, 90th percentile
 * 1.3-1.6 ms), and that happened once per stage. Here the tasks wait between stages yielding the processor, so
 * the workers are woken once per call. A task that starts late finds fewer bands left and one task alone runs them
 * all, so no stage waits for a task that has not started (nor deadlocks when the caller's join is the only thread
 * that runs the tasks). With a pool of 2: 3.72-3.75 against 4.23-4.33 ms for the EDT at 1024^2, no change at
 * 4096^2 (41-43 ms; office maps, the jars in one JVM, calls interleaved, medians of 300 and 30).
 */
final class StagedBands {

    /** The work on one band of a stage. */
    @FunctionalInterface
    interface Band {
        void run(int band);
    }

    /**
     * A stage: its number of bands and, per task, the worker that runs them (made once per task that claims a band
     * of the stage, so it may hold that task's scratch).
     *
     * @param bands  the number of bands, {@code >= 0}
     * @param worker makes a task's worker
     */
    record Stage(int bands, Supplier<Band> worker) {
    }

    private final Stage[] stages;
    private final int gated;
    private final AtomicInteger[] claimed;
    private final AtomicInteger[] done;
    /** Set once the caller's {@code meanwhile} has run. */
    private volatile boolean released;
    /** Set when a task or the caller failed: the others stop. */
    private volatile boolean failed;

    private StagedBands(Stage[] stages, int gated) {
        this.stages = stages;
        this.gated = gated;
        claimed = new AtomicInteger[stages.length];
        done = new AtomicInteger[stages.length];
        for (int s = 0; s < stages.length; s++) {
            claimed[s] = new AtomicInteger();
            done[s] = new AtomicInteger();
        }
    }

    /**
     * Runs the stages on a pool's workers, and {@code meanwhile} on the calling thread while they run; stage
     * {@code gated} and the ones after it start only once {@code meanwhile} has returned.
     *
     * @param pool      the pool, or null to run {@code meanwhile} and then the stages on the calling thread
     * @param workers   the most tasks to run them ({@code >= 1}; one per pool worker that may take part)
     * @param meanwhile run on the calling thread
     * @param gated     the first stage that waits for {@code meanwhile}
     * @param stages    the stages, in order
     */
    static void run(ForkJoinPool pool, int workers, Runnable meanwhile, int gated, Stage... stages) {
        StagedBands run = new StagedBands(stages, gated);
        if (pool == null) {
            meanwhile.run();
            run.released = true;
            run.work();
            return;
        }
        List<ForkJoinTask<?>> tasks = new ArrayList<>();
        for (int i = 0; i < workers; i++) {
            tasks.add(ForkJoinTask.adapt(run::work));
        }
        ForkJoinTask<?> all = pool.submit(() -> ForkJoinTask.invokeAll(tasks));
        try {
            meanwhile.run();
        } catch (RuntimeException | Error e) {
            run.failed = true;
            throw e;
        } finally {
            run.released = true;
            all.join();
        }
    }

    private void work() {
        try {
            for (int s = 0; s < stages.length; s++) {
                // (the caller sets failed before released, so a task that sees the release sees a failure too)
                while (!failed && !ready(s)) {
                    Thread.yield();
                }
                if (failed) {
                    return;
                }
                Band worker = null;
                for (int b; !failed && (b = claimed[s].getAndIncrement()) < stages[s].bands();) {
                    if (worker == null) {
                        worker = stages[s].worker().get();
                    }
                    worker.run(b);
                    done[s].incrementAndGet();
                }
            }
        } catch (RuntimeException | Error e) {
            failed = true;
            throw e;
        }
    }

    /** Whether stage s may start: the stage before it is done, and the caller released it if it is gated. */
    private boolean ready(int s) {
        return (s == 0 || done[s - 1].get() == stages[s - 1].bands()) && (s < gated || released);
    }
}
