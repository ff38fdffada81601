package io.envrep.core.distance;

import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.ForkJoinPool;

/**
 * Where a kernel runs: on the calling thread (the default), or in bands on a {@link ForkJoinPool}. Parallel
 * kernels are deterministic and give results identical to the sequential ones. A kernel may use fewer workers
 * than the pool has, or run on one, where the grid is too small for more to pay (the Manhattan kernel: one worker
 * per 2^20 cells or part of them, so a grid of up to 2^20 cells runs on one; the disc kernel: one per 2^19).
 */
public final class Parallelism {

    private static final Parallelism SEQUENTIAL = new Parallelism(null);

    private final ForkJoinPool pool;

    private Parallelism(ForkJoinPool pool) {
        this.pool = pool;
    }

    /**
     * Run on the calling thread.
     *
     * @return the sequential choice
     */
    public static Parallelism sequential() {
        return SEQUENTIAL;
    }

    /**
     * Run on the JVM's common pool.
     *
     * @return the common-pool choice
     */
    public static Parallelism commonPool() {
        return new Parallelism(ForkJoinPool.commonPool());
    }

    /**
     * Run on a given pool.
     *
     * @param pool the pool
     * @return the choice
     */
    public static Parallelism of(ForkJoinPool pool) {
        return new Parallelism(Objects.requireNonNull(pool, "pool"));
    }

    /**
     * The pool, if any.
     *
     * @return the pool, or empty for sequential
     */
    public Optional<ForkJoinPool> pool() {
        return Optional.ofNullable(pool);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Parallelism && ((Parallelism) o).pool == pool;
    }

    @Override
    public int hashCode() {
        return System.identityHashCode(pool);
    }

    @Override
    public String toString() {
        return pool == null ? "Parallelism[sequential]" : "Parallelism[" + pool.getParallelism() + " workers]";
    }
}
