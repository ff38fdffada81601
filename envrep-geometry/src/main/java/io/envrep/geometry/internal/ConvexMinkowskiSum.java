package io.envrep.geometry.internal;

import java.util.Arrays;
import org.locationtech.jts.algorithm.CGAlgorithmsDD;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.Coordinate;

/**
 * The Minkowski sum of two convex point sets given as vertex cycles, by the linear merge of their edge directions
 * (de Berg, Cheong, van Kreveld, Overmars, <em>Computational Geometry</em>, 3rd ed., section 13.3): both cycles are
 * put in counter-clockwise order starting at their lowest-then-leftmost vertex, so their edge directions are sorted
 * by angle in [0, 2π); merging the two sorted edge lists walks the boundary of the sum. O(n + m), no sort.
 *
 * <p>Each input is first reduced to its strictly convex vertices in one linear pass: repeated points and collinear
 * vertices are dropped (JTS {@link Orientation#index}, which is exact), a clockwise cycle is reversed, and a
 * vertex that turns the wrong way by a rounding error (an almost-convex input, e.g. a convex polygon rotated in
 * floating point) is removed as Graham's scan would. The turn tests are exact; the output vertices are the
 * floating-point sums {@code p + q} of input vertices, exactly as in the convex hull of all vertex sums.
 *
 * <p>Degenerate inputs: a set of one distinct point is a point, of collinear points a segment (its two extreme
 * points); the merge handles both (a segment is the 2-cycle of its end points). The result has 1 vertex (point +
 * point), 2 (parallel segments, or a point and a segment) or at least 3 (a convex polygon, CCW, no collinear
 * vertices when the inputs' edge directions are not nearly parallel).
 *
 * <p>Precondition, not checked: each input is convex (its vertices, in the given cyclic order, are in convex
 * position up to rounding). A non-convex input gives a wrong result.
 */
public final class ConvexMinkowskiSum {

    private ConvexMinkowskiSum() {
    }

    /**
     * The vertices of {@code A ⊕ B}, counter-clockwise from the lowest-then-leftmost, as an open cycle (the first
     * vertex is not repeated).
     *
     * @param a the vertices of a convex set in cyclic order (either orientation; a closing repeat of the first
     *          vertex is allowed); not modified; at least one vertex
     * @param b the same for the second set
     * @return the sum's vertices, 1, 2 or at least 3 of them
     */
    public static Coordinate[] sum(Coordinate[] a, Coordinate[] b) {
        Coordinate[] p = strictlyConvexCycle(a);
        Coordinate[] q = strictlyConvexCycle(b);
        int n = p.length;
        int m = q.length;
        if (n == 1 || m == 1) {
            Coordinate[] one = n == 1 ? q : p;
            Coordinate by = n == 1 ? p[0] : q[0];
            Coordinate[] out = new Coordinate[one.length];
            for (int i = 0; i < out.length; i++) {
                out[i] = new Coordinate(one[i].x + by.x, one[i].y + by.y);
            }
            return out;
        }
        Coordinate[] out = new Coordinate[n + m];
        int k = 0;
        int i = 0;
        int j = 0;
        // Edge i of p runs from p[i] to p[i + 1 mod n]; i == n means every edge of p has been used. Exhausting one
        // side is tested explicitly, so rounding in the turn test can never stall the loop.
        while (i < n || j < m) {
            out[k++] = new Coordinate(p[i % n].x + q[j % m].x, p[i % n].y + q[j % m].y);
            int turn;
            if (i == n) {
                turn = -1;
            } else if (j == m) {
                turn = 1;
            } else {
                turn = crossSign(p[i], p[(i + 1) % n], q[j], q[(j + 1) % m]);
            }
            if (turn >= 0) {
                i++;
            }
            if (turn <= 0) {
                j++;
            }
        }
        return Arrays.copyOf(out, k);
    }

    /**
     * Whether a closed ring bounds a convex polygon, in O(n) (no hull): after dropping repeated points, every turn
     * is to the side of the ring's orientation or straight (exact orientation tests), and the boundary winds once
     * around the interior (the sign of the edges' y steps changes exactly twice, which rules out a star that turns
     * the same way throughout). A turn the other way is accepted when its vertex lies within
     * {@code 1e-12 · max(1, |largest coordinate|)} of its neighbours' chord: the rounding of a rotated convex
     * polygon, which {@link #sum} then drops as it drops collinear vertices.
     *
     * @param ring a closed ring (first point repeated last); not modified
     * @return true if convex with a non-zero area
     */
    public static boolean isConvexRing(Coordinate[] ring) {
        int n = ring.length - 1;
        Coordinate[] v = new Coordinate[Math.max(n, 0)];
        int k = 0;
        double scale = 1;
        for (int i = 0; i < n; i++) {
            if (k == 0 || !ring[i].equals2D(v[k - 1])) {
                v[k++] = ring[i];
            }
            scale = Math.max(scale, Math.max(Math.abs(ring[i].x), Math.abs(ring[i].y)));
        }
        if (k > 1 && v[0].equals2D(v[k - 1])) {
            k--;
        }
        if (k < 3) {
            return false;
        }
        double signedArea = org.locationtech.jts.algorithm.Area.ofRingSigned(ring);
        if (signedArea == 0) {
            return false;
        }
        // JTS: positive signed area for a clockwise ring
        int expected = signedArea < 0 ? Orientation.COUNTERCLOCKWISE : Orientation.CLOCKWISE;
        double tolerance = 1e-12 * scale;
        int changes = 0;
        int lastSign = 0;
        for (int i = 0; i < k; i++) {
            Coordinate prev = v[(i + k - 1) % k];
            Coordinate here = v[i];
            Coordinate next = v[(i + 1) % k];
            int turn = Orientation.index(prev, here, next);
            if (turn != expected && turn != Orientation.COLLINEAR
                    && org.locationtech.jts.algorithm.Distance.pointToSegment(here, prev, next) > tolerance) {
                return false;
            }
            double dy = next.y - here.y;
            int sign = dy > 0 ? 1 : dy < 0 ? -1 : 0;
            if (sign != 0) {
                if (lastSign != 0 && sign != lastSign) {
                    changes++;
                }
                lastSign = sign;
            }
        }
        // close the cycle: compare the last non-zero sign with the first
        for (int i = 0; i < k; i++) {
            double dy = v[(i + 1) % k].y - v[i].y;
            if (dy != 0) {
                if ((dy > 0 ? 1 : -1) != lastSign) {
                    changes++;
                }
                break;
            }
        }
        return changes == 2;
    }

    /**
     * The sign of the cross product of the edge directions {@code (p1 - p0) × (q1 - q0)}: positive when q's edge
     * turns counter-clockwise from p's (p's edge comes first in angular order).
     */
    private static int crossSign(Coordinate p0, Coordinate p1, Coordinate q0, Coordinate q1) {
        // the orientation of (origin, dp, dq) is the sign of dp x dq; JTS evaluates it in double-double
        // arithmetic, so it is exact for the (rounded) edge vectors and parallel edges merge into one
        return CGAlgorithmsDD.orientationIndex(0, 0, p1.x - p0.x, p1.y - p0.y, q1.x - q0.x, q1.y - q0.y);
    }

    /**
     * The strictly convex vertices of a convex cycle, counter-clockwise from the lowest-then-leftmost; for a
     * degenerate input, its one point or the two extreme points of its segment.
     */
    static Coordinate[] strictlyConvexCycle(Coordinate[] cycle) {
        int n = cycle.length;
        if (n > 1 && cycle[0].equals2D(cycle[n - 1])) {
            n--;
        }
        if (n < 1) {
            throw new IllegalArgumentException("a convex set needs at least one vertex, got none");
        }
        int lowest = 0;
        int highest = 0;
        for (int i = 1; i < n; i++) {
            if (below(cycle[i], cycle[lowest])) {
                lowest = i;
            }
            if (below(cycle[highest], cycle[i])) {
                highest = i;
            }
        }
        Coordinate lo = cycle[lowest];
        Coordinate hi = cycle[highest];
        if (lo.equals2D(hi)) {
            return new Coordinate[] {lo.copy()};
        }
        // The orientation: walking forwards from the lowest vertex, the first vertex off the lowest->highest chord
        // lies on its right (the lower chain of a CCW cycle) if it comes before the highest vertex, on its left if
        // after (the chord itself, with collinear vertices on it, is then an edge). All vertices on the chord: a
        // segment.
        int side = 0;
        boolean pastHighest = false;
        for (int s = 1; s < n && side == 0; s++) {
            int v = (lowest + s) % n;
            pastHighest |= v == highest;
            side = Orientation.index(lo, hi, cycle[v]);
        }
        if (side == 0) {
            return new Coordinate[] {lo.copy(), hi.copy()};
        }
        boolean forwardIsCcw = (side == Orientation.CLOCKWISE) != pastHighest;
        Coordinate[] stack = new Coordinate[n];
        int top = 0;
        stack[top++] = lo;
        for (int s = 1; s <= n; s++) {
            // (backwards by floorMod: s times n - 1 overflowed an int from about 46 000 vertices)
            Coordinate v = s == n ? lo : cycle[forwardIsCcw ? (lowest + s) % n : Math.floorMod(lowest - s, n)];
            // closing on the lowest vertex keeps it and one more, so that a 2-stack is not emptied by (lo, x, lo)
            while (top >= (s == n ? 3 : 2)
                    && Orientation.index(stack[top - 2], stack[top - 1], v) != Orientation.COUNTERCLOCKWISE) {
                top--;
            }
            if (s < n) {
                stack[top++] = v;
            }
        }
        if (top < 3) {
            // cannot happen for a convex input with a vertex off the chord; kept as the segment it would be
            return new Coordinate[] {lo.copy(), hi.copy()};
        }
        Coordinate[] out = new Coordinate[top];
        for (int t = 0; t < top; t++) {
            out[t] = stack[t].copy();
        }
        return out;
    }

    /** Lowest-then-leftmost order: {@code a} comes before {@code b}. */
    private static boolean below(Coordinate a, Coordinate b) {
        return a.y < b.y || (a.y == b.y && a.x < b.x);
    }
}
