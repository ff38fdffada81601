/**
 * Obstacle geometry files: WKT and GeoJSON (JTS readers and writers), with validation.
 */
package io.envrep.geometry.io;
