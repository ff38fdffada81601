package io.envrep.geometry.internal;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.ConvexHull;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;

/** The O(n + m) edge merge against the test oracle {@link MinkowskiOracle}, the convex hull of all vertex sums. */
class ConvexMinkowskiSumTest {

    private static final GeometryFactory F = new GeometryFactory();

    /** A geometry's distinct vertices, counter-clockwise from the lowest-then-leftmost (the kernel's order). */
    static Coordinate[] canonical(Geometry g) {
        Coordinate[] cs = g instanceof Polygon ? ((Polygon) g).getExteriorRing().getCoordinates() : g.getCoordinates();
        List<Coordinate> list = new ArrayList<>(Arrays.asList(cs));
        if (list.size() > 1 && list.get(0).equals2D(list.get(list.size() - 1))) {
            list.remove(list.size() - 1);
        }
        if (g instanceof Polygon && !Orientation.isCCW(cs)) {
            Collections.reverse(list);
        }
        int lowest = 0;
        for (int i = 1; i < list.size(); i++) {
            Coordinate c = list.get(i);
            Coordinate l = list.get(lowest);
            if (c.y < l.y || (c.y == l.y && c.x < l.x)) {
                lowest = i;
            }
        }
        Collections.rotate(list, -lowest);
        return list.toArray(new Coordinate[0]);
    }

    /**
     * A convex input the hard way: the hull of random lattice points (so points, segments and collinear runs occur),
     * with collinear midpoints inserted on some edges, a repeated vertex, a random start and a random orientation,
     * and sometimes the closing repeat of the first vertex.
     */
    static Coordinate[] messyConvexCycle(Random random, int points, int range) {
        Coordinate[] pts = new Coordinate[points];
        for (int i = 0; i < points; i++) {
            pts[i] = new Coordinate(random.nextInt(2 * range + 1) - range, random.nextInt(2 * range + 1) - range);
        }
        Coordinate[] hull = canonical(new ConvexHull(pts, F).getConvexHull());
        List<Coordinate> cycle = new ArrayList<>();
        for (int i = 0; i < hull.length; i++) {
            Coordinate a = hull[i];
            Coordinate b = hull[(i + 1) % hull.length];
            cycle.add(a);
            if (random.nextInt(3) == 0) {
                cycle.add(a.copy());
            }
            if (hull.length > 1 && random.nextBoolean()) {
                // a collinear vertex on the edge (exact: lattice coordinates times 1/4)
                int t = 1 + random.nextInt(3);
                cycle.add(new Coordinate(a.x + (b.x - a.x) * t / 4, a.y + (b.y - a.y) * t / 4));
            }
        }
        Collections.rotate(cycle, random.nextInt(cycle.size()));
        if (random.nextBoolean()) {
            Collections.reverse(cycle);
        }
        if (random.nextBoolean()) {
            cycle.add(cycle.get(0).copy());
        }
        return cycle.toArray(new Coordinate[0]);
    }

    /**
     * On lattice inputs every sum and every turn test is exact, so the merge must give exactly the oracle's
     * vertices: same count (no collinear vertex left, parallel edges merged), same coordinates, same order; this
     * covers points, segments, collinear vertices, repeats and either orientation.
     */
    @Property(tries = 3000, seed = "20261213")
    void sum_onLatticeConvexSets_equalsHullOfSumsExactly(@ForAll long seed, @ForAll @IntRange(min = 1, max = 25) int n,
            @ForAll @IntRange(min = 1, max = 25) int m) {
        Random random = new Random(seed);
        int range = random.nextBoolean() ? 4 : 1000;
        Coordinate[] a = messyConvexCycle(random, n, range);
        Coordinate[] b = messyConvexCycle(random, m, range);
        Coordinate[] merged = ConvexMinkowskiSum.sum(a, b);
        Coordinate[] expected = canonical(MinkowskiOracle.hullOfSums(a, b));
        assertArrayEquals(expected, merged, () -> Arrays.toString(a) + " + " + Arrays.toString(b) + " = "
                + Arrays.toString(merged));
    }

    /**
     * Random convex polygons in general floating-point position, rotated by a random heading as the footprint is:
     * the merge is the oracle's set up to rounding (equal area, Hausdorff distance at rounding level), a valid
     * counter-clockwise polygon, with at most n + m vertices.
     */
    @Property(tries = 1000, seed = "5")
    void sum_onRotatedFloatConvexPolygons_matchesHullOfSums(@ForAll long seed,
            @ForAll @IntRange(min = 3, max = 60) int n, @ForAll @IntRange(min = 3, max = 60) int m) {
        Random random = new Random(seed);
        Coordinate[] a = rotated(ellipse(random, n, 2 + 40 * random.nextDouble()), random.nextDouble() * 7);
        Coordinate[] b = rotated(ellipse(random, m, 0.1 + random.nextDouble()), random.nextDouble() * 7);
        Coordinate[] merged = ConvexMinkowskiSum.sum(a, b);
        Coordinate[] ring = Arrays.copyOf(merged, merged.length + 1);
        ring[merged.length] = merged[0];
        Polygon sum = F.createPolygon(ring);
        Geometry oracle = MinkowskiOracle.hullOfSums(a, b);
        assertTrue(sum.isValid(), sum::toString);
        assertTrue(Orientation.isCCW(ring), "counter-clockwise");
        assertTrue(merged.length <= n + m, "at most n + m vertices, got " + merged.length);
        double scale = oracle.getEnvelopeInternal().getWidth() + oracle.getEnvelopeInternal().getHeight();
        assertEquals(oracle.getArea(), sum.getArea(), 1e-12 * scale * scale);
        assertTrue(DiscreteHausdorffDistance.distance(sum, oracle) <= 1e-12 * scale, "Hausdorff");
        assertTrue(sum.symDifference(oracle).getArea() <= 1e-10 * scale * scale, "same set");
    }

    /** Degenerate inputs: a point translates, a segment sweeps, parallel segments stay a segment. */
    @Test
    void sum_degenerateInputs_areAPointASegmentOrAPolygon() {
        Coordinate[] square = {new Coordinate(0, 0), new Coordinate(1, 0), new Coordinate(1, 1), new Coordinate(0, 1)};
        Coordinate[] point = {new Coordinate(5, 7)};
        assertArrayEquals(new Coordinate[] {new Coordinate(5, 7), new Coordinate(6, 7), new Coordinate(6, 8),
            new Coordinate(5, 8)}, ConvexMinkowskiSum.sum(point, square));
        assertArrayEquals(new Coordinate[] {new Coordinate(8, 10)}, ConvexMinkowskiSum.sum(point,
                new Coordinate[] {new Coordinate(3, 3), new Coordinate(3, 3)}));
        Coordinate[] diagonal = {new Coordinate(2, 2), new Coordinate(0, 0)};
        // square + diagonal segment: a hexagon (the square swept along the diagonal)
        assertArrayEquals(new Coordinate[] {new Coordinate(0, 0), new Coordinate(1, 0), new Coordinate(3, 2),
            new Coordinate(3, 3), new Coordinate(2, 3), new Coordinate(0, 1)}, ConvexMinkowskiSum.sum(square, diagonal));
        assertArrayEquals(new Coordinate[] {new Coordinate(-1, -1), new Coordinate(4, 4)},
                ConvexMinkowskiSum.sum(diagonal, new Coordinate[] {new Coordinate(-1, -1), new Coordinate(1, 1),
                    new Coordinate(2, 2)}));
        // two squares: parallel edges merge, 4 vertices, not 8
        assertArrayEquals(new Coordinate[] {new Coordinate(0, 0), new Coordinate(2, 0), new Coordinate(2, 2),
            new Coordinate(0, 2)}, ConvexMinkowskiSum.sum(square, square));
    }

    /**
     * A clockwise polygon of 70 000 vertices (a fine circle): the backward walk's index once overflowed an int from
     * about 46 000 vertices. Its sum with a point is the circle, counterclockwise, every vertex kept.
     */
    @Test
    void sum_largeClockwisePolygon_walksBackwardsWithoutOverflow() {
        int n = 70_000;
        Coordinate[] circle = new Coordinate[n];
        for (int i = 0; i < n; i++) {
            double a = -2 * Math.PI * i / n;
            circle[i] = new Coordinate(1000 * Math.cos(a), 1000 * Math.sin(a));
        }
        Coordinate[] sum = ConvexMinkowskiSum.sum(circle, new Coordinate[] {new Coordinate(0, 0)});
        assertTrue(sum.length > n / 2, "vertices kept: " + sum.length);
        double twiceArea = 0;
        for (int i = 0; i < sum.length; i++) {
            Coordinate p = sum[i];
            Coordinate q = sum[(i + 1) % sum.length];
            twiceArea += p.x * q.y - q.x * p.y;
        }
        assertEquals(2 * Math.PI * 1000 * 1000, twiceArea, 1.0, "counterclockwise, the circle's area");
    }

    /**
     * The linear convexity test agrees with the hull criterion (area of the convex hull equals the polygon's) on
     * random stars (mostly non-convex) and random convex polygons, in either orientation, rotated in floating point,
     * with collinear and repeated vertices.
     */
    @Property(tries = 2000, seed = "77")
    void isConvexRing_agreesWithTheHullAreaCriterion(@ForAll long seed, @ForAll @IntRange(min = 3, max = 12) int n) {
        Random random = new Random(seed);
        Coordinate[] ring;
        if (random.nextBoolean()) {
            ring = new Coordinate[n + 1];
            for (int i = 0; i < n; i++) {
                double a = 2 * Math.PI * (i + 0.9 * random.nextDouble()) / n;
                double r = 1 + (random.nextInt(4) == 0 ? 0 : random.nextDouble());
                ring[i] = new Coordinate(r * Math.cos(a), r * Math.sin(a));
            }
            ring[n] = ring[0];
        } else {
            Coordinate[] cycle = messyConvexCycle(random, 3 + n, 1000);
            if (cycle.length < 3 || MinkowskiOracle.hullOfSums(cycle, new Coordinate[] {new Coordinate()})
                    .getArea() == 0) {
                return;
            }
            Coordinate[] rotatedCycle = rotated(cycle, random.nextDouble() * 7);
            ring = Arrays.copyOf(rotatedCycle, rotatedCycle.length + 1);
            ring[rotatedCycle.length] = rotatedCycle[0];
            if (rotatedCycle[0].equals2D(rotatedCycle[rotatedCycle.length - 1])) {
                ring = rotatedCycle;
            }
        }
        if (random.nextBoolean()) {
            Collections.reverse(Arrays.asList(ring));
        }
        Polygon p = F.createPolygon(ring);
        boolean hullCriterion = Math.abs(p.convexHull().getArea() - p.getArea()) <= 1e-12 * Math.max(1,
                p.convexHull().getArea());
        assertEquals(hullCriterion, ConvexMinkowskiSum.isConvexRing(ring), p::toString);
    }

    /** A pentagram turns the same way at every vertex but winds twice: not convex. */
    @Test
    void isConvexRing_pentagram_isNotConvex() {
        Coordinate[] ring = new Coordinate[6];
        for (int i = 0; i < 5; i++) {
            double a = 2 * Math.PI * 2 * i / 5;
            ring[i] = new Coordinate(Math.cos(a), Math.sin(a));
        }
        ring[5] = ring[0];
        assertTrue(!ConvexMinkowskiSum.isConvexRing(ring));
        assertTrue(ConvexMinkowskiSum.isConvexRing(new Coordinate[] {new Coordinate(0, 0), new Coordinate(1, 0),
            new Coordinate(2, 0), new Coordinate(2, 1), new Coordinate(2, 1), new Coordinate(0, 0)}));
        assertTrue(!ConvexMinkowskiSum.isConvexRing(new Coordinate[] {new Coordinate(0, 0), new Coordinate(1, 0),
            new Coordinate(2, 0), new Coordinate(0, 0)}), "zero area");
    }

    private static Coordinate[] ellipse(Random random, int n, double radius) {
        double[] angles = new double[n];
        for (int i = 0; i < n; i++) {
            angles[i] = random.nextDouble() * 2 * Math.PI;
        }
        Arrays.sort(angles);
        double squash = 0.2 + 0.8 * random.nextDouble();
        double cx = random.nextGaussian() * 10;
        double cy = random.nextGaussian() * 10;
        Coordinate[] cs = new Coordinate[n];
        for (int i = 0; i < n; i++) {
            cs[i] = new Coordinate(cx + radius * Math.cos(angles[i]), cy + squash * radius * Math.sin(angles[i]));
        }
        // points on an ellipse are in convex position; drop the rare near-duplicates so the input is a polygon
        return canonical(new ConvexHull(cs, F).getConvexHull());
    }

    private static Coordinate[] rotated(Coordinate[] cs, double theta) {
        double cos = Math.cos(theta);
        double sin = Math.sin(theta);
        Coordinate[] out = new Coordinate[cs.length];
        for (int i = 0; i < cs.length; i++) {
            out[i] = new Coordinate(cos * cs[i].x - sin * cs[i].y, sin * cs[i].x + cos * cs[i].y);
        }
        return out;
    }
}
