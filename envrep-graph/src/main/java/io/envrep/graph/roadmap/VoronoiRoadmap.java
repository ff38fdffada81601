package io.envrep.graph.roadmap;

import io.envrep.core.distance.DistanceField;
import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.inflation.CollisionRule;
import io.envrep.core.inflation.DiscInflation;
import io.envrep.core.distance.UnknownCells;
import io.envrep.graph.topology.Place;
import io.envrep.graph.topology.TopologicalMap;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;

/**
 * A roadmap of a grid's free space for a disc robot (seed section 6): the pruned generalised Voronoi diagram of
 * the free configuration space, one cell thin and connected, as a {@link TopologicalMap} with places at junctions
 * and dead ends and connections that carry their polyline, length (the weight, metres) and minimum clearance.
 *
 * <p>How it is made, from the Euclidean distance field and feature transform of the grid (unknown cells count as
 * obstacles):
 * <ol>
 * <li>Free configuration space: the cells that stay free after conservative disc inflation by the radius
 * ({@code DiscInflation}, {@code sdf >= r + √2/2·Δ}), so that every point of a free cell is at least r from every
 * obstacle cell centre; passages narrower than the robot vanish here, and with them edges narrower than the
 * radius.</li>
 * <li>Medial cells (after Lau et al.'s Voronoi test on the feature transform): a free cell whose nearest obstacle
 * and the nearest obstacle of one of its 4-neighbours are seen from it at an angle of at least
 * {@link Options#minSeparationDegrees()} (180° in the middle of a corridor; the 90° branches into concave
 * corners are pruned by the default 120°).</li>
 * <li>Distance-ordered homotopic thinning of the free space, keeping medial cells that are end points: the
 * skeleton is one cell thin, has one connected piece per connected free region and a loop around every island,
 * and keeps its dead ends where they are medial.</li>
 * <li>Places: clusters of skeleton cells with other than two skeleton neighbours (each at its cell of largest
 * clearance); connections: the skeleton runs between them. Dead-end connections shorter than
 * {@link Options#minDeadEndMeters()} are dropped and places left with two connections merged into one.</li>
 * </ol>
 * O(n log n) for n cells. Every polyline point is the centre of a free configuration-space cell, and
 * consecutive points are 8-neighbours (or cells of one place's cluster).
 */
public final class VoronoiRoadmap {

    /**
     * Options of a roadmap.
     *
     * @param radiusMeters          the robot radius r in metres, finite and {@code >= 0}
     * @param minSeparationDegrees  the least angle, in degrees in (0, 180], at which a cell must see two nearest
     *                              obstacles to count as medial
     * @param minDeadEndMeters      dead-end connections shorter than this are pruned, {@code >= 0}
     */
    public record Options(double radiusMeters, double minSeparationDegrees, double minDeadEndMeters) {

        /**
         * Validates the options.
         *
         * @param radiusMeters the component of the same name
         * @param minSeparationDegrees the component of the same name
         * @param minDeadEndMeters the component of the same name
         * @throws IllegalArgumentException if a value is out of range or not finite
         */
        public Options {
            if (!(radiusMeters >= 0) || !Double.isFinite(radiusMeters)) {
                throw new IllegalArgumentException("radius must be finite and >= 0 m, got " + radiusMeters);
            }
            if (!(minSeparationDegrees > 0 && minSeparationDegrees <= 180)) {
                throw new IllegalArgumentException("minimum separation angle must be in (0, 180] degrees, got "
                        + minSeparationDegrees);
            }
            if (!(minDeadEndMeters >= 0) || !Double.isFinite(minDeadEndMeters)) {
                throw new IllegalArgumentException("minimum dead-end length must be finite and >= 0 m, got "
                        + minDeadEndMeters);
            }
        }

        /**
         * The defaults for a radius: medial at 120°, dead ends shorter than twice the radius pruned.
         *
         * @param radiusMeters the robot radius in metres
         * @return the options
         */
        public static Options ofRadius(double radiusMeters) {
            return new Options(radiusMeters, 120, 2 * radiusMeters);
        }
    }

    private final TopologicalMap map;
    private final OccupancyGrid freeSpace;
    private final int skeletonCells;
    private final Options options;

    private VoronoiRoadmap(TopologicalMap map, OccupancyGrid freeSpace, int skeletonCells, Options options) {
        this.map = map;
        this.freeSpace = freeSpace;
        this.skeletonCells = skeletonCells;
        this.options = options;
    }

    /**
     * Builds the roadmap of a grid.
     *
     * @param grid    the map; unknown cells count as obstacles
     * @param options radius and pruning
     * @return the roadmap (an empty map when no cell is free for the robot)
     */
    public static VoronoiRoadmap build(OccupancyGrid grid, Options options) {
        Objects.requireNonNull(grid, "grid");
        Objects.requireNonNull(options, "options");
        GridGeometry geo = grid.geometry();
        int rows = geo.rows();
        int cols = geo.cols();
        int n = geo.cellCount();
        OccupancyGrid free = DiscInflation.inflate(grid,
                new DiscInflation.Options(options.radiusMeters(), CollisionRule.OPEN, true), UnknownCells.OCCUPIED);
        DistanceField field = DistanceTransform.of(DistanceTransform.Options.DEFAULT).applyWithFeatures(grid);
        int[] squared = field.copyStoredValues();
        int[] feature = field.copyNearestObstacleIndices();
        byte[] fg = new byte[n];
        byte freeCode = (byte) CellState.FREE.code();
        byte[] codes = free.codesView();
        for (int i = 0; i < n; i++) {
            fg[i] = codes[i] == freeCode ? (byte) 1 : 0;
        }
        boolean[] anchor = medialCells(rows, cols, fg, feature, Math.cos(Math.toRadians(options.minSeparationDegrees())));
        Thinning.thin(rows, cols, fg, squared, anchor);
        int count = 0;
        for (byte b : fg) {
            count += b;
        }
        Skeleton skeleton = new Skeleton(geo, fg, squared);
        List<Skeleton.Edge> edges = skeleton.extract();
        skeleton.prune(edges, options.minDeadEndMeters());
        return new VoronoiRoadmap(skeleton.toMap(edges), free, count, options);
    }

    /** Medial cells: the nearest obstacles of the cell and of a 4-neighbour subtend at least the angle. */
    private static boolean[] medialCells(int rows, int cols, byte[] fg, int[] feature, double cosMax) {
        boolean[] anchor = new boolean[rows * cols];
        for (int r = 0; r < rows; r++) {
            for (int c = 0; c < cols; c++) {
                int i = r * cols + c;
                if (fg[i] == 0 || feature[i] < 0) {
                    continue;
                }
                int a = feature[i];
                double ax = a % cols - c;
                double ay = a / cols - r;
                for (int k = 0; k < 8 && !anchor[i]; k += 2) {
                    int nr = r + Thinning.DR[k];
                    int nc = c + Thinning.DC[k];
                    if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) {
                        continue;
                    }
                    int b = feature[nr * cols + nc];
                    if (b == a || b < 0) {
                        continue;
                    }
                    double bx = b % cols - c;
                    double by = b / cols - r;
                    double dot = ax * bx + ay * by;
                    anchor[i] = dot <= cosMax * Math.sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
                }
            }
        }
        return anchor;
    }

    /**
     * The roadmap: undirected, place ids 0.. in row-major order of their cells, connection weight = length.
     *
     * @return the topological map
     */
    public TopologicalMap map() {
        return map;
    }

    /**
     * The free configuration space the roadmap lies in: the grid after conservative inflation by the radius
     * (FREE cells are where the robot's centre may be).
     *
     * @return the inflated grid
     */
    public OccupancyGrid freeSpace() {
        return freeSpace;
    }

    /**
     * How many cells the thinned skeleton has (before the graph's dead ends were pruned).
     *
     * @return the skeleton size
     */
    public int skeletonCells() {
        return skeletonCells;
    }

    /**
     * The options the roadmap was built with.
     *
     * @return the options
     */
    public Options options() {
        return options;
    }

    /** The skeleton as a graph of cell clusters and cell runs, before it becomes a TopologicalMap. */
    private static final class Skeleton {
        private final GridGeometry geo;
        private final int rows;
        private final int cols;
        private final byte[] skel;
        private final int[] squared;
        private final int[] cluster;
        private final List<int[]> clusters = new ArrayList<>();
        private final List<Integer> representative = new ArrayList<>();
        private final List<Boolean> connected = new ArrayList<>();

        /** A run of cells between two clusters (their representatives included at both ends). */
        static final class Edge {
            int a;
            int b;
            int[] cells;
            boolean removed;

            Edge(int a, int b, int[] cells) {
                this.a = a;
                this.b = b;
                this.cells = cells;
            }
        }

        private Edge edge(int a, int b, int[] cells) {
            connected.set(a, true);
            connected.set(b, true);
            return new Edge(a, b, cells);
        }

        Skeleton(GridGeometry geo, byte[] skel, int[] squared) {
            this.geo = geo;
            this.rows = geo.rows();
            this.cols = geo.cols();
            this.skel = skel;
            this.squared = squared;
            this.cluster = new int[skel.length];
            Arrays.fill(cluster, -1);
        }

        List<Edge> extract() {
            int n = skel.length;
            for (int i = 0; i < n; i++) {
                if (skel[i] != 0 && cluster[i] < 0 && Integer.bitCount(Thinning.mask(rows, cols, skel, i)) != 2) {
                    newCluster(i, true);
                }
            }
            boolean[] visited = new boolean[n];
            List<Edge> edges = new ArrayList<>();
            for (int k = 0; k < clusters.size(); k++) {
                traceFrom(k, visited, edges);
            }
            // what is left are loops without junctions (an island in a ring-shaped free region)
            for (int i = 0; i < n; i++) {
                if (skel[i] != 0 && cluster[i] < 0 && !visited[i]) {
                    traceFrom(newCluster(i, false), visited, edges);
                }
            }
            return edges;
        }

        private int newCluster(int seed, boolean byDegree) {
            int k = clusters.size();
            List<Integer> members = new ArrayList<>();
            ArrayDeque<Integer> queue = new ArrayDeque<>();
            cluster[seed] = k;
            queue.add(seed);
            while (!queue.isEmpty()) {
                int p = queue.poll();
                members.add(p);
                if (!byDegree) {
                    continue;
                }
                forNeighbours(p, q -> {
                    if (cluster[q] < 0 && Integer.bitCount(Thinning.mask(rows, cols, skel, q)) != 2) {
                        cluster[q] = k;
                        queue.add(q);
                    }
                });
            }
            int[] cells = members.stream().mapToInt(Integer::intValue).sorted().toArray();
            int best = cells[0];
            for (int c : cells) {
                if (squared[c] > squared[best]) {
                    best = c;
                }
            }
            clusters.add(cells);
            representative.add(best);
            connected.add(false);
            return k;
        }

        private void traceFrom(int k, boolean[] visited, List<Edge> edges) {
            for (int x : clusters.get(k)) {
                int r = x / cols;
                int c = x - r * cols;
                for (int d = 0; d < 8; d++) {
                    int nr = r + Thinning.DR[d];
                    int nc = c + Thinning.DC[d];
                    if (nr < 0 || nc < 0 || nr >= rows || nc >= cols) {
                        continue;
                    }
                    int y = nr * cols + nc;
                    if (skel[y] == 0 || cluster[y] >= 0 || visited[y]) {
                        continue;
                    }
                    List<Integer> run = new ArrayList<>();
                    int prev = x;
                    int cur = y;
                    while (cluster[cur] < 0) {
                        visited[cur] = true;
                        run.add(cur);
                        int next = otherNeighbour(cur, prev);
                        if (next < 0) {
                            break;
                        }
                        prev = cur;
                        cur = next;
                        if (visited[cur] && cluster[cur] < 0) {
                            break;
                        }
                    }
                    int end = cluster[cur] >= 0 ? cluster[cur] : k;
                    if (end == k && run.size() < 3) {
                        continue; // a kink at the cluster's edge, not a loop round an island
                    }
                    List<Integer> cells = new ArrayList<>(pathInCluster(k, representative.get(k), x));
                    cells.addAll(run);
                    if (cluster[cur] >= 0) {
                        List<Integer> tail = pathInCluster(end, representative.get(end), cur);
                        for (int i = tail.size() - 1; i >= 0; i--) {
                            cells.add(tail.get(i));
                        }
                    }
                    int[] array = cells.stream().mapToInt(Integer::intValue).toArray();
                    if (end == k) {
                        splitLoop(k, array, edges); // a loop round an island back to its own place
                    } else {
                        edges.add(edge(k, end, array));
                    }
                }
            }
        }

        /** The skeleton neighbour of a two-neighbour cell other than prev, or -1. */
        private int otherNeighbour(int cur, int prev) {
            int r = cur / cols;
            int c = cur - r * cols;
            for (int d = 0; d < 8; d++) {
                int nr = r + Thinning.DR[d];
                int nc = c + Thinning.DC[d];
                if (nr >= 0 && nc >= 0 && nr < rows && nc < cols) {
                    int q = nr * cols + nc;
                    if (skel[q] != 0 && q != prev) {
                        return q;
                    }
                }
            }
            return -1;
        }

        /** Cells from a cluster's representative to one of its cells, through the cluster (breadth first). */
        private List<Integer> pathInCluster(int k, int from, int to) {
            if (from == to) {
                return List.of(from);
            }
            java.util.Map<Integer, Integer> parent = new java.util.HashMap<>();
            ArrayDeque<Integer> queue = new ArrayDeque<>();
            parent.put(from, from);
            queue.add(from);
            while (!queue.isEmpty() && !parent.containsKey(to)) {
                int p = queue.poll();
                forNeighbours(p, q -> {
                    if (cluster[q] == k && !parent.containsKey(q)) {
                        parent.put(q, p);
                        queue.add(q);
                    }
                });
            }
            List<Integer> path = new ArrayList<>();
            for (int v = to; v != from; v = parent.get(v)) {
                path.add(v);
            }
            path.add(from);
            java.util.Collections.reverse(path);
            return path;
        }

        /**
         * Splits a loop (both ends at place k) into two connections through a new place at the run cell nearest its
         * middle: not at a cell of a cluster (the loop's cells begin with a path through cluster k, and taking one
         * of those out of k would cut the paths through k that later loops are traced along).
         */
        private void splitLoop(int k, int[] cells, List<Edge> edges) {
            int mid = cells.length / 2;
            for (int off = 0; off < cells.length; off++) {
                if (mid + off < cells.length - 1 && cluster[cells[mid + off]] < 0) {
                    mid += off;
                    break;
                }
                if (mid - off > 0 && cluster[cells[mid - off]] < 0) {
                    mid -= off;
                    break;
                }
            }
            int m = newCluster(cells[mid], false);
            edges.add(edge(k, m, Arrays.copyOfRange(cells, 0, mid + 1)));
            edges.add(edge(m, k, Arrays.copyOfRange(cells, mid, cells.length)));
        }

        private void forNeighbours(int p, java.util.function.IntConsumer action) {
            int r = p / cols;
            int c = p - r * cols;
            for (int d = 0; d < 8; d++) {
                int nr = r + Thinning.DR[d];
                int nc = c + Thinning.DC[d];
                if (nr >= 0 && nc >= 0 && nr < rows && nc < cols && skel[nr * cols + nc] != 0) {
                    action.accept(nr * cols + nc);
                }
            }
        }

        double length(int[] cells) {
            double res = geo.resolution();
            double length = 0;
            for (int i = 1; i < cells.length; i++) {
                int dr = Math.abs(cells[i] / cols - cells[i - 1] / cols);
                int dc = Math.abs(cells[i] % cols - cells[i - 1] % cols);
                length += Math.hypot(dr, dc) * res;
            }
            return length;
        }

        /**
         * Drops dead ends shorter than the limit that hang from a junction, and merges places left with two
         * connections into one connection, until nothing changes: a work list over places with per-place
         * incidence lists, O(places + connections) apart from the polyline copies of the merges.
         */
        void prune(List<Edge> edges, double minDeadEnd) {
            List<List<Edge>> incident = new ArrayList<>();
            for (int k = 0; k < clusters.size(); k++) {
                incident.add(new ArrayList<>());
            }
            for (Edge e : edges) {
                incident.get(e.a).add(e);
                incident.get(e.b).add(e);
            }
            ArrayDeque<Integer> work = new ArrayDeque<>();
            for (int k = 0; k < clusters.size(); k++) {
                work.add(k);
            }
            while (!work.isEmpty()) {
                int k = work.poll();
                List<Edge> live = live(incident, k);
                if (live.size() == 1) {
                    Edge e = live.get(0);
                    int other = e.a == k ? e.b : e.a;
                    if (live(incident, other).size() >= 3 && length(e.cells) < minDeadEnd) {
                        e.removed = true;
                        work.add(other);
                    }
                } else if (live.size() == 2) {
                    Edge first = live.get(0);
                    Edge second = live.get(1);
                    int from = first.b == k ? first.a : first.b;
                    int to = second.a == k ? second.b : second.a;
                    if (from == to) {
                        continue; // merging would make a loop at one place: keep this place
                    }
                    int[] p = first.b == k ? first.cells : reversed(first.cells);
                    int[] q = second.a == k ? second.cells : reversed(second.cells);
                    int[] joined = Arrays.copyOf(p, p.length + q.length - 1);
                    System.arraycopy(q, 1, joined, p.length, q.length - 1);
                    first.removed = true;
                    second.removed = true;
                    Edge merged = edge(from, to, joined);
                    edges.add(merged);
                    incident.get(from).add(merged);
                    incident.get(to).add(merged);
                    work.add(from);
                    work.add(to);
                }
            }
            edges.removeIf(e -> e.removed);
        }

        /** The live connections of place k (the removed ones are dropped from its list). */
        private static List<Edge> live(List<List<Edge>> incident, int k) {
            List<Edge> list = incident.get(k);
            list.removeIf(e -> e.removed);
            return list;
        }

        private int[] degrees(List<Edge> edges) {
            int[] degree = new int[clusters.size()];
            for (Edge e : edges) {
                degree[e.a]++;
                degree[e.b]++;
            }
            return degree;
        }

        private static int[] reversed(int[] cells) {
            int[] r = new int[cells.length];
            for (int i = 0; i < cells.length; i++) {
                r[i] = cells[cells.length - 1 - i];
            }
            return r;
        }

        TopologicalMap toMap(List<Edge> edges) {
            int[] degree = degrees(edges);
            Integer[] order = new Integer[clusters.size()];
            for (int k = 0; k < order.length; k++) {
                order[k] = k;
            }
            Arrays.sort(order, (x, y) -> Integer.compare(representative.get(x), representative.get(y)));
            long[] id = new long[clusters.size()];
            Arrays.fill(id, -1);
            TopologicalMap.Builder b = TopologicalMap.undirected();
            double res = geo.resolution();
            long next = 0;
            for (int k : order) {
                // keep places with connections, and lone places (a free region whose skeleton has no run)
                if (degree[k] > 0 || !connected.get(k)) {
                    int rep = representative.get(k);
                    id[k] = next++;
                    b.add(new Place(id[k], "", centre(rep), clearance(squared[rep], res)));
                }
            }
            for (Edge e : edges) {
                List<WorldPoint> via = new ArrayList<>(e.cells.length);
                int least = Integer.MAX_VALUE;
                for (int c : e.cells) {
                    via.add(centre(c));
                    least = Math.min(least, squared[c]);
                }
                b.connect(id[e.a], id[e.b], length(e.cells), via, clearance(least, res));
            }
            return b.build();
        }

        private static double clearance(int squaredCells, double res) {
            return squaredCells == Integer.MAX_VALUE ? Double.POSITIVE_INFINITY : Math.sqrt(squaredCells) * res;
        }

        private WorldPoint centre(int cell) {
            return geo.cellCenter(cell / cols, cell % cols);
        }
    }
}
