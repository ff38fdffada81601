package io.envrep.geometry.segment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.Distance;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineSegment;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;

class SegmentDistancesTest {

    private static final GeometryFactory F = new GeometryFactory();

    /** The seed's point-to-segment distance agrees with JTS Distance.pointToSegment. */
    @Property(tries = 1000, seed = "20261213")
    void distance_agreesWithJts(@ForAll @DoubleRange(min = -10, max = 10) double px,
            @ForAll @DoubleRange(min = -10, max = 10) double py, @ForAll @DoubleRange(min = -10, max = 10) double ax,
            @ForAll @DoubleRange(min = -10, max = 10) double ay, @ForAll @DoubleRange(min = -10, max = 10) double bx,
            @ForAll @DoubleRange(min = -10, max = 10) double by) {
        Coordinate p = new Coordinate(px, py);
        Coordinate a = new Coordinate(ax, ay);
        Coordinate b = new Coordinate(bx, by);
        assertEquals(Distance.pointToSegment(p, a, b), SegmentDistances.distance(p, a, b), 1e-9);
        double t = SegmentDistances.projection(p, a, b);
        assertTrue(t >= 0 && t <= 1);
        if (!a.equals2D(b)) {
            // |signed line distance| never exceeds the segment distance
            assertTrue(Math.abs(SegmentDistances.signedLineDistance(p, a, b))
                    <= SegmentDistances.distance(p, a, b) + 1e-9);
        }
    }

    @Test
    void normal_pointsLeft_andSignedDistanceFollowsIt() {
        Coordinate a = new Coordinate(0, 0);
        Coordinate b = new Coordinate(2, 0);
        double[] n = SegmentDistances.unitNormal(a, b);
        assertEquals(0.0, n[0], 0);
        assertEquals(1.0, n[1], 0);
        assertEquals(3.0, SegmentDistances.signedLineDistance(new Coordinate(5, 3), a, b));
        assertEquals(-1.5, SegmentDistances.signedLineDistance(new Coordinate(-4, -1.5), a, b));
        assertEquals(1.0, SegmentDistances.projection(new Coordinate(5, 3), a, b));
        assertEquals(Math.hypot(3, 3), SegmentDistances.distance(new Coordinate(5, 3), a, b), 1e-12);
        assertEquals(new Coordinate(1, 0), SegmentDistances.closestPoint(new Coordinate(1, 7), a, b));
    }

    @Test
    void degenerateSegment_isAPoint() {
        Coordinate a = new Coordinate(1, 1);
        assertEquals(0.0, SegmentDistances.projection(new Coordinate(4, 5), a, a));
        assertEquals(5.0, SegmentDistances.distance(new Coordinate(4, 5), a, a));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SegmentDistances.unitNormal(a, a));
        assertTrue(e.getMessage().startsWith("a degenerate segment"), e.getMessage());
    }

    /** The indexed map answers like a brute force over every segment, and its sign like JTS containment. */
    @Test
    void geometricMap_onSeededRandomObstacles_equalsBruteForceAndJts() {
        Random random = new Random(20261213L);
        List<Geometry> parts = new ArrayList<>();
        for (int k = 0; k < 15; k++) {
            double cx = random.nextDouble() * 40;
            double cy = random.nextDouble() * 40;
            Polygon box = F.createPolygon(new Coordinate[] {new Coordinate(cx, cy), new Coordinate(cx + 2, cy),
                new Coordinate(cx + 2, cy + 1), new Coordinate(cx, cy + 1), new Coordinate(cx, cy)});
            parts.add(box);
            parts.add(F.createLineString(new Coordinate[] {new Coordinate(cx + 5, cy), new Coordinate(cx + 7,
                cy + 3), new Coordinate(cx + 9, cy + 1)}));
        }
        Geometry obstacles = F.buildGeometry(parts);
        GeometricMap map = GeometricMap.of(obstacles);
        assertEquals(15 * 4 + 15 * 2, map.segmentCount());
        List<LineSegment> all = new ArrayList<>();
        for (Geometry g : parts) {
            Coordinate[] cs = (g instanceof Polygon ? ((Polygon) g).getExteriorRing() : g).getCoordinates();
            for (int i = 0; i + 1 < cs.length; i++) {
                all.add(new LineSegment(cs[i], cs[i + 1]));
            }
        }
        List<Coordinate> points = new ArrayList<>();
        for (int k = 0; k < 2000; k++) {
            Coordinate p = new Coordinate(random.nextDouble() * 50 - 5, random.nextDouble() * 50 - 5);
            points.add(p);
            double best = Double.POSITIVE_INFINITY;
            for (LineSegment s : all) {
                best = Math.min(best, Distance.pointToSegment(p, s.p0, s.p1));
            }
            assertEquals(best, map.distance(p), 1e-9);
            boolean inside = false;
            for (Geometry g : parts) {
                inside |= g instanceof Polygon && g.contains(F.createPoint(p));
            }
            assertEquals(inside ? -best : best, map.signedDistance(p), 1e-9);
        }
        double[] residuals = map.residuals(points);
        assertEquals(map.distance(points.get(17)), residuals[17]);
    }

    /**
     * A box's distance to the map equals JTS's polygon distance (DistanceOp, 0 when the box overlaps or lies inside
     * an obstacle) on seeded random boxes round random polygons (one with a hole) and lines, boxes that touch,
     * straddle, lie inside or in the hole included.
     */
    @Test
    void geometricMap_boxDistance_equalsJtsDistance() {
        Random random = new Random(20261224L);
        List<Geometry> parts = new ArrayList<>();
        for (int k = 0; k < 12; k++) {
            double cx = random.nextDouble() * 30;
            double cy = random.nextDouble() * 30;
            double w = 0.5 + 3 * random.nextDouble();
            parts.add(F.createPolygon(new Coordinate[] {new Coordinate(cx, cy), new Coordinate(cx + w, cy + 0.3),
                new Coordinate(cx + 0.7 * w, cy + 2), new Coordinate(cx, cy)}));
            parts.add(F.createLineString(new Coordinate[] {new Coordinate(cx + 4, cy), new Coordinate(cx + 6,
                cy + 2 * random.nextDouble())}));
        }
        LinearRing shell = F.createLinearRing(new Coordinate[] {new Coordinate(40, 0), new Coordinate(50, 0),
            new Coordinate(50, 10), new Coordinate(40, 10), new Coordinate(40, 0)});
        LinearRing hole = F.createLinearRing(new Coordinate[] {new Coordinate(42, 2), new Coordinate(42, 8),
            new Coordinate(48, 8), new Coordinate(48, 2), new Coordinate(42, 2)});
        parts.add(F.createPolygon(shell, new LinearRing[] {hole}));
        Geometry obstacles = F.buildGeometry(parts);
        GeometricMap map = GeometricMap.of(obstacles);
        int zero = 0;
        for (int k = 0; k < 3000; k++) {
            double x = random.nextDouble() * 56 - 3;
            double y = random.nextDouble() * 36 - 3;
            // a quarter of the boxes have a corner on a vertex: touching counts as meeting
            if (k % 4 == 0) {
                Coordinate[] cs = parts.get(random.nextInt(parts.size())).getCoordinates();
                Coordinate v = cs[random.nextInt(cs.length)];
                x = v.x;
                y = v.y;
            }
            Envelope box = new Envelope(x, x + random.nextDouble() * 2, y, y + random.nextDouble() * 2);
            double expected = obstacles.distance(F.toGeometry(box));
            assertEquals(expected, map.distance(box), 1e-12, box.toString());
            zero += expected == 0 ? 1 : 0;
        }
        assertTrue(zero > 750 && zero < 2500, "boxes that meet an obstacle: " + zero);
        assertEquals(2.0, map.distance(new Envelope(44, 46, 4, 6)), 1e-12, "in the hole, 2 m from its sides");
        // a box corner exactly on an edge (orientation 0 in exact arithmetic) touches: 0, not the 2.3e-17 of a
        // floating-point segment distance
        GeometricMap triangle = GeometricMap.of(F.createPolygon(new Coordinate[] {new Coordinate(2.1, 0.1 * 3),
            new Coordinate(0.1 * 24, 0.1 * 27), new Coordinate(0, 0.1 * 23), new Coordinate(2.1, 0.1 * 3)}));
        assertEquals(0.0, triangle.distance(new Envelope(0.1 * 23, 2.6, 1.5, 0.1 * 19)));
        assertEquals(0.0, map.distance(new Envelope(49, 49.5, 9, 9.5)), "inside");
        assertThrows(IllegalArgumentException.class, () -> map.distance(new Envelope()));
    }

    /**
     * The seed's Problem 3 bound, where it holds: the grid SDF of the CENTER rasterisation differs from the exact SDF
     * by at most √2/2·Δ (discretisation) plus √2/2·Δ (the CENTER convention measures to cell centres), i.e. √2·Δ,
     * for cells whose nearest boundary point lies on an edge at least 3 cells from its corners. Near corners the
     * seed's Hausdorff argument fails (a wedge can hold no cell centre for a while: this test first found 0.142 m >
     * √2·0.1 m next to a corner), so there only the exact one-sided bound is asserted: outside the polygon the grid
     * distance, measured to occupied centres that all lie inside it, is never below the exact distance. The bounds
     * that do hold next to corners are the next two tests (and {@link GeometricMap#sampleSignedDistance}).
     */
    @Test
    void gridSdf_isWithinProblem3BoundOfTheExactSdf_awayFromCorners() {
        Random random = new Random(3L);
        double res = 0.1;
        io.envrep.core.grid.GridGeometry g = io.envrep.core.grid.GridGeometry.of(40, 40, res);
        int bounded = 0;
        for (int k = 0; k < 20; k++) {
            Coordinate[] pts = new Coordinate[8];
            for (int i = 0; i < 8; i++) {
                pts[i] = new Coordinate(1 + random.nextDouble() * 2, 1 + random.nextDouble() * 2);
            }
            Geometry hull = new org.locationtech.jts.algorithm.ConvexHull(pts, F).getConvexHull();
            if (!(hull instanceof Polygon) || hull.getArea() < 0.5) {
                continue;
            }
            GeometricMap map = GeometricMap.of(hull);
            double[] exact = map.sampleSignedDistance(g);
            io.envrep.core.grid.OccupancyGrid grid = io.envrep.geometry.raster.PolygonRasterizer.rasterize(hull, g);
            io.envrep.core.sdf.SignedDistanceField sdf = io.envrep.core.sdf.SignedDistanceField.compute(grid);
            for (int r = 0; r < 40; r++) {
                for (int c = 0; c < 40; c++) {
                    double gridValue = sdf.signedDistanceMeters(r, c);
                    double exactValue = exact[r * 40 + c];
                    if (!grid.isOccupied(r, c)) {
                        assertTrue(gridValue >= exactValue - 1e-9, "k " + k + " (" + r + ", " + c + ")");
                    }
                    io.envrep.core.grid.WorldPoint w = g.cellCenter(r, c);
                    Coordinate p = new Coordinate(w.x(), w.y());
                    LineSegment s = map.nearestSegment(p);
                    Coordinate q = SegmentDistances.closestPoint(p, s.p0, s.p1);
                    if (q.distance(s.p0) >= 3 * res && q.distance(s.p1) >= 3 * res) {
                        double diff = Math.abs(gridValue - exactValue);
                        assertTrue(diff <= Math.sqrt(2) * res + 1e-9, "k " + k + " (" + r + ", " + c + "): " + diff);
                        bounded++;
                    }
                }
            }
        }
        assertTrue(bounded > 5000, "cells checked against the bound: " + bounded);
    }

    /**
     * The bound that holds at every cell, corners included (the statement on
     * {@link GeometricMap#sampleSignedDistance}): with h_in (h_out) the largest distance from a boundary point to the
     * nearest occupied (free) cell centre, a free cell has 0 ≤ grid − exact ≤ h_in and an occupied cell
     * 0 ≤ exact − grid ≤ h_out. h is measured on boundary samples 0.01 m apart; distance to a point set is 1-Lipschitz,
     * so the true h exceeds the sampled one by at most half the spacing, which the assertion adds. Convex and
     * non-convex (star-shaped, with reflex corners) seeded random polygons, Δ = 0.1 m.
     */
    @Test
    void gridSdf_everywhere_isWithinTheBoundaryToCentresDistance() {
        Random random = new Random(11L);
        double res = 0.1;
        io.envrep.core.grid.GridGeometry g = io.envrep.core.grid.GridGeometry.of(40, 40, res);
        int checked = 0;
        for (int k = 0; k < 24; k++) {
            Geometry polygon = k % 2 == 0 ? randomHull(random) : star(random);
            if (polygon == null) {
                continue;
            }
            io.envrep.core.grid.OccupancyGrid grid = io.envrep.geometry.raster.PolygonRasterizer.rasterize(polygon, g);
            io.envrep.core.sdf.SignedDistanceField sdf = io.envrep.core.sdf.SignedDistanceField.compute(grid);
            double[] exact = GeometricMap.of(polygon).sampleSignedDistance(g);
            double spacing = 0.01;
            double hIn = sampledBoundaryToCentres(polygon, g, grid, true, spacing) + spacing / 2;
            double hOut = sampledBoundaryToCentres(polygon, g, grid, false, spacing) + spacing / 2;
            for (int r = 0; r < 40; r++) {
                for (int c = 0; c < 40; c++) {
                    double gridValue = sdf.signedDistanceMeters(r, c);
                    double exactValue = exact[r * 40 + c];
                    String where = "k " + k + " (" + r + ", " + c + ")";
                    if (grid.isOccupied(r, c)) {
                        assertTrue(exactValue - gridValue >= -1e-9, where);
                        assertTrue(exactValue - gridValue <= hOut + 1e-9, where + ": " + (exactValue - gridValue)
                                + " > h_out " + hOut);
                    } else {
                        assertTrue(gridValue - exactValue >= -1e-9, where);
                        assertTrue(gridValue - exactValue <= hIn + 1e-9, where + ": " + (gridValue - exactValue)
                                + " > h_in " + hIn);
                    }
                    checked++;
                }
            }
        }
        assertTrue(checked > 30_000, "cells checked: " + checked);
    }

    /**
     * Near a corner of angle α the worst case grows like 1/sin(α/2): on wedges (long-sided triangles) at 60 seeded
     * random positions and headings (measured worst / bound, in Δ: 3.41 / 4.78 at 20°, 1.93 / 2.55 at 45°,
     * 1.455 / 1.707 at 90°, 1.07 / 1.47 at 135°), every cell near the apex is within (√2/2)·Δ·(1 + 1/sin(α/2)) of the exact SDF
     * (the disc of radius √2/2·Δ tangent to both sides holds a cell centre), and at a right angle a pinned placement
     * exceeds √2·Δ, the bound that holds along edges: the Problem 3 argument alone does not reach the corners.
     */
    @Test
    void gridSdf_nearACornerOfAngleAlpha_isWithinTheWedgeBound_andExceedsTheEdgeBoundAtRightAngles() {
        Random random = new Random(90L);
        double res = 0.1;
        io.envrep.core.grid.GridGeometry g = io.envrep.core.grid.GridGeometry.of(48, 48, res);
        for (double degrees : new double[] {20, 45, 90, 135}) {
            double alpha = Math.toRadians(degrees);
            double bound = Math.sqrt(2) / 2 * res * (1 + 1 / Math.sin(alpha / 2));
            double worst = 0;
            for (int trial = 0; trial <= 60; trial++) {
                Coordinate apex = new Coordinate(2.4 + random.nextDouble() * res, 2.4 + random.nextDouble() * res);
                double theta = random.nextDouble() * 2 * Math.PI;
                if (trial == 60) {
                    // pinned: the worst of 1500 random right-angle placements found by a search (1.455 Δ)
                    apex = new Coordinate(2.4 + 0.035923654437162944 * res, 2.4 + 0.04489029342183237 * res);
                    theta = 5.456599816421757;
                }
                double side = 20;
                Polygon wedge = F.createPolygon(new Coordinate[] {apex,
                    new Coordinate(apex.x + side * Math.cos(theta), apex.y + side * Math.sin(theta)),
                    new Coordinate(apex.x + side * Math.cos(theta + alpha), apex.y + side * Math.sin(theta + alpha)),
                    apex});
                io.envrep.core.grid.OccupancyGrid grid = io.envrep.geometry.raster.PolygonRasterizer.rasterize(wedge,
                        g);
                io.envrep.core.sdf.SignedDistanceField sdf = io.envrep.core.sdf.SignedDistanceField.compute(grid);
                double[] exact = GeometricMap.of(wedge).sampleSignedDistance(g);
                for (int r = 0; r < 48; r++) {
                    for (int c = 0; c < 48; c++) {
                        io.envrep.core.grid.WorldPoint w = g.cellCenter(r, c);
                        // cells near the apex: the grid window clips the wedge's far part, not this neighbourhood
                        if (Math.hypot(w.x() - apex.x, w.y() - apex.y) > 1.2) {
                            continue;
                        }
                        double diff = Math.abs(sdf.signedDistanceMeters(r, c) - exact[r * 48 + c]);
                        assertTrue(diff <= bound + 1e-9, degrees + "° trial " + trial + ": " + diff + " > " + bound);
                        worst = Math.max(worst, diff);
                    }
                }
            }
            if (degrees == 90) {
                assertTrue(worst > Math.sqrt(2) * res, "right-angle worst " + worst);
            }
        }
    }

    private static Geometry randomHull(Random random) {
        Coordinate[] pts = new Coordinate[8];
        for (int i = 0; i < 8; i++) {
            pts[i] = new Coordinate(1 + random.nextDouble() * 2, 1 + random.nextDouble() * 2);
        }
        Geometry hull = new org.locationtech.jts.algorithm.ConvexHull(pts, F).getConvexHull();
        return hull instanceof Polygon && hull.getArea() >= 0.5 ? hull : null;
    }

    private static Geometry star(Random random) {
        int n = 5 + random.nextInt(10);
        Coordinate[] cs = new Coordinate[n + 1];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * (i + 0.8 * random.nextDouble()) / n;
            double r = 0.5 + 1.2 * random.nextDouble();
            cs[i] = new Coordinate(2 + r * Math.cos(a), 2 + r * Math.sin(a));
        }
        cs[n] = cs[0];
        return F.createPolygon(cs);
    }

    /** The largest distance from a boundary sample (spacing apart along every edge) to an occupied / free centre. */
    private static double sampledBoundaryToCentres(Geometry polygon, io.envrep.core.grid.GridGeometry g,
            io.envrep.core.grid.OccupancyGrid grid, boolean occupied, double spacing) {
        List<Coordinate> centres = new ArrayList<>();
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                if (grid.isOccupied(r, c) == occupied) {
                    io.envrep.core.grid.WorldPoint w = g.cellCenter(r, c);
                    centres.add(new Coordinate(w.x(), w.y()));
                }
            }
        }
        double worst = 0;
        Coordinate[] ring = ((Polygon) polygon).getExteriorRing().getCoordinates();
        for (int e = 0; e + 1 < ring.length; e++) {
            int steps = (int) Math.ceil(ring[e].distance(ring[e + 1]) / spacing);
            for (int t = 0; t <= steps; t++) {
                double f = (double) t / steps;
                Coordinate q = new Coordinate(ring[e].x + f * (ring[e + 1].x - ring[e].x),
                        ring[e].y + f * (ring[e + 1].y - ring[e].y));
                double best = Double.POSITIVE_INFINITY;
                for (Coordinate c : centres) {
                    best = Math.min(best, q.distance(c));
                }
                worst = Math.max(worst, best);
            }
        }
        return worst;
    }

    /** Overlapping polygons: distances are to the boundary of their union, not to the hidden inner edges. */
    @Test
    void geometricMap_overlappingPolygons_measureToTheUnionsBoundary() {
        Polygon a = F.createPolygon(new Coordinate[] {new Coordinate(0, 0), new Coordinate(4, 0), new Coordinate(4, 4),
            new Coordinate(0, 4), new Coordinate(0, 0)});
        Polygon b = F.createPolygon(new Coordinate[] {new Coordinate(2, 0), new Coordinate(6, 0), new Coordinate(6, 4),
            new Coordinate(2, 4), new Coordinate(2, 0)});
        GeometricMap map = GeometricMap.of(F.createMultiPolygon(new Polygon[] {a, b}));
        assertEquals(-2.0, map.signedDistance(new Coordinate(3.9, 2)), 1e-12);
        assertEquals(1.0, map.signedDistance(new Coordinate(7, 2)), 1e-12);
    }

    /** Invalid polygons that JTS cannot unite are refused as an IllegalArgumentException, not JTS's exception. */
    @Test
    void geometricMap_invalidPolygons_areRefusedAsIllegalArgument() throws Exception {
        Geometry bowTies = new org.locationtech.jts.io.WKTReader().read("MULTIPOLYGON (((0 0, 2 2, 2 0, 0 2, 0 0)), "
                + "((1 0, 3 2, 3 0, 1 2, 1 0)))");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> GeometricMap.of(bowTies));
        assertTrue(e.getMessage().startsWith("obstacles are not valid polygons (JTS: "), e.getMessage());
        // points at infinity, and distances that overflow, are refused too (JTS's search found nothing: an NPE)
        GeometricMap far = GeometricMap.of(F.createLineString(new Coordinate[] {new Coordinate(-1e308, 0),
            new Coordinate(1e308, 1e308)}));
        assertThrows(IllegalArgumentException.class, () -> far.distance(new Coordinate(Double.POSITIVE_INFINITY, 0)));
        assertThrows(IllegalArgumentException.class, () -> far.distance(new Coordinate(-1e308, 1e308)));
    }

    @Test
    void geometricMap_withoutSegments_isRefused() {
        assertThrows(IllegalArgumentException.class, () -> GeometricMap.of(F.createPolygon()));
        assertThrows(IllegalArgumentException.class, () -> GeometricMap.of(F.createPoint(new Coordinate(1, 1))));
    }
}
