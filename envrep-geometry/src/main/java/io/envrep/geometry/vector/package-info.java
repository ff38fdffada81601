/**
 * Vectorisation of occupancy grids into JTS polygons.
 */
package io.envrep.geometry.vector;
