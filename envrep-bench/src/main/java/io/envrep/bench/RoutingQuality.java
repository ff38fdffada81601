package io.envrep.bench;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.io.RosMap;
import io.envrep.graph.planning.HybridPlanner;
import io.envrep.graph.planning.PlannedPath;
import io.envrep.graph.roadmap.VoronoiRoadmap;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * Path quality of the hybrid planner against grid A* on the same seeded queries as {@link RoutingBenchmark}:
 * the hybrid length over the grid-optimal length (median, maximum) and the least exact distance from any hybrid
 * path to an obstacle cell centre (occupied or unknown), checked cell by cell around every segment.
 * {@code java -cp benchmarks.jar io.envrep.bench.RoutingQuality [MAP.yaml] [RADIUS] [QUERIES]}.
 */
public final class RoutingQuality {

    private RoutingQuality() {
    }

    /**
     * Prints the report.
     *
     * @param args map, radius, number of queries
     * @throws Exception if the map cannot be read
     */
    public static void main(String[] args) throws Exception {
        String map = args.length > 0 ? args[0] : "testdata/maps/warehouse/warehouse.yaml";
        double radius = args.length > 1 ? Double.parseDouble(args[1]) : 0.30;
        int count = args.length > 2 ? Integer.parseInt(args[2]) : 200;
        OccupancyGrid grid = RosMap.read(Path.of(map)).grid();
        VoronoiRoadmap roadmap = VoronoiRoadmap.build(grid, VoronoiRoadmap.Options.ofRadius(radius));
        HybridPlanner planner = HybridPlanner.of(grid, roadmap, 1.0);
        List<Double> ratios = new ArrayList<>();
        double least = Double.POSITIVE_INFINITY;
        int found = 0;
        int mismatched = 0;
        for (WorldPoint[] q : RoutingBenchmark.queries(roadmap.freeSpace(), count, 20261213L)) {
            PlannedPath g = planner.plan(q[0], q[1], HybridPlanner.Mode.GRID);
            PlannedPath h = planner.plan(q[0], q[1], HybridPlanner.Mode.HYBRID);
            if (g.found() != h.found()) {
                mismatched++;
            }
            if (g.found() && h.found()) {
                found++;
                if (g.lengthMeters() > 0) {
                    ratios.add(h.lengthMeters() / g.lengthMeters());
                }
                least = Math.min(least, exactClearance(grid, h.points(), radius + 1.0));
            }
        }
        Collections.sort(ratios);
        System.out.println(String.format(Locale.ROOT, "%s, r = %.2f m, %d queries (%d with a path, %d where the planners "
                + "disagree on reachability): hybrid / grid-optimal length median %.4f, max %.4f, min %.4f; least "
                + "exact distance of a hybrid path to an obstacle cell centre %.4f m", map, radius, count, found,
                mismatched, ratios.get(ratios.size() / 2), ratios.get(ratios.size() - 1), ratios.get(0), least));
    }

    /** The exact least distance from a polyline to obstacle cell centres, searched within {@code reach} metres. */
    static double exactClearance(OccupancyGrid grid, List<WorldPoint> path, double reach) {
        GridGeometry geo = grid.geometry();
        double res = geo.resolution();
        double least = Double.POSITIVE_INFINITY;
        for (int i = 1; i < path.size(); i++) {
            double[] a = geo.worldToGrid(path.get(i - 1));
            double[] b = geo.worldToGrid(path.get(i));
            int c0 = Math.max(0, (int) Math.floor((Math.min(a[0], b[0]) - reach) / res));
            int c1 = Math.min(geo.cols() - 1, (int) Math.floor((Math.max(a[0], b[0]) + reach) / res));
            for (int c = c0; c <= c1; c++) {
                // rows of this column within reach of the segment: the segment's y over the column's x span
                double x = (c + 0.5) * res;
                double[] ys = yRange(a, b, x - reach, x + reach);
                if (ys == null) {
                    continue;
                }
                int r0 = Math.max(0, (int) Math.floor((ys[0] - reach) / res));
                int r1 = Math.min(geo.rows() - 1, (int) Math.floor((ys[1] + reach) / res));
                for (int r = r0; r <= r1; r++) {
                    if (grid.state(r, c) == CellState.FREE) {
                        continue;
                    }
                    double ox = x;
                    double oy = (r + 0.5) * res;
                    double dx = b[0] - a[0];
                    double dy = b[1] - a[1];
                    double len2 = dx * dx + dy * dy;
                    double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((ox - a[0]) * dx + (oy - a[1]) * dy) / len2));
                    least = Math.min(least, Math.hypot(a[0] + t * dx - ox, a[1] + t * dy - oy));
                }
            }
        }
        return least;
    }

    private static double[] yRange(double[] a, double[] b, double x0, double x1) {
        double lo = Math.max(Math.min(a[0], b[0]), x0);
        double hi = Math.min(Math.max(a[0], b[0]), x1);
        if (lo > hi) {
            return null;
        }
        double dx = b[0] - a[0];
        double ya = dx == 0 ? a[1] : a[1] + (lo - a[0]) / dx * (b[1] - a[1]);
        double yb = dx == 0 ? b[1] : a[1] + (hi - a[0]) / dx * (b[1] - a[1]);
        return new double[] {Math.min(ya, yb), Math.max(ya, yb)};
    }
}
