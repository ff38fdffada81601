package io.envrep.core.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.ForkJoinTask;

/**
 * Splits {@code [0, n)} into bands of at most {@code band} indices and runs one task per band, in a pool or in
 * order on the calling thread. Tasks must write disjoint output, which makes the result independent of scheduling.
 */
final class Bands {

    /** The work on one band {@code [from, to)}. */
    @FunctionalInterface
    interface Work {
        void run(int from, int to);
    }

    private Bands() {
    }

    static void run(ForkJoinPool pool, int n, int band, Work work) {
        if (pool == null || n <= band) {
            work.run(0, n);
            return;
        }
        List<ForkJoinTask<?>> tasks = new ArrayList<>();
        for (int from = 0; from < n; from += band) {
            int f = from;
            int t = Math.min(n, from + band);
            tasks.add(ForkJoinTask.adapt(() -> work.run(f, t)));
        }
        pool.invoke(ForkJoinTask.adapt(() -> ForkJoinTask.invokeAll(tasks)));
    }
}
