package io.envrep.bench;

import io.envrep.core.costmap.CostGrid;
import io.envrep.core.costmap.Footprint;
import io.envrep.core.costmap.InflationLayer;
import io.envrep.core.distance.DistanceField;
import io.envrep.core.distance.DistanceMetric;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.Parallelism;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.inflation.DiscInflation;
import io.envrep.core.sdf.SignedDistanceField;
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
 * Distance-field, inflation and costmap benchmarks on generated office maps ({@link OfficeMaps}, seed 42, 0.05 m
 * cells) or on any map file given with {@code -p map=FILE} ({@code .npy} or {@code .yaml}).
 *
 * <p>Run: {@code java -jar envrep-bench/target/benchmarks.jar DistanceBenchmark}; one size with
 * {@code -p size=4096}; the sequential kernels only with {@code -p threads=1}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgsAppend = {"-Xmx12g"})
public class DistanceBenchmark {

    /** Cells per side of the generated office map (ignored when {@link #map} is set). */
    @Param({"1024", "4096", "8192"})
    public int size;

    /** A map file to time instead of the generated map: {@code .npy} (uint8, 0.05 m) or {@code .yaml}. */
    @Param({""})
    public String map;

    /**
     * Worker threads: 1 runs on the calling thread, more run the EDT and disc kernels in bands of rows and the L1
     * kernel in strips of columns on a pool (the L1 and disc kernels use at most one worker per 2^20 cells).
     */
    @Param({"1", "2"})
    public int threads;

    private OccupancyGrid grid;
    private CostGrid master;
    private ForkJoinPool pool;
    private DistanceTransform.Options euclidean;
    private InflationLayer.Options nav2;

    /** Loads the map and makes the pool once per trial. */
    @Setup(Level.Trial)
    public void setUp() {
        grid = BenchMaps.load(size, map);
        master = CostGrid.fromOccupancy(grid, true);
        Parallelism where = Parallelism.sequential();
        if (threads > 1) {
            pool = new ForkJoinPool(threads);
            where = Parallelism.of(pool);
        }
        euclidean = DistanceTransform.Options.DEFAULT.withParallelism(where);
        // nav2_bringup's deployed configuration: robot_radius 0.22 + padding 0.01, inflation 0.70 m, csf 3.0
        nav2 = InflationLayer.Options.of(0.70, 3.0, Footprint.ofRadius(0.22).padded(0.01));
    }

    /** Stops the pool. */
    @TearDown(Level.Trial)
    public void tearDown() {
        if (pool != null) {
            pool.shutdown();
        }
    }

    /**
     * The exact Euclidean distance transform (integer squared cells), as {@code distance_transform_edt}.
     *
     * @return the field
     */
    @Benchmark
    public DistanceField edt() {
        return DistanceTransform.of(euclidean).apply(grid);
    }

    /**
     * The exact signed distance field (two transforms).
     *
     * @return the field
     */
    @Benchmark
    public SignedDistanceField sdf() {
        return SignedDistanceField.compute(grid, euclidean);
    }

    /**
     * Disc inflation for r = 0.30 m at 0.05 m (a 13-cell disc), by the bit-packed kernel, as {@code cv2.dilate},
     * in bands of rows on the pool when {@code threads > 1}.
     *
     * @return the inflated grid
     */
    @Benchmark
    public OccupancyGrid inflateDisc() {
        return DiscInflation.inflate(grid, DiscInflation.Options.ofRadius(0.30), UnknownCells.OCCUPIED,
                euclidean.parallelism());
    }

    /**
     * The Manhattan (L1) brushfire, as {@code cv2.distanceTransform(DIST_L1)}, on the pool when {@code threads > 1}.
     *
     * @return the field
     */
    @Benchmark
    public DistanceField brushfireL1() {
        return DistanceTransform.of(DistanceTransform.Options.of(DistanceMetric.MANHATTAN)
                .withParallelism(euclidean.parallelism())).apply(grid);
    }

    /**
     * nav2's inflation layer with nav2_bringup's configuration.
     *
     * @return the costs
     */
    @Benchmark
    public CostGrid costmap() {
        return InflationLayer.inflate(master, nav2);
    }
}
