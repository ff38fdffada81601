package io.envrep.bench;

import io.envrep.core.distance.DistanceField;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.Parallelism;
import io.envrep.core.grid.OccupancyGrid;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Distance-field benchmarks on generated office maps ({@link OfficeMaps}, seed 42, 0.05 m cells).
 *
 * <p>Run: {@code java -jar envrep-bench/target/benchmarks.jar DistanceBenchmark}, or one size with
 * {@code -p size=4096}; {@code -p threads=1} for the sequential kernel only.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgsAppend = {"-Xmx8g"})
public class DistanceBenchmark {

    /** Cells per side of the generated office map. */
    @Param({"1024", "4096"})
    public int size;

    /** Worker threads: 1 runs the kernel on the calling thread, more run it in bands on a pool of that size. */
    @Param({"1", "2"})
    public int threads;

    private OccupancyGrid grid;
    private ForkJoinPool pool;
    private DistanceTransform transform;

    /** Generates the map and the pool once per trial. */
    @Setup(Level.Trial)
    public void setUp() {
        grid = OfficeMaps.generate(size, 0.05, 42L);
        Parallelism where = Parallelism.sequential();
        if (threads > 1) {
            pool = new ForkJoinPool(threads);
            where = Parallelism.of(pool);
        }
        transform = DistanceTransform.of(DistanceTransform.Options.DEFAULT.withParallelism(where));
    }

    /** Stops the pool. */
    @TearDown(Level.Trial)
    public void tearDown() {
        if (pool != null) {
            pool.shutdown();
        }
    }

    /**
     * The exact Euclidean distance transform (integer squared cells).
     *
     * @return the field, so that JMH keeps the work
     */
    @Benchmark
    public DistanceField edt() {
        return transform.apply(grid);
    }
}
