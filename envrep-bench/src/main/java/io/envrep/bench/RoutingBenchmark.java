package io.envrep.bench;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.io.RosMap;
import io.envrep.graph.planning.HybridPlanner;
import io.envrep.graph.planning.PlannedPath;
import io.envrep.graph.roadmap.VoronoiRoadmap;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.Route;
import io.envrep.graph.topology.TopologicalMap;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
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
 * Route queries on a real map (issue 6): the same seeded random pairs of free points answered by grid A* (the
 * reference), the hybrid planner (whole query: joins, roadmap search, shortcuts) and the roadmap search alone (A*
 * between the places nearest to the two points), plus the roadmap build. One operation = all {@link #QUERIES}
 * queries. Run from the project root or give {@code -p map=FILE.yaml}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 5)
@Measurement(iterations = 3, time = 5)
@Fork(1)
public class RoutingBenchmark {

    /** Queries per operation. */
    public static final int QUERIES = 50;

    /** The map YAML. */
    @Param({"testdata/maps/warehouse/warehouse.yaml"})
    public String map;

    /** The robot radius in metres. */
    @Param({"0.30"})
    public double radius;

    OccupancyGrid grid;
    VoronoiRoadmap roadmap;
    HybridPlanner planner;
    List<WorldPoint[]> pairs;
    long[][] placePairs;

    /**
     * Loads the map, builds the roadmap and the planner and draws the queries (seed 20261213).
     *
     * @throws IOException if the map cannot be read
     */
    @Setup(Level.Trial)
    public void setUp() throws IOException {
        grid = RosMap.read(Path.of(map)).grid();
        roadmap = VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(radius));
        planner = HybridPlanner.of(grid, roadmap, 1.0);
        pairs = queries(roadmap.freeSpace(), QUERIES, 20261213L);
        placePairs = new long[QUERIES][];
        for (int i = 0; i < QUERIES; i++) {
            placePairs[i] = new long[] {nearest(roadmap.map(), pairs.get(i)[0]), nearest(roadmap.map(), pairs.get(i)[1])};
        }
    }

    /**
     * Seeded random pairs of free cell centres of a free-space grid.
     *
     * @param free  the free configuration space
     * @param count how many pairs
     * @param seed  the seed
     * @return the pairs
     */
    static List<WorldPoint[]> queries(OccupancyGrid free, int count, long seed) {
        GridGeometry geo = free.geometry();
        List<Integer> cells = new ArrayList<>();
        byte[] codes = free.codesView();
        for (int i = 0; i < codes.length; i++) {
            if (codes[i] == CellState.FREE.code()) {
                cells.add(i);
            }
        }
        Random random = new Random(seed);
        List<WorldPoint[]> pairs = new ArrayList<>();
        for (int i = 0; i < count; i++) {
            int a = cells.get(random.nextInt(cells.size()));
            int b = cells.get(random.nextInt(cells.size()));
            pairs.add(new WorldPoint[] {geo.cellCenter(a / geo.cols(), a % geo.cols()),
                geo.cellCenter(b / geo.cols(), b % geo.cols())});
        }
        return pairs;
    }

    static long nearest(TopologicalMap map, WorldPoint p) {
        long best = -1;
        double d = Double.POSITIVE_INFINITY;
        for (Place q : map.places()) {
            double e = Math.hypot(q.position().x() - p.x(), q.position().y() - p.y());
            if (e < d) {
                d = e;
                best = q.id();
            }
        }
        return best;
    }

    /**
     * Grid A* through cell centres on the free configuration space.
     *
     * @return the total length, so that nothing is optimised away
     */
    @Benchmark
    public double gridAStar() {
        return run(HybridPlanner.Mode.GRID);
    }

    /**
     * The whole hybrid query.
     *
     * @return the total length
     */
    @Benchmark
    public double hybrid() {
        return run(HybridPlanner.Mode.HYBRID);
    }

    /**
     * The graph search alone: A* on the roadmap between the places nearest to the two points.
     *
     * @return the total cost
     */
    @Benchmark
    public double roadmapSearch() {
        double total = 0;
        TopologicalMap m = roadmap.map();
        for (long[] q : placePairs) {
            Route r = m.route(q[0], q[1], TopologicalMap.Algorithm.A_STAR);
            total += r.cost();
        }
        return total;
    }

    /**
     * Building the roadmap (EDT with features, inflation, thinning, graph), per map.
     *
     * @return the roadmap
     */
    @Benchmark
    @BenchmarkMode(Mode.SingleShotTime)
    @Warmup(iterations = 2)
    @Measurement(iterations = 5)
    public VoronoiRoadmap roadmapBuild() {
        return VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(radius));
    }

    private double run(HybridPlanner.Mode mode) {
        double total = 0;
        for (WorldPoint[] q : pairs) {
            PlannedPath p = planner.plan(q[0], q[1], mode);
            total += p.lengthMeters();
        }
        return total;
    }
}
