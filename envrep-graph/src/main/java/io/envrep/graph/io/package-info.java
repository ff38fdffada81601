/**
 * Graph files: nav2_route's GeoJSON graphs, read and written.
 */
package io.envrep.graph.io;
