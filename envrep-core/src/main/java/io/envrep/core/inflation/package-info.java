/**
 * Obstacle inflation for a disc robot: the configuration-space obstacles of the seed's point-robot reduction.
 */
package io.envrep.core.inflation;
