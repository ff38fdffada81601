package io.envrep.geometry.raster;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.index.strtree.STRtree;

/**
 * Whether closed convex quadrilaterals (a grid's cell squares) lie in the union U of valid polygons, mostly without
 * computing U: a square is covered iff no point of U's boundary lies in the open square and its centre is interior
 * to U (a valid polygon has exterior points next to each boundary point; without a boundary point the open square
 * lies in one component, and the closed square in its closure). So: if a polygon with no edge meeting the open
 * square contains the centre, the square is covered; if only one polygon's edges meet it (and no other contains
 * the centre), or polygons whose envelopes do not touch, it is not; only when edges of several polygons of one
 * group (polygons joined by chains of touching envelopes) meet it is the group's union computed, once, and its
 * parts, whose interiors are disjoint, asked the same way.
 *
 * <p>Edges are tested against the open square with JTS's robust orientation predicate ({@code Orientation.index},
 * double-double arithmetic), so the answer is that of the input polygons, corners lying exactly on edges included,
 * except where the union is asked: its new vertices (the intersections of edges) are rounded to doubles, so a
 * corner lying exactly on an edge there can be judged either way, as by JTS's {@code covers} against the union.
 *
 * <p>DESIGN NOTE: this replaced JTS {@code covers} against the prepared union of all polygons for every square
 * near the boundary (a full relate whenever the boundary touched a square, plus the union itself):
 * {@code GeometryBenchmark.rasterizeAll} (10 stars of 1000 vertices, 1000 x 1000 cells) 204-209 against
 * 544-598 ms, alternating single forks on a 2-core AMD EPYC VM; the same edge test against the whole union
 * always computed: 320-363 ms.
 */
final class SquareCover {

    private record Edge(int polygon, Coordinate a, Coordinate b) {
    }

    private final List<Polygon> polygons;
    private final boolean disjoint;
    private final STRtree edges = new STRtree();
    private final STRtree areas = new STRtree();
    private final IndexedPointInAreaLocator[] locators;
    /** Per polygon, its group: the polygons joined by chains of touching envelopes (only these can overlap). */
    private final int[] group;
    private final Map<Integer, SquareCover> unions = new HashMap<>();

    /**
     * A cover test for the union of polygons.
     *
     * @param polygons valid polygons
     * @param disjoint whether their interiors are disjoint (the parts of a union): then U's boundary is theirs
     */
    SquareCover(List<Polygon> polygons, boolean disjoint) {
        this.polygons = polygons;
        this.disjoint = disjoint;
        this.locators = new IndexedPointInAreaLocator[polygons.size()];
        this.group = new int[polygons.size()];
        for (int p = 0; p < polygons.size(); p++) {
            Polygon polygon = polygons.get(p);
            locators[p] = new IndexedPointInAreaLocator(polygon);
            areas.insert(polygon.getEnvelopeInternal(), p);
            for (int h = -1; h < polygon.getNumInteriorRing(); h++) {
                Coordinate[] ring = (h < 0 ? polygon.getExteriorRing() : polygon.getInteriorRingN(h)).getCoordinates();
                for (int k = 0; k + 1 < ring.length; k++) {
                    edges.insert(new Envelope(ring[k], ring[k + 1]), new Edge(p, ring[k], ring[k + 1]));
                }
            }
        }
        // the groups, by union-find over pairs of touching envelopes
        for (int p = 0; p < group.length; p++) {
            group[p] = p;
        }
        for (int p = 0; p < group.length; p++) {
            int self = p;
            areas.query(polygons.get(p).getEnvelopeInternal(), item -> {
                int a = root(self);
                int b = root((Integer) item);
                group[Math.max(a, b)] = Math.min(a, b);
            });
        }
        for (int p = 0; p < group.length; p++) {
            group[p] = root(p);
        }
    }

    private int root(int p) {
        int r = p;
        while (group[r] != r) {
            r = group[r];
        }
        return r;
    }

    /**
     * Whether the closed square lies in the union.
     *
     * @param q      its four corners, counterclockwise
     * @param centre a point of the open square
     * @return true if covered
     */
    boolean covers(Coordinate[] q, Coordinate centre) {
        Envelope box = new Envelope(q[0], q[2]);
        box.expandToInclude(q[1]);
        box.expandToInclude(q[3]);
        TreeSet<Integer> meeting = new TreeSet<>();
        edges.query(box, item -> {
            Edge e = (Edge) item;
            if (!meeting.contains(e.polygon()) && meetsOpen(q, e.a(), e.b())) {
                meeting.add(e.polygon());
            }
        });
        boolean[] holds = new boolean[1];
        areas.query(new Envelope(centre), item -> {
            int p = (Integer) item;
            holds[0] |= !holds[0] && !meeting.contains(p) && locators[p].locate(centre) == Location.INTERIOR;
        });
        int first = meeting.isEmpty() ? -1 : group[meeting.first()];
        boolean oneGroup = meeting.stream().allMatch(p -> group[p] == first);
        if (holds[0] || meeting.size() < 2 || disjoint || !oneGroup) {
            // one polygon's boundary in the open square with no other polygon over it, or boundaries of polygons
            // whose interiors are disjoint: exterior points in it
            return holds[0];
        }
        // edges of several polygons of one group: U's boundary there is that of the group's union, whose parts
        // have disjoint interiors
        SquareCover union = unions.computeIfAbsent(first, g -> {
            List<Geometry> parts = new ArrayList<>();
            for (int p = 0; p < polygons.size(); p++) {
                if (group[p] == g) {
                    parts.add(polygons.get(p));
                }
            }
            Geometry u = io.envrep.geometry.internal.Unions.union(parts, "polygons");
            List<Polygon> pieces = new ArrayList<>();
            for (int p = 0; p < u.getNumGeometries(); p++) {
                pieces.add((Polygon) u.getGeometryN(p));
            }
            return new SquareCover(pieces, true);
        });
        return union.covers(q, centre);
    }

    /**
     * Whether segment ab meets the open convex quadrilateral q (counterclockwise): by separating axes, they are
     * disjoint iff both ends lie on or outside the line of an edge of q, or all of q's corners lie on one closed
     * side of ab's line.
     */
    static boolean meetsOpen(Coordinate[] q, Coordinate a, Coordinate b) {
        for (int k = 0; k < 4; k++) {
            Coordinate p0 = q[k];
            Coordinate p1 = q[(k + 1) & 3];
            if (Orientation.index(p0, p1, a) <= 0 && Orientation.index(p0, p1, b) <= 0) {
                return false;
            }
        }
        boolean left = false;
        boolean right = false;
        for (Coordinate corner : q) {
            int side = Orientation.index(a, b, corner);
            left |= side > 0;
            right |= side < 0;
        }
        return left && right;
    }
}
