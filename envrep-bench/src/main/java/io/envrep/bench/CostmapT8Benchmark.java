package io.envrep.bench;

import io.envrep.core.costmap.CostGrid;
import io.envrep.core.costmap.InflationLayer;
import io.envrep.core.grid.GridGeometry;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * nav2's testLargeScaleInflation (T8): a 9000 x 9000 grid at resolution 1, a lethal square [2000, 6999]^2,
 * inflation radius 10.5, inscribed radius 5, cost scaling 1. 81 M cells.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 4)
@Fork(value = 1, jvmArgsAppend = {"-Xmx12g"})
public class CostmapT8Benchmark {

    private CostGrid master;
    private InflationLayer.Options options;

    /** Builds the master grid once. */
    @Setup(Level.Trial)
    public void setUp() {
        int n = 9000;
        byte[] c = new byte[n * n];
        for (int r = 2000; r <= 6999; r++) {
            java.util.Arrays.fill(c, r * n + 2000, r * n + 7000, (byte) CostGrid.LETHAL);
        }
        master = CostGrid.of(GridGeometry.of(n, n, 1.0), c);
        options = new InflationLayer.Options(10.5, 1.0, 5.0, false, false);
    }

    /**
     * Inflates the 9000^2 master grid.
     *
     * @return the costs
     */
    @Benchmark
    public CostGrid inflateT8() {
        return InflationLayer.inflate(master, options);
    }
}
