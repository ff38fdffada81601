/**
 * Pictures for people (PNG): occupancy grids, inflated grids and signed distance fields with a colour bar.
 * Pictures are never map data: read maps from {@code .yaml}, {@code .npy}, {@code .csv} or {@code .json}.
 */
package io.envrep.core.picture;
