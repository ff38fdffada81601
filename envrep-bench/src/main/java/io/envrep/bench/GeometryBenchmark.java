package io.envrep.bench;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.geometry.raster.CenterArithmetic;
import io.envrep.geometry.raster.PolygonRasterizer;
import io.envrep.geometry.raster.RasterRule;
import io.envrep.geometry.segment.GeometricMap;
import io.envrep.geometry.segment.SegmentDistances;
import io.envrep.geometry.vector.GridVectorizer;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineSegment;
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
 * Geometry benchmarks: rasterising 10 star polygons of 1000 vertices each into a 1000 x 1000 grid (scanline against
 * the seed's per-cell point-in-polygon, here on a 250 x 250 grid over the same area because it is O(cells x
 * vertices); the ANY and ALL rules), vectorising that raster back into polygons, and nearest-segment queries on
 * 10 000 segments (STRtree against brute force). The polygons are {@link GeometryInputs#stars}; the peers script
 * rasterises the same polygons with OpenCV's {@code fillPoly}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 2, time = 2)
@Measurement(iterations = 3, time = 2)
@Fork(1)
public class GeometryBenchmark {

    private Geometry polygons;
    private OccupancyGrid center;
    private GridGeometry grid;
    private GridGeometry coarse;
    private GeometricMap map;
    private List<LineSegment> segments;
    private Coordinate[] queries;

    /** Builds the polygons, the map and the query points. */
    @Setup(Level.Trial)
    public void setUp() {
        GeometryFactory f = new GeometryFactory();
        Random random = new Random(GeometryInputs.SEED);
        polygons = GeometryInputs.stars(random);
        grid = GeometryInputs.grid();
        center = PolygonRasterizer.rasterize(polygons, grid);
        coarse = GridGeometry.of(250, 250, 0.2);
        List<Geometry> lines = new ArrayList<>();
        segments = new ArrayList<>();
        for (int k = 0; k < 10_000; k++) {
            Coordinate a = new Coordinate(random.nextDouble() * 50, random.nextDouble() * 50);
            Coordinate b = new Coordinate(a.x + random.nextDouble() - 0.5, a.y + random.nextDouble() - 0.5);
            lines.add(f.createLineString(new Coordinate[] {a, b}));
            segments.add(new LineSegment(a, b));
        }
        map = GeometricMap.of(f.buildGeometry(lines));
        queries = new Coordinate[1000];
        for (int i = 0; i < queries.length; i++) {
            queries[i] = new Coordinate(random.nextDouble() * 50, random.nextDouble() * 50);
        }
    }

    /**
     * Scanline CENTER rasterisation, 1000 x 1000 cells, 10 polygons of 1000 vertices.
     *
     * @return the grid
     */
    @Benchmark
    public OccupancyGrid rasterizeScanline() {
        return PolygonRasterizer.rasterize(polygons, grid);
    }

    /**
     * The ANY rule (CENTER plus every cell the boundaries pass through), the same polygons and grid.
     *
     * @return the grid
     */
    @Benchmark
    public OccupancyGrid rasterizeAny() {
        return PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ANY, CenterArithmetic.STANDARD))
                .apply(polygons, grid);
    }

    /**
     * The ALL rule (CENTER cells whose closed square the polygons' union covers), the same polygons and grid.
     *
     * @return the grid
     */
    @Benchmark
    public OccupancyGrid rasterizeAll() {
        return PolygonRasterizer.of(new PolygonRasterizer.Options(RasterRule.ALL, CenterArithmetic.STANDARD))
                .apply(polygons, grid);
    }

    /**
     * Vectorising the CENTER raster of the polygons back into polygons with holes, exactly (no simplification).
     *
     * @return the outline
     */
    @Benchmark
    public Geometry vectorizeCenter() {
        return GridVectorizer.vectorize(center);
    }

    /**
     * The seed's per-cell method (every cell centre against every edge of every polygon), 250 x 250 cells.
     *
     * @return the number of occupied cells
     */
    @Benchmark
    public int rasterizeSeedPerCell250() {
        int occupied = 0;
        for (int r = 0; r < coarse.rows(); r++) {
            double py = (r + 0.5) * coarse.resolution();
            for (int c = 0; c < coarse.cols(); c++) {
                double px = (c + 0.5) * coarse.resolution();
                for (int k = 0; k < polygons.getNumGeometries(); k++) {
                    if (inside(px, py, polygons.getGeometryN(k).getCoordinates())) {
                        occupied++;
                        break;
                    }
                }
            }
        }
        return occupied;
    }

    private static boolean inside(double px, double py, Coordinate[] ring) {
        boolean in = false;
        for (int i = 0; i + 1 < ring.length; i++) {
            double x1 = ring[i].x;
            double y1 = ring[i].y;
            double x2 = ring[i + 1].x;
            double y2 = ring[i + 1].y;
            if ((y1 > py) != (y2 > py) && px <= x1 + (py - y1) * (x2 - x1) / (y2 - y1 + 1e-15)) {
                in = !in;
            }
        }
        return in;
    }

    /**
     * 1000 nearest-segment distance queries through the STRtree.
     *
     * @return a checksum
     */
    @Benchmark
    public double nearestSegmentIndexed() {
        double sum = 0;
        for (Coordinate q : queries) {
            sum += map.distance(q);
        }
        return sum;
    }

    /**
     * The same 1000 queries by brute force over all 10 000 segments.
     *
     * @return a checksum
     */
    @Benchmark
    public double nearestSegmentBruteForce() {
        double sum = 0;
        for (Coordinate q : queries) {
            double best = Double.POSITIVE_INFINITY;
            for (LineSegment s : segments) {
                best = Math.min(best, SegmentDistances.distance(q, s.p0, s.p1));
            }
            sum += best;
        }
        return sum;
    }
}
