/**
 * Probabilistic occupancy (seed section 3): log-odds grids with the additive Bayes update, OctoMap's sensor model,
 * exact and Bresenham ray traversal, and laser-scan insertion.
 */
package io.envrep.core.occupancy;
