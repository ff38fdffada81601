/**
 * Line-segment geometry of the seed's section 4 (unit normal, signed point-to-line distance, clamped projection,
 * point-to-segment distance) and geometric maps of obstacle polygons and segments with a spatial index.
 */
package io.envrep.geometry.segment;
