package io.envrep.bench;

import io.envrep.core.distance.DistanceField;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.grid.OccupancyGrid;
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
import org.openjdk.jmh.annotations.Warmup;

/**
 * Distance-field benchmarks on generated office maps ({@link OfficeMaps}, seed 42, 0.05 m cells).
 *
 * <p>Run: {@code java -jar envrep-bench/target/benchmarks.jar DistanceBenchmark}, or one size with
 * {@code -p size=4096}.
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

    private OccupancyGrid grid;

    /** Generates the map once per trial. */
    @Setup(Level.Trial)
    public void setUp() {
        grid = OfficeMaps.generate(size, 0.05, 42L);
    }

    /**
     * The exact Euclidean distance transform (integer squared cells).
     *
     * @return the field, so that JMH keeps the work
     */
    @Benchmark
    public DistanceField edt() {
        return DistanceTransform.compute(grid);
    }
}
