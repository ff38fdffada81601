package io.envrep.graph.planning;

import io.envrep.core.distance.DistanceField;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.inflation.CollisionRule;
import io.envrep.core.inflation.DiscInflation;
import io.envrep.core.occupancy.RayTracer;
import io.envrep.graph.roadmap.VoronoiRoadmap;
import io.envrep.graph.topology.Connection;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.PriorityQueue;
import org.jgrapht.Graph;

/**
 * Plans paths for a disc robot on a grid with a roadmap (seed section 6, hybrid maps): the global route on the
 * roadmap, the local parts on the grid.
 *
 * <p>A query: (1) the start and goal are repaired to the nearest free cell within the repair distance when they
 * are not free (the result says how far they moved); (2) each is joined to the roadmap by its shortest grid path
 * (8-connected, no corner cutting) to the nearest roadmap cell, from a Dijkstra flood out of every roadmap cell
 * made once when the planner is built; (3) the route through the
 * roadmap is found by A* (the Euclidean heuristic: roadmap connections are searched by their length); (4) the
 * resulting polyline is shortened by collision-checked shortcuts and pulled taut around the corners
 * ({@link Mode#HYBRID}); so is a second route, with the first one's connections made three times dearer (the way
 * round the other side of an obstacle, which shortening cannot reach), and the shorter of the two is kept. Every
 * segment of the result lies in the free configuration space: the cells left free by conservative disc inflation
 * ({@code sdf >= r + √2/2·Δ}, unknown cells are obstacles), so that every point of the path is at least r from
 * every obstacle cell centre; every segment of a result is checked. Roadmap connections with a segment outside
 * it are not used. When the roadmap gives no route (a foreign roadmap that misses a region, or a one-way roadmap
 * whose connections at the nearest roadmap cell lead away) the planner falls back to grid A*, which ignores the
 * roadmap's directions; so "no route" means the goal is unreachable in the free space.
 *
 * <p>Queries on one planner are serialised (synchronized); the search state and the flood are primitive arrays of
 * about 35 bytes per cell, allocated once. A query costs the roadmap search, the two grid paths to the roadmap and
 * the collision checks of the shortening, not a grid search over the map.
 */
public final class HybridPlanner {

    /** Which planner answers. */
    public enum Mode {
        /** Grid A* through cell centres (the optimal 8-connected path); the reference. */
        GRID,
        /** The roadmap route joined to start and goal, not shortened. */
        ROADMAP,
        /** The roadmap route, shortened by shortcuts and pulled taut (every segment checked); a straight line when it is free. */
        HYBRID
    }

    /**
     * Options of a planner.
     *
     * @param radiusMeters the robot radius r in metres, finite and {@code >= 0}
     * @param repairMeters how far a start or goal that is not free may be moved to a free cell, {@code >= 0}
     */
    public record Options(double radiusMeters, double repairMeters) {

        /**
         * Validates the options.
         *
         * @param radiusMeters the component of the same name
         * @param repairMeters the component of the same name
         * @throws IllegalArgumentException if a value is negative or not finite
         */
        public Options {
            if (!(radiusMeters >= 0) || !Double.isFinite(radiusMeters)) {
                throw new IllegalArgumentException("radius must be finite and >= 0 m, got " + radiusMeters);
            }
            if (!(repairMeters >= 0) || !Double.isFinite(repairMeters)) {
                throw new IllegalArgumentException("repair distance must be finite and >= 0 m, got " + repairMeters);
            }
        }

        /**
         * A radius with the default repair distance of 1 m.
         *
         * @param radiusMeters the robot radius in metres
         * @return the options
         */
        public static Options ofRadius(double radiusMeters) {
            return new Options(radiusMeters, 1.0);
        }
    }

    /** Tightening splits segments into pieces of at most this length. */
    private static final double TIGHTEN_PIECE_METERS = 1.0;
    /** How much dearer the first route's connections are made when the planner looks for the other way round. */
    private static final double ALTERNATIVE_PENALTY = 3;
    /** Tightening passes over the inner vertices. */
    private static final int TIGHTEN_PASSES = 4;

    private final GridGeometry geo;
    private final OccupancyGrid freeSpace;
    private final int cols;
    private final double res;
    private final byte[] free;
    /**
     * Distances to the obstacle cells (unknown as obstacles) for the clearance: every cell a result passes is free,
     * where the signed distance (CENTER convention) is this distance, so one EDT serves instead of an SDF's two.
     */
    private final DistanceField distances;
    private final Options options;
    private final GridSearch search;
    /** A flood from every roadmap cell: each free cell's shortest grid path to the roadmap. Read-only. */
    private final GridSearch toRoadmap;
    private final boolean bidirectional;
    // the usable roadmap, in primitive arrays: nodes, edges (u -> v with polylines), adjacency
    private final int nodeCount;
    private final double[] nodeX;
    private final double[] nodeY;
    private final int[] edgeU;
    private final int[] edgeV;
    private final double[] edgeLength;
    private final double[][] edgeXY;
    private final double[][] edgeArc;
    private final int[] adjStart;
    private final int[] adjEdge;
    private final int unusable;
    // roadmap cells: per cell the first of a linked list of (edge, segment) tags
    private final int[] tagFirst;
    private final int[] tagEdge;
    private final int[] tagSegment;
    private final int[] tagNext;

    private HybridPlanner(OccupancyGrid grid, OccupancyGrid freeSpace, TopologicalMap roadmap, Options options) {
        this.geo = grid.geometry();
        this.freeSpace = freeSpace;
        this.cols = geo.cols();
        this.res = geo.resolution();
        this.options = options;
        int n = geo.cellCount();
        byte[] codes = freeSpace.codesView();
        byte freeCode = (byte) CellState.FREE.code();
        this.free = new byte[n];
        for (int i = 0; i < n; i++) {
            free[i] = codes[i] == freeCode ? 0 : (byte) GridSearch.BLOCKED;
        }
        this.distances = DistanceTransform.compute(grid);
        this.search = new GridSearch(geo.rows(), cols, free, 0);
        this.toRoadmap = new GridSearch(geo.rows(), cols, free, 0);
        Graph<Place, Connection> g = roadmap.graph();
        this.bidirectional = !g.getType().isDirected();
        Map<Place, Integer> index = new HashMap<>();
        List<Place> places = new ArrayList<>(g.vertexSet());
        places.sort((a, b) -> Long.compare(a.id(), b.id()));
        nodeCount = places.size();
        nodeX = new double[nodeCount];
        nodeY = new double[nodeCount];
        for (int i = 0; i < nodeCount; i++) {
            index.put(places.get(i), i);
            nodeX[i] = places.get(i).position().x();
            nodeY[i] = places.get(i).position().y();
        }
        List<Connection> usable = new ArrayList<>();
        int rejected = 0;
        for (Connection c : g.edgeSet()) {
            if (isFree(c.polyline())) {
                usable.add(c);
            } else {
                rejected++;
            }
        }
        // a fixed order (by end ids, then length) so that ties between routes break the same way on every run
        usable.sort(java.util.Comparator.<Connection>comparingLong(c -> g.getEdgeSource(c).id())
                .thenComparingLong(c -> g.getEdgeTarget(c).id()).thenComparingDouble(Connection::lengthMeters));
        this.unusable = rejected;
        int m = usable.size();
        edgeU = new int[m];
        edgeV = new int[m];
        edgeLength = new double[m];
        edgeXY = new double[m][];
        edgeArc = new double[m][];
        int[] degree = new int[nodeCount + 1];
        for (int e = 0; e < m; e++) {
            Connection c = usable.get(e);
            edgeU[e] = index.get(g.getEdgeSource(c));
            edgeV[e] = index.get(g.getEdgeTarget(c));
            List<WorldPoint> pl = c.polyline();
            edgeXY[e] = new double[2 * pl.size()];
            edgeArc[e] = new double[pl.size()];
            for (int k = 0; k < pl.size(); k++) {
                edgeXY[e][2 * k] = pl.get(k).x();
                edgeXY[e][2 * k + 1] = pl.get(k).y();
                if (k > 0) {
                    edgeArc[e][k] = edgeArc[e][k - 1] + Math.hypot(pl.get(k).x() - pl.get(k - 1).x(),
                            pl.get(k).y() - pl.get(k - 1).y());
                }
            }
            edgeLength[e] = edgeArc[e][pl.size() - 1];
            degree[edgeU[e]]++;
            if (bidirectional) {
                degree[edgeV[e]]++;
            }
        }
        adjStart = new int[nodeCount + 1];
        for (int i = 0; i < nodeCount; i++) {
            adjStart[i + 1] = adjStart[i] + degree[i];
        }
        adjEdge = new int[adjStart[nodeCount]];
        int[] fill = Arrays.copyOf(adjStart, nodeCount);
        for (int e = 0; e < m; e++) {
            adjEdge[fill[edgeU[e]]++] = e;
            if (bidirectional) {
                adjEdge[fill[edgeV[e]]++] = e;
            }
        }
        tagFirst = new int[n];
        Arrays.fill(tagFirst, -1);
        List<int[]> tags = new ArrayList<>();
        for (int e = 0; e < m; e++) {
            int edge = e;
            double[] xy = edgeXY[e];
            for (int k = 0; k + 1 < xy.length / 2; k++) {
                int segment = k;
                double[] a = grid(xy[2 * k], xy[2 * k + 1]);
                double[] b = grid(xy[2 * k + 2], xy[2 * k + 3]);
                RayTracer.traverseClosed(a[0], a[1], b[0], b[1], (row, col) -> {
                    int cell = row * cols + col;
                    if (tagFirst[cell] < 0 || tags.get(tagFirst[cell])[0] != edge) {
                        tags.add(new int[] {edge, segment, tagFirst[cell]});
                        tagFirst[cell] = tags.size() - 1;
                    }
                    return true;
                });
            }
        }
        tagEdge = new int[tags.size()];
        tagSegment = new int[tags.size()];
        tagNext = new int[tags.size()];
        for (int t = 0; t < tags.size(); t++) {
            tagEdge[t] = tags.get(t)[0];
            tagSegment[t] = tags.get(t)[1];
            tagNext[t] = tags.get(t)[2];
        }
        int[] sources = java.util.stream.IntStream.range(0, n).filter(i -> tagFirst[i] >= 0).toArray();
        toRoadmap.flood(sources);
    }

    /**
     * A planner on a grid with a roadmap made by {@link VoronoiRoadmap} (its radius and free space are reused).
     *
     * @param grid         the map the roadmap was built from
     * @param roadmap      the roadmap
     * @param repairMeters how far a start or goal may be moved to a free cell
     * @return the planner
     * @throws IllegalArgumentException if the roadmap's free space does not have the grid's geometry
     */
    public static HybridPlanner of(OccupancyGrid grid, VoronoiRoadmap roadmap, double repairMeters) {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(roadmap, "roadmap");
        if (!roadmap.freeSpace().geometry().equals(grid.geometry())) {
            throw new IllegalArgumentException("the roadmap was built on a grid of another geometry: "
                    + roadmap.freeSpace().geometry() + ", not " + grid.geometry());
        }
        return new HybridPlanner(grid, roadmap.freeSpace(), roadmap.map(),
                new Options(roadmap.options().radiusMeters(), repairMeters));
    }

    /**
     * A planner on a grid with any roadmap (for example one read from a nav2_route GeoJSON file): connection
     * polylines are its world geometry; connections leaving the free space are not used.
     *
     * @param grid    the map
     * @param roadmap the roadmap
     * @param options radius and repair distance
     * @return the planner
     */
    public static HybridPlanner of(OccupancyGrid grid, TopologicalMap roadmap, Options options) {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(roadmap, "roadmap");
        Objects.requireNonNull(options, "options");
        OccupancyGrid freeSpace = DiscInflation.inflate(grid,
                new DiscInflation.Options(options.radiusMeters(), CollisionRule.OPEN, true), UnknownCells.OCCUPIED);
        return new HybridPlanner(grid, freeSpace, roadmap, options);
    }

    /**
     * The free configuration space the planner works in (FREE cells: the robot's centre may be there).
     *
     * @return the conservatively inflated grid
     */
    public OccupancyGrid freeSpace() {
        return freeSpace;
    }

    /**
     * How many roadmap connections were left out because a segment leaves the free space.
     *
     * @return the count
     */
    public int unusableConnections() {
        return unusable;
    }

    /**
     * The options in use.
     *
     * @return the options
     */
    public Options options() {
        return options;
    }

    /**
     * Plans a path between two world points with the hybrid planner.
     *
     * @param start the start
     * @param goal  the goal
     * @return the path, or "no route" when the goal cannot be reached
     * @throws IllegalArgumentException if a point is outside the map, or is not free and has no free cell within
     *                                  the repair distance
     */
    public PlannedPath plan(WorldPoint start, WorldPoint goal) {
        return plan(start, goal, Mode.HYBRID);
    }

    /**
     * Plans a path between two world points.
     *
     * @param start the start
     * @param goal  the goal
     * @param mode  grid A*, roadmap, or hybrid
     * @return the path, or "no route" when the goal cannot be reached
     * @throws IllegalArgumentException if a point is outside the map, or is not free and has no free cell within
     *                                  the repair distance
     */
    public synchronized PlannedPath plan(WorldPoint start, WorldPoint goal, Mode mode) {
        Objects.requireNonNull(mode, "mode");
        Endpoint s = repair(start, "start");
        Endpoint t = repair(goal, "goal");
        List<double[]> path;
        if (s.x == t.x && s.y == t.y) {
            // already there, in every mode (the roadmap would otherwise go out to its nearest connection and back)
            path = List.of(new double[] {s.x, s.y}, new double[] {t.x, t.y});
        } else if (mode == Mode.GRID) {
            path = gridPath(s, t);
        } else if (mode == Mode.HYBRID && segmentFree(s.x, s.y, t.x, t.y)) {
            path = List.of(new double[] {s.x, s.y}, new double[] {t.x, t.y});
        } else {
            boolean[] used = new boolean[edgeU.length];
            path = roadmapPath(s, t, null, used);
            if (path == null) {
                path = gridPath(s, t);
            } else if (mode == Mode.HYBRID) {
                path = shortcut(tighten(shortcut(path)));
                // the other way round: the roadmap route with its connections made ALTERNATIVE_PENALTY times
                // dearer, shortened the same way, when it is shorter (shortening keeps a route on its side of
                // each obstacle, and the roadmap's cheapest side is not always the one that shortens best)
                double[] factor = new double[edgeU.length];
                for (int e = 0; e < factor.length; e++) {
                    factor[e] = used[e] ? ALTERNATIVE_PENALTY : 1;
                }
                List<double[]> other = roadmapPath(s, t, factor, new boolean[edgeU.length]);
                if (other != null) {
                    other = shortcut(tighten(shortcut(other)));
                    if (length(other) < length(path) && allFree(other)) {
                        path = other;
                    }
                }
            }
        }
        if (path != null && !allFree(path)) {
            // every segment is checked, not only the shortcuts: a part that is free by construction (a grid path,
            // a foot point beside a checked cell centre) is confirmed here, and a roadmap part that is not (which
            // would be a bug) gives way to the grid path
            path = gridPath(s, t);
        }
        if (path == null) {
            return PlannedPath.none(s.moved, t.moved);
        }
        List<WorldPoint> points = new ArrayList<>(path.size());
        double length = 0;
        double clearance = Double.POSITIVE_INFINITY;
        for (int i = 0; i < path.size(); i++) {
            double[] p = path.get(i);
            points.add(new WorldPoint(p[0], p[1]));
            if (i > 0) {
                double[] q = path.get(i - 1);
                length += Math.hypot(p[0] - q[0], p[1] - q[1]);
            }
            clearance = Math.min(clearance, i > 0 ? segmentClearance(path.get(i - 1), p) : pointClearance(p));
        }
        return new PlannedPath(true, points, length, clearance, s.moved, t.moved);
    }

    /** A start or goal: its cell, its (possibly repaired) point and how far it moved. */
    private static final class Endpoint {
        final int cell;
        final double x;
        final double y;
        final double moved;

        Endpoint(int cell, double x, double y, double moved) {
            this.cell = cell;
            this.x = x;
            this.y = y;
            this.moved = moved;
        }
    }

    private Endpoint repair(WorldPoint p, String what) {
        Objects.requireNonNull(p, what);
        if (!Double.isFinite(p.x()) || !Double.isFinite(p.y())) {
            throw new IllegalArgumentException(what + " must have finite coordinates, got (" + p.x() + ", " + p.y()
                    + ")");
        }
        var cell = geo.worldToCell(p).orElseThrow(() -> new IllegalArgumentException(what + " (" + p.x() + ", "
                + p.y() + ") is outside the map"));
        int row = cell.row();
        int col = cell.col();
        if (free[row * cols + col] == 0) {
            return new Endpoint(row * cols + col, p.x(), p.y(), 0);
        }
        // (rings beyond the grid's size hold no cells: a repair distance far larger than the map ends there)
        int reach = (int) Math.min(Math.ceil(options.repairMeters() / res) + 1, Math.max(geo.rows(), geo.cols()));
        double best = Double.POSITIVE_INFINITY;
        int bestCell = -1;
        for (int k = 1; k <= reach && (k - 0.5) * res <= Math.min(best, options.repairMeters()); k++) {
            for (int dr = -k; dr <= k; dr++) {
                for (int dc = -k; dc <= k; dc++) {
                    if (Math.max(Math.abs(dr), Math.abs(dc)) != k || !geo.contains(row + dr, col + dc)) {
                        continue;
                    }
                    int q = (row + dr) * cols + col + dc;
                    if (free[q] != 0) {
                        continue;
                    }
                    WorldPoint c = geo.cellCenter(row + dr, col + dc);
                    double d = Math.hypot(c.x() - p.x(), c.y() - p.y());
                    if (d <= options.repairMeters() && (d < best || (d == best && q < bestCell))) {
                        best = d;
                        bestCell = q;
                    }
                }
            }
        }
        if (bestCell < 0) {
            throw new IllegalArgumentException(what + " (" + p.x() + ", " + p.y() + ") is not free for a robot of "
                    + "radius " + options.radiusMeters() + " m and no free cell is within " + options.repairMeters()
                    + " m");
        }
        WorldPoint c = geo.cellCenter(bestCell / cols, bestCell % cols);
        return new Endpoint(bestCell, c.x(), c.y(), best);
    }

    private List<double[]> gridPath(Endpoint s, Endpoint t) {
        if (search.aStar(s.cell, t.cell) == Double.POSITIVE_INFINITY) {
            return null;
        }
        int[] cells = search.path(t.cell);
        List<double[]> path = new ArrayList<>(cells.length + 1);
        path.add(new double[] {s.x, s.y});
        for (int i = 1; i < cells.length - 1; i++) {
            path.add(centre(cells[i]));
        }
        path.add(new double[] {t.x, t.y});
        return path;
    }

    // ---------------------------------------------------------------- the roadmap part

    /**
     * A way onto (or off) the roadmap: a grid path to a roadmap cell, then straight to the closest point of the
     * connection's segment through that cell (checked free).
     */
    private static final class Entry {
        final double cost;
        final int edge;
        final int segment;
        final double qx;
        final double qy;
        final double arc;

        Entry(double cost, int edge, int segment, double qx, double qy, double arc) {
            this.cost = cost;
            this.edge = edge;
            this.segment = segment;
            this.qx = qx;
            this.qy = qy;
            this.arc = arc;
        }
    }

    /**
     * The ways onto the roadmap from an endpoint: the shortest grid path to the nearest roadmap cell (precomputed
     * by the flood), then onto each connection through that cell.
     */
    private List<Entry> entries(Endpoint from) {
        List<Entry> found = new ArrayList<>();
        double cost = toRoadmap.cost(from.cell);
        if (cost == Double.POSITIVE_INFINITY) {
            return found;
        }
        int cell = toRoadmap.path(from.cell)[0];
        for (int t = tagFirst[cell]; t >= 0; t = tagNext[t]) {
            Entry e = entry(cell, cost, tagEdge[t], tagSegment[t]);
            if (e != null) {
                found.add(e);
            }
        }
        return found;
    }

    private Entry entry(int cell, double costCells, int e, int k) {
        double[] c = centre(cell);
        double[] xy = edgeXY[e];
        double ax = xy[2 * k];
        double ay = xy[2 * k + 1];
        double bx = xy[2 * k + 2] - ax;
        double by = xy[2 * k + 3] - ay;
        double len2 = bx * bx + by * by;
        double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((c[0] - ax) * bx + (c[1] - ay) * by) / len2));
        double qx = ax + t * bx;
        double qy = ay + t * by;
        double arc = edgeArc[e][k] + t * Math.sqrt(len2);
        if (!segmentFree(c[0], c[1], qx, qy)) {
            return null; // the foot on the connection lies beyond a blocked cell: not a way on
        }
        return new Entry(costCells * res + Math.hypot(qx - c[0], qy - c[1]), e, k, qx, qy, arc);
    }

    /** The length of a polyline. */
    private static double length(List<double[]> path) {
        double length = 0;
        for (int i = 1; i < path.size(); i++) {
            length += Math.hypot(path.get(i)[0] - path.get(i - 1)[0], path.get(i)[1] - path.get(i - 1)[1]);
        }
        return length;
    }

    /**
     * The route through the roadmap between two endpoints, joined to them: A* over the connections, each costing
     * its length times {@code factor[e]} (all 1 if null; factors {@code >= 1} keep the Euclidean heuristic
     * admissible); marks in {@code used} the connections the route runs along; null if the roadmap has no route.
     */
    private List<double[]> roadmapPath(Endpoint s, Endpoint t, double[] factor, boolean[] used) {
        List<Entry> starts = entries(s);
        List<Entry> goals = entries(t);
        double best = Double.POSITIVE_INFINITY;
        int kind = 0; // 2 along one connection, 3 through places
        Entry bestStart = null;
        Entry bestGoal = null;
        for (Entry a : starts) {
            for (Entry b : goals) {
                if (a.edge == b.edge && (bidirectional || a.arc <= b.arc)) {
                    double c = a.cost + Math.abs(a.arc - b.arc) * (factor == null ? 1 : factor[a.edge]) + b.cost;
                    if (c < best) {
                        best = c;
                        kind = 2;
                        bestStart = a;
                        bestGoal = b;
                    }
                }
            }
        }
        // goal offsets per node: from the node along an edge to a goal entry and down to the goal
        double[] goalOffset = new double[nodeCount];
        Entry[] goalVia = new Entry[nodeCount];
        Arrays.fill(goalOffset, Double.POSITIVE_INFINITY);
        for (Entry b : goals) {
            double f = factor == null ? 1 : factor[b.edge];
            offer(goalOffset, goalVia, edgeU[b.edge], b.cost + b.arc * f, b);
            if (bidirectional) {
                offer(goalOffset, goalVia, edgeV[b.edge], b.cost + (edgeLength[b.edge] - b.arc) * f, b);
            }
        }
        double[] dist = new double[nodeCount];
        int[] viaEdge = new int[nodeCount];
        Entry[] startVia = new Entry[nodeCount];
        Arrays.fill(dist, Double.POSITIVE_INFINITY);
        for (Entry a : starts) {
            double f = factor == null ? 1 : factor[a.edge];
            offerStart(dist, viaEdge, startVia, edgeV[a.edge], a.cost + (edgeLength[a.edge] - a.arc) * f, a);
            if (bidirectional) {
                offerStart(dist, viaEdge, startVia, edgeU[a.edge], a.cost + a.arc * f, a);
            }
        }
        PriorityQueue<double[]> open = new PriorityQueue<>((x, y) -> Double.compare(x[0], y[0]) != 0
                ? Double.compare(x[0], y[0]) : Double.compare(x[1], y[1]));
        for (int v = 0; v < nodeCount; v++) {
            if (dist[v] < Double.POSITIVE_INFINITY) {
                open.add(new double[] {dist[v] + heuristic(v, t), v, dist[v]});
            }
        }
        boolean[] closed = new boolean[nodeCount];
        int bestNode = -1;
        while (!open.isEmpty()) {
            double[] top = open.poll();
            int u = (int) top[1];
            if (closed[u] || top[2] != dist[u]) {
                continue;
            }
            if (top[0] >= best) {
                break;
            }
            closed[u] = true;
            if (dist[u] + goalOffset[u] < best) {
                best = dist[u] + goalOffset[u];
                kind = 3;
                bestNode = u;
            }
            for (int a = adjStart[u]; a < adjStart[u + 1]; a++) {
                int e = adjEdge[a];
                int v = edgeU[e] == u ? edgeV[e] : edgeU[e];
                double d = dist[u] + edgeLength[e] * (factor == null ? 1 : factor[e]);
                if (d < dist[v]) {
                    dist[v] = d;
                    viaEdge[v] = e;
                    startVia[v] = null;
                    open.add(new double[] {d + heuristic(v, t), v, d});
                }
            }
        }
        if (kind == 0) {
            return null;
        }
        List<double[]> path = new ArrayList<>();
        Entry a = kind == 2 ? bestStart : null;
        if (kind == 3) {
            // walk back from the best node to the entry that started its route
            List<Integer> edges = new ArrayList<>();
            int v = bestNode;
            while (startVia[v] == null) {
                int e = viaEdge[v];
                edges.add(e);
                v = edgeU[e] == v ? edgeV[e] : edgeU[e];
            }
            a = startVia[v];
            for (int e : edges) {
                used[e] = true;
            }
            used[a.edge] = true;
            used[goalVia[bestNode].edge] = true;
            appendFromStart(path, s);
            path.add(new double[] {a.qx, a.qy});
            appendAlong(path, a.edge, a.segment, v == edgeV[a.edge]);
            for (int i = edges.size() - 1; i >= 0; i--) {
                int e = edges.get(i);
                boolean forward = edgeU[e] == v;
                appendEdge(path, e, forward);
                v = forward ? edgeV[e] : edgeU[e];
            }
            Entry b = goalVia[bestNode];
            appendAlongTo(path, b, bestNode == edgeU[b.edge]);
            appendToGoal(path, t);
            return dedupe(path);
        }
        Entry b = bestGoal;
        used[a.edge] = true;
        appendFromStart(path, s);
        path.add(new double[] {a.qx, a.qy});
        double[] xy = edgeXY[a.edge];
        if (a.arc <= b.arc) {
            for (int k = a.segment + 1; k <= b.segment; k++) {
                path.add(new double[] {xy[2 * k], xy[2 * k + 1]});
            }
        } else {
            for (int k = a.segment; k > b.segment; k--) {
                path.add(new double[] {xy[2 * k], xy[2 * k + 1]});
            }
        }
        path.add(new double[] {b.qx, b.qy});
        appendToGoal(path, t);
        return dedupe(path);
    }

    private static void offer(double[] offset, Entry[] via, int node, double cost, Entry e) {
        if (cost < offset[node]) {
            offset[node] = cost;
            via[node] = e;
        }
    }

    private static void offerStart(double[] dist, int[] viaEdge, Entry[] via, int node, double cost, Entry e) {
        if (cost < dist[node]) {
            dist[node] = cost;
            viaEdge[node] = -1;
            via[node] = e;
        }
    }

    private double heuristic(int v, Endpoint t) {
        return Math.hypot(nodeX[v] - t.x, nodeY[v] - t.y);
    }

    /** Appends the start and the grid path from it to its roadmap cell (whose centre ends the part). */
    private void appendFromStart(List<double[]> path, Endpoint s) {
        int[] cells = toRoadmap.path(s.cell);
        path.add(new double[] {s.x, s.y});
        for (int i = cells.length - 2; i >= 0; i--) {
            path.add(centre(cells[i]));
        }
    }

    /** Appends the grid path from the goal's roadmap cell to the goal, then the goal. */
    private void appendToGoal(List<double[]> path, Endpoint t) {
        int[] cells = toRoadmap.path(t.cell);
        for (int i = 0; i < cells.length - 1; i++) {
            path.add(centre(cells[i]));
        }
        path.add(new double[] {t.x, t.y});
    }

    /** From an entry point on segment k of edge e to the edge's end (v) or start (u). */
    private void appendAlong(List<double[]> path, int e, int k, boolean towardV) {
        double[] xy = edgeXY[e];
        int last = xy.length / 2 - 1;
        if (towardV) {
            for (int i = k + 1; i <= last; i++) {
                path.add(new double[] {xy[2 * i], xy[2 * i + 1]});
            }
        } else {
            for (int i = k; i >= 0; i--) {
                path.add(new double[] {xy[2 * i], xy[2 * i + 1]});
            }
        }
    }

    /** From the edge's start (u) or end (v) to the entry point, then the entry's cell centre. */
    private void appendAlongTo(List<double[]> path, Entry b, boolean fromU) {
        double[] xy = edgeXY[b.edge];
        int last = xy.length / 2 - 1;
        if (fromU) {
            for (int i = 0; i <= b.segment; i++) {
                path.add(new double[] {xy[2 * i], xy[2 * i + 1]});
            }
        } else {
            for (int i = last; i > b.segment; i--) {
                path.add(new double[] {xy[2 * i], xy[2 * i + 1]});
            }
        }
        path.add(new double[] {b.qx, b.qy});
    }

    private void appendEdge(List<double[]> path, int e, boolean forward) {
        double[] xy = edgeXY[e];
        int count = xy.length / 2;
        for (int i = 1; i < count; i++) {
            int k = forward ? i : count - 1 - i;
            path.add(new double[] {xy[2 * k], xy[2 * k + 1]});
        }
    }

    private static List<double[]> dedupe(List<double[]> path) {
        List<double[]> out = new ArrayList<>(path.size());
        for (double[] p : path) {
            if (out.isEmpty() || out.get(out.size() - 1)[0] != p[0] || out.get(out.size() - 1)[1] != p[1]) {
                out.add(p);
            }
        }
        return out;
    }

    /**
     * Greedy shortcuts: from each kept point, the farthest later point reachable by a free straight segment
     * (found by galloping then bisection; the consecutive segments are free by construction).
     */
    private List<double[]> shortcut(List<double[]> path) {
        int last = path.size() - 1;
        List<double[]> out = new ArrayList<>();
        out.add(path.get(0));
        int i = 0;
        while (i < last) {
            double[] p = path.get(i);
            int lo = i + 1;
            int hi = -1;
            int step = 1;
            while (true) {
                int j = lo + step;
                if (j >= last) {
                    if (lo < last && segmentFree(p, path.get(last))) {
                        lo = last;
                    } else if (lo < last) {
                        hi = last;
                    }
                    break;
                }
                if (segmentFree(p, path.get(j))) {
                    lo = j;
                    step <<= 1;
                } else {
                    hi = j;
                    break;
                }
            }
            if (hi > 0) {
                while (hi - lo > 1) {
                    int mid = (lo + hi) >>> 1;
                    if (segmentFree(p, path.get(mid))) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
            }
            out.add(path.get(lo));
            i = lo;
        }
        return out;
    }

    /**
     * Pulls the path taut: long segments are split into pieces of at most a metre (so that the path can bend where
     * it must), then every inner vertex is moved, in a few passes, as far as it can go toward the chord of its two
     * neighbours while both of its segments stay free (bisection on the way there). Shortcuts alone keep the
     * roadmap's vertices, which run down the middle of the free space; this lets the path hug the corners.
     */
    private List<double[]> tighten(List<double[]> path) {
        List<double[]> p = new ArrayList<>();
        for (int i = 0; i < path.size(); i++) {
            double[] b = path.get(i);
            if (i > 0) {
                double[] a = path.get(i - 1);
                int pieces = (int) Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / TIGHTEN_PIECE_METERS);
                for (int k = 1; k < pieces; k++) {
                    double t = (double) k / pieces;
                    p.add(new double[] {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
                }
            }
            p.add(b.clone());
        }
        for (int pass = 0; pass < TIGHTEN_PASSES; pass++) {
            for (int i = 1; i + 1 < p.size(); i++) {
                double[] a = p.get(i - 1);
                double[] v = p.get(i);
                double[] b = p.get(i + 1);
                double dx = b[0] - a[0];
                double dy = b[1] - a[1];
                double len2 = dx * dx + dy * dy;
                double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((v[0] - a[0]) * dx + (v[1] - a[1]) * dy) / len2));
                double mx = a[0] + t * dx;
                double my = a[1] + t * dy;
                double lo = 0;
                double hi = 1;
                double[] best = v;
                for (int k = 0; k < 8; k++) {
                    double mid = k == 0 ? 1 : (lo + hi) / 2;
                    double[] c = {v[0] + mid * (mx - v[0]), v[1] + mid * (my - v[1])};
                    if (segmentFree(a, c) && segmentFree(c, b)) {
                        best = c;
                        lo = mid;
                        if (k == 0) {
                            break;
                        }
                    } else {
                        hi = mid;
                    }
                }
                p.set(i, best);
            }
        }
        return p;
    }

    // ---------------------------------------------------------------- cells and segments

    private boolean allFree(List<double[]> path) {
        for (int i = 1; i < path.size(); i++) {
            if (!segmentFree(path.get(i - 1), path.get(i))) {
                return false;
            }
        }
        return true;
    }

    private boolean segmentFree(double[] a, double[] b) {
        return segmentFree(a[0], a[1], b[0], b[1]);
    }

    private boolean segmentFree(double ax, double ay, double bx, double by) {
        double[] a = grid(ax, ay);
        double[] b = grid(bx, by);
        if (!inside(a) || !inside(b)) {
            return false;
        }
        boolean[] clear = {true};
        segmentCells(a, b, (row, col) -> clear[0] = free[row * cols + col] == 0);
        return clear[0];
    }

    /**
     * The cells a segment in grid units passes through as closed squares ({@link RayTracer#traverseClosed}), and,
     * where it steps diagonally through a grid corner between two obstacle cells of the map, those two cells: a
     * segment may not slip through a wall one cell thick along a diagonal, whose cells meet only at corners (grid
     * A* does not cut such corners either). Stops when the visitor returns false.
     */
    private void segmentCells(double[] a, double[] b, RayTracer.CellVisitor visitor) {
        int[] last = {Integer.MIN_VALUE, 0};
        RayTracer.traverseClosed(a[0], a[1], b[0], b[1], (row, col) -> {
            int lastRow = last[0];
            int lastCol = last[1];
            last[0] = row;
            last[1] = col;
            if (lastRow != Integer.MIN_VALUE && lastRow != row && lastCol != col
                    && distances.distanceMeters(lastRow, col) == 0 && distances.distanceMeters(row, lastCol) == 0
                    && (!visitor.visit(lastRow, col) || !visitor.visit(row, lastCol))) {
                return false;
            }
            return visitor.visit(row, col);
        });
    }

    private boolean isFree(List<WorldPoint> polyline) {
        for (int i = 0; i < polyline.size(); i++) {
            WorldPoint p = polyline.get(i);
            WorldPoint q = polyline.get(Math.max(0, i - 1));
            if (!segmentFree(q.x(), q.y(), p.x(), p.y())) {
                return false;
            }
        }
        return true;
    }

    private double segmentClearance(double[] p, double[] q) {
        double[] a = grid(p[0], p[1]);
        double[] b = grid(q[0], q[1]);
        double[] least = {Double.POSITIVE_INFINITY};
        segmentCells(a, b, (row, col) -> {
            least[0] = Math.min(least[0], distances.distanceMeters(row, col));
            return true;
        });
        return least[0];
    }

    private double pointClearance(double[] p) {
        double[] a = grid(p[0], p[1]);
        return distances.distanceMeters((int) Math.floor(a[1]), (int) Math.floor(a[0]));
    }

    /** World point to grid units (columns, rows). */
    private double[] grid(double x, double y) {
        double[] g = geo.worldToGrid(new WorldPoint(x, y));
        g[0] /= res;
        g[1] /= res;
        return g;
    }

    private boolean inside(double[] g) {
        return g[0] >= 0 && g[1] >= 0 && g[0] < cols && g[1] < geo.rows();
    }

    private double[] centre(int cell) {
        WorldPoint c = geo.cellCenter(cell / cols, cell % cols);
        return new double[] {c.x(), c.y()};
    }
}
