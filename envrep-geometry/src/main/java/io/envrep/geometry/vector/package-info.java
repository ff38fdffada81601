/**
 * Vectorisation of occupancy grids into JTS polygons with holes, or into their boundary segments.
 */
package io.envrep.geometry.vector;
