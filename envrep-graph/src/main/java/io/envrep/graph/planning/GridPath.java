package io.envrep.graph.planning;

import io.envrep.core.grid.Cell;
import io.envrep.core.grid.WorldPoint;
import java.util.List;
import java.util.Objects;

/**
 * The result of a grid search: the cells of an 8-connected path and their centres, or an explicit "no path".
 *
 * @param found         whether a path exists
 * @param cells         the cells from start to goal inclusive; empty when none
 * @param points        the cell centres in world coordinates, one per cell
 * @param lengthMeters  the length of the path through the cell centres; +Infinity when none
 * @param cost          the path cost (the length weighted by cell costs, metres); +Infinity when none
 * @param expandedCells how many cells the search settled (a measure of its work)
 */
public record GridPath(boolean found, List<Cell> cells, List<WorldPoint> points, double lengthMeters, double cost,
        int expandedCells) {

    /**
     * Validates the result and copies the lists.
     *
     * @param found the component of the same name
     * @param cells the component of the same name
     * @param points the component of the same name
     * @param lengthMeters the component of the same name
     * @param cost the component of the same name
     * @param expandedCells the component of the same name
     * @throws IllegalArgumentException if a found path has no cells, a missing one has some, or the two lists
     *                                  differ in size
     */
    public GridPath {
        cells = List.copyOf(Objects.requireNonNull(cells, "cells"));
        points = List.copyOf(Objects.requireNonNull(points, "points"));
        if (found == cells.isEmpty() || cells.size() != points.size()) {
            throw new IllegalArgumentException("a found path lists its cells and their centres, a missing one none; "
                    + "got found=" + found + " with " + cells.size() + " cells and " + points.size() + " points");
        }
    }

    /**
     * "No path".
     *
     * @param expandedCells the cells the search settled before it gave up
     * @return a path with {@code found == false}
     */
    public static GridPath none(int expandedCells) {
        return new GridPath(false, List.of(), List.of(), Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                expandedCells);
    }
}
