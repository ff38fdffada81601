package io.envrep.graph.planning;

import io.envrep.core.grid.WorldPoint;
import java.util.List;
import java.util.Objects;

/**
 * A path planned on a map, in world coordinates, or an explicit "no route".
 *
 * @param found            whether a path exists
 * @param points           the path from the (repaired) start to the (repaired) goal; empty when none
 * @param lengthMeters     the length of the polyline; +Infinity when none
 * @param clearanceMeters  the least signed distance (CENTER convention: to the nearest obstacle cell centre) of
 *                         the cells the path passes through; the continuous distance from the path to every
 *                         obstacle cell centre is at most √2/2·Δ below it and, for the planners of this package, at
 *                         least the robot radius. +Infinity on a map without obstacles, NaN when no path
 * @param startMovedMeters how far the start was moved to reach a free cell (0 when it was free)
 * @param goalMovedMeters  how far the goal was moved
 */
public record PlannedPath(boolean found, List<WorldPoint> points, double lengthMeters, double clearanceMeters,
        double startMovedMeters, double goalMovedMeters) {

    /**
     * Validates the result and copies the list.
     *
     * @param found the component of the same name
     * @param points the component of the same name
     * @param lengthMeters the component of the same name
     * @param clearanceMeters the component of the same name
     * @param startMovedMeters the component of the same name
     * @param goalMovedMeters the component of the same name
     * @throws IllegalArgumentException if a found path has no points or a missing one has some
     */
    public PlannedPath {
        points = List.copyOf(Objects.requireNonNull(points, "points"));
        if (found == points.isEmpty()) {
            throw new IllegalArgumentException("a found path lists its points and a missing one none, got found="
                    + found + " with " + points.size() + " points");
        }
    }

    /**
     * "No route" between a start and a goal that are both valid.
     *
     * @param startMovedMeters how far the start was moved
     * @param goalMovedMeters  how far the goal was moved
     * @return a path with {@code found == false}
     */
    public static PlannedPath none(double startMovedMeters, double goalMovedMeters) {
        return new PlannedPath(false, List.of(), Double.POSITIVE_INFINITY, Double.NaN, startMovedMeters,
                goalMovedMeters);
    }
}
