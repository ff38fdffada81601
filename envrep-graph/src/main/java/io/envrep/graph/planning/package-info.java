/**
 * Path planning on maps: grid A* ({@link io.envrep.graph.planning.GridAStar}) and the hybrid planner that joins
 * a grid to a roadmap ({@link io.envrep.graph.planning.HybridPlanner}).
 */
package io.envrep.graph.planning;
