/**
 * Rasterisation of JTS polygons into {@link io.envrep.core.grid.OccupancyGrid}s.
 */
package io.envrep.geometry.raster;
