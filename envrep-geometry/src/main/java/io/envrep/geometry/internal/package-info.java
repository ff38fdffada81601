/**
 * Unexported rasterisation kernels; they assume validated input.
 */
package io.envrep.geometry.internal;
