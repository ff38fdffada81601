/**
 * Unexported kernels (scanline rasterisation, the convex Minkowski sum); they assume validated input.
 */
package io.envrep.geometry.internal;
