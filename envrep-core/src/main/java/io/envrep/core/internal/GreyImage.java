package io.envrep.core.internal;

/**
 * A decoded grey image, top row first (as stored in image files): samples in {@code 0..maxValue} and an optional
 * alpha channel in {@code 0..255}. Not copied: readers build it, the map loader consumes it.
 *
 * @param width    columns
 * @param height   rows
 * @param maxValue the largest sample value (255 for 8-bit images, up to 65535)
 * @param samples  {@code width * height} samples, row-major from the top row; null when {@code bytes} holds them
 * @param bytes    for 8-bit images read from a file: the file's bytes, the samples starting at {@code offset}
 *                 (no copy); else null
 * @param offset   where the 8-bit samples start in {@code bytes}
 * @param alpha    {@code width * height} opacities (255 opaque), or null when the image has no alpha
 */
public record GreyImage(int width, int height, int maxValue, char[] samples, byte[] bytes, int offset, byte[] alpha) {

    /**
     * One sample.
     *
     * @param i the index, row-major from the top row
     * @return the sample
     */
    public int sample(int i) {
        return samples != null ? samples[i] : bytes[offset + i] & 0xFF;
    }
}
