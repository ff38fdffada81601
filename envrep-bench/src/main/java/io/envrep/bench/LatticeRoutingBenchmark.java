package io.envrep.bench;

import io.envrep.core.grid.WorldPoint;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.Route;
import io.envrep.graph.topology.TopologicalMap;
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
 * Routing on a large topological map: a square lattice of {@code side x side} places, 4-connected, with seeded
 * random weights in [1, 2) m (so that many routes tie in length but not in cost). {@code contractionHierarchy}
 * builds the map and answers one corner-to-corner query by {@code CONTRACTION_HIERARCHY}, so it is the hierarchy's
 * precomputation (single shot); {@code dijkstra} is one such query on a built map. The default sizes are quick;
 * {@code -p side=100} gives 10 000 places.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.SingleShotTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 1)
@Measurement(iterations = 3)
@Fork(1)
public class LatticeRoutingBenchmark {

    /** Places along a side. */
    @Param({"30", "50"})
    public int side;

    private TopologicalMap built;

    /** Builds the map for {@link #dijkstra}. */
    @Setup(Level.Trial)
    public void setUp() {
        built = lattice(side);
    }

    /**
     * The lattice.
     *
     * @param side places along a side
     * @return the map
     */
    static TopologicalMap lattice(int side) {
        TopologicalMap.Builder b = TopologicalMap.undirected();
        Random random = new Random(side);
        for (int i = 0; i < side; i++) {
            for (int j = 0; j < side; j++) {
                b.add(new Place((long) i * side + j, "p", new WorldPoint(i, j), 1));
            }
        }
        for (int i = 0; i < side; i++) {
            for (int j = 0; j < side; j++) {
                long id = (long) i * side + j;
                if (i + 1 < side) {
                    b.connect(id, id + side, 1 + random.nextDouble());
                }
                if (j + 1 < side) {
                    b.connect(id, id + 1, 1 + random.nextDouble());
                }
            }
        }
        return b.build();
    }

    /**
     * A fresh map's first contraction-hierarchy query: the precomputation.
     *
     * @return the route
     */
    @Benchmark
    public Route contractionHierarchy() {
        return lattice(side).route(0, (long) side * side - 1, TopologicalMap.Algorithm.CONTRACTION_HIERARCHY);
    }

    /**
     * One Dijkstra query, corner to corner.
     *
     * @return the route
     */
    @Benchmark
    public Route dijkstra() {
        return built.route(0, (long) side * side - 1, TopologicalMap.Algorithm.DIJKSTRA);
    }
}
