/**
 * Roadmaps from maps: the pruned generalised Voronoi diagram of a grid's free space, as a topological map
 * ({@link io.envrep.graph.roadmap.VoronoiRoadmap}).
 */
package io.envrep.graph.roadmap;
