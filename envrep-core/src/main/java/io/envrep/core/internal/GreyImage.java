package io.envrep.core.internal;

/**
 * A decoded grey image, top row first (as stored in image files): samples in {@code 0..maxValue} and an optional
 * alpha channel in {@code 0..255}. Not copied: readers build it, the map loader consumes it.
 *
 * @param width    columns
 * @param height   rows
 * @param maxValue the largest sample value (255 for 8-bit images, up to 65535)
 * @param samples  {@code width * height} samples, row-major from the top row
 * @param alpha    {@code width * height} opacities (255 opaque), or null when the image has no alpha
 */
public record GreyImage(int width, int height, int maxValue, char[] samples, byte[] alpha) {
}
