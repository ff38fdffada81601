/**
 * Grid frames and occupancy grids: {@link io.envrep.core.grid.GridGeometry} (rows, columns, resolution,
 * origin pose with yaw) and {@link io.envrep.core.grid.OccupancyGrid} (free / occupied / unknown cells).
 */
package io.envrep.core.grid;
