package io.envrep.graph.planning;

/**
 * Walks the cells a segment passes through (Amanatides-Woo), treating cells as closed squares: where the segment
 * crosses a grid corner it steps diagonally, so the two cells that only touch the corner are not visited (every
 * point of the segment still lies in a visited closed cell). "At a corner" allows a relative 1e-9 of the segment's
 * extent in cells: a cell centre that went through world coordinates is rarely exactly {@code c + 0.5} again, and
 * without the allowance most diagonal steps between centres would visit a side cell. The segment may then clip a
 * side cell by at most about 1e-9 of a cell, which the clearance guarantees lose. Core's {@code RayTracer} uses half-open cells
 * instead, which would visit one of them; for collision checks on the free configuration space the closed rule is
 * the exact one, because every point of a free closed cell is clear of the obstacles.
 */
final class SegmentWalk {

    /** Receives cell indices; returns false to stop. */
    @FunctionalInterface
    interface Visitor {
        boolean visit(int cell);
    }

    private SegmentWalk() {
    }

    /**
     * Visits the cells from (x0, y0) to (x1, y1), in grid units (columns, rows), both inside the grid.
     *
     * @return false if the visitor stopped the walk
     */
    static boolean walk(double x0, double y0, double x1, double y1, int cols, Visitor visitor) {
        int cx = (int) Math.floor(x0);
        int cy = (int) Math.floor(y0);
        int ex = (int) Math.floor(x1);
        int ey = (int) Math.floor(y1);
        double dx = x1 - x0;
        double dy = y1 - y0;
        int sx = dx > 0 ? 1 : -1;
        int sy = dy > 0 ? 1 : -1;
        double adx = Math.abs(dx);
        double ady = Math.abs(dy);
        if (!visitor.visit(cy * cols + cx)) {
            return false;
        }
        // distance to the next x and y cell boundaries in the direction of travel; an axis whose end cell is
        // reached gets +Infinity and is never picked
        double nx = cx == ex ? Double.POSITIVE_INFINITY : sx > 0 ? cx + 1 - x0 : x0 - cx;
        double ny = cy == ey ? Double.POSITIVE_INFINITY : sy > 0 ? cy + 1 - y0 : y0 - cy;
        double corner = 1e-9 * (adx + ady);
        while (cx != ex || cy != ey) {
            double c = nx == Double.POSITIVE_INFINITY ? 1 : ny == Double.POSITIVE_INFINITY ? -1 : nx * ady - ny * adx;
            if (Math.abs(c) <= corner && nx != Double.POSITIVE_INFINITY && ny != Double.POSITIVE_INFINITY) {
                c = 0;
            }
            if (c <= 0) {
                cx += sx;
                nx = cx == ex ? Double.POSITIVE_INFINITY : nx + 1;
            }
            if (c >= 0) {
                cy += sy;
                ny = cy == ey ? Double.POSITIVE_INFINITY : ny + 1;
            }
            if (!visitor.visit(cy * cols + cx)) {
                return false;
            }
        }
        return true;
    }
}
