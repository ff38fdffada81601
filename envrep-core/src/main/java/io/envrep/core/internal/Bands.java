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

    /**
     * How many workers of a pool a kernel takes: one per {@code cellsPerWorker} cells or part of them, at most the
     * pool's parallelism; 1 without a pool.
     *
     * @param pool           the pool, or null
     * @param cells          the grid's cells
     * @param cellsPerWorker the cells that pay for a worker
     * @return at least 1
     */
    static int workers(ForkJoinPool pool, long cells, long cellsPerWorker) {
        if (pool == null) {
            return 1;
        }
        return (int) Math.max(1, Math.min(pool.getParallelism(), (cells + cellsPerWorker - 1) / cellsPerWorker));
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
