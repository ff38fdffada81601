package io.envrep.geometry.cspace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.geometry.internal.MinkowskiOracle;
import java.util.Random;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;

class ConfigurationSpaceTest {

    private static final GeometryFactory F = new GeometryFactory();

    private static Polygon star(Random random, double cx, double cy, double radius) {
        int n = 5 + random.nextInt(8);
        Coordinate[] cs = new Coordinate[n + 1];
        for (int i = 0; i < n; i++) {
            double a = 2 * Math.PI * i / n;
            double r = radius * (0.3 + 0.7 * random.nextDouble());
            cs[i] = new Coordinate(cx + r * Math.cos(a), cy + r * Math.sin(a));
        }
        cs[n] = cs[0];
        return F.createPolygon(cs);
    }

    /**
     * The seed's theorem: p is in O ⊕ (−R_θ) iff the footprint placed at p (rotated by θ) intersects O; for a convex
     * box and a non-convex L footprint, convex and star-shaped obstacles, on seeded random cases.
     */
    @Test
    void footprint_pointInCspaceIffPlacedFootprintHitsObstacles() {
        Random random = new Random(20261213L);
        Polygon box = F.createPolygon(new Coordinate[] {new Coordinate(-0.4, -0.25), new Coordinate(0.6, -0.25),
            new Coordinate(0.6, 0.25), new Coordinate(-0.4, 0.25), new Coordinate(-0.4, -0.25)});
        Polygon ell = F.createPolygon(new Coordinate[] {new Coordinate(0, 0), new Coordinate(1, 0),
            new Coordinate(1, 0.3), new Coordinate(0.3, 0.3), new Coordinate(0.3, 0.8), new Coordinate(0, 0.8),
            new Coordinate(0, 0)});
        int checked = 0;
        for (int k = 0; k < 12; k++) {
            Geometry obstacles = F.createMultiPolygon(new Polygon[] {star(random, 2, 2, 1.2), star(random, 5, 1, 0.8),
                (Polygon) star(random, 3, 5, 1.0).convexHull()});
            Polygon foot = k % 2 == 0 ? box : ell;
            double heading = random.nextDouble() * 2 * Math.PI;
            Geometry cspace = ConfigurationSpace.footprint(obstacles, foot, heading);
            for (int i = 0; i < 300; i++) {
                Coordinate p = new Coordinate(random.nextDouble() * 8 - 1, random.nextDouble() * 8 - 1);
                Point pt = F.createPoint(p);
                if (cspace.getBoundary().distance(pt) < 1e-6) {
                    continue;
                }
                AffineTransformation place = AffineTransformation.rotationInstance(heading).translate(p.x, p.y);
                boolean hits = place.transform(foot).intersects(obstacles);
                assertEquals(hits, cspace.covers(pt), "case " + k + " at " + p);
                checked++;
            }
        }
        assertTrue(checked > 3000);
    }

    @Test
    void disc_isConservative_andTight() {
        Random random = new Random(7L);
        Geometry obstacles = star(random, 0, 0, 2);
        double r = 0.5;
        Geometry cspace = ConfigurationSpace.disc(obstacles, r);
        double outer = r / Math.cos(3 * Math.PI / 128);
        for (int i = 0; i < 5000; i++) {
            Point p = F.createPoint(new Coordinate(random.nextDouble() * 7 - 3.5, random.nextDouble() * 7 - 3.5));
            double d = obstacles.distance(p);
            if (d <= r) {
                assertTrue(cspace.covers(p), "a colliding position is never free: d = " + d);
            } else if (d > outer + 1e-9) {
                assertTrue(!cspace.covers(p), "no more than the circumscribed margin: d = " + d);
            }
        }
        assertThrows(IllegalArgumentException.class, () -> ConfigurationSpace.disc(obstacles, -1));
        assertTrue(ConfigurationSpace.disc(obstacles, 0).equalsExact(obstacles), "radius 0 keeps the obstacles");
    }

    /**
     * Convex obstacle, convex footprint, any heading: the O(n + m) merge gives the same set as the test oracle, the
     * convex hull of every sum of an obstacle vertex and a vertex of −R_θ (rotated by θ, then reflected).
     */
    @Property(tries = 300, seed = "42")
    void footprint_convexConvex_equalsHullOfVertexSums(@ForAll long seed,
            @ForAll @DoubleRange(min = -10, max = 10) double heading) {
        Random random = new Random(seed);
        Polygon obstacle = (Polygon) star(random, random.nextGaussian() * 5, random.nextGaussian() * 5, 2).convexHull();
        Polygon foot = (Polygon) star(random, random.nextGaussian() * 0.3, random.nextGaussian() * 0.3, 0.6)
                .convexHull();
        Geometry cspace = ConfigurationSpace.footprint(obstacle, foot, heading);
        Coordinate[] fc = foot.getCoordinates();
        Coordinate[] minusR = new Coordinate[fc.length];
        for (int i = 0; i < fc.length; i++) {
            minusR[i] = new Coordinate(-(Math.cos(heading) * fc[i].x - Math.sin(heading) * fc[i].y),
                    -(Math.sin(heading) * fc[i].x + Math.cos(heading) * fc[i].y));
        }
        Geometry oracle = MinkowskiOracle.hullOfSums(obstacle.getCoordinates(),
                minusR);
        assertTrue(cspace instanceof Polygon && cspace.isValid(), cspace::toString);
        assertEquals(oracle.getArea(), cspace.getArea(), 1e-9);
        assertTrue(cspace.symDifference(oracle).getArea() <= 1e-9, "same set");
        assertTrue(cspace.getNumPoints() - 1 <= obstacle.getNumPoints() - 1 + foot.getNumPoints() - 1,
                "at most n + m vertices");
    }
}
