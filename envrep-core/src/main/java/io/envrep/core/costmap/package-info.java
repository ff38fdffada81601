/**
 * nav2-compatible cost grids: the inflation layer's costs (254 lethal, 253 inscribed, an exponential decay out to
 * the inflation radius, 255 unknown) and robot footprints with nav2's inscribed / circumscribed radii.
 */
package io.envrep.core.costmap;
