/**
 * Path planning on maps: grid A* ({@link io.envrep.graph.planning.GridAStar}) and the hybrid planner that joins
 * a grid to a roadmap (HybridPlanner).
 */
package io.envrep.graph.planning;
