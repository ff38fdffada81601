package io.envrep.cli;

import io.envrep.core.distance.Parallelism;
import java.util.concurrent.ForkJoinPool;
import java.util.function.Function;

/** Runs a computation sequentially or on a pool of a given size, shutting the pool down afterwards. */
final class Threads {

    private Threads() {
    }

    static <T> T run(int threads, Function<Parallelism, T> work) {
        if (threads < 1 || threads > 256) {
            throw new CliException(CliException.USAGE, "--threads: must be in 1..256, got " + threads);
        }
        if (threads == 1) {
            return work.apply(Parallelism.sequential());
        }
        ForkJoinPool pool = new ForkJoinPool(threads);
        try {
            return work.apply(Parallelism.of(pool));
        } finally {
            pool.shutdown();
        }
    }
}
