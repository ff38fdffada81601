package io.envrep.core.internal;

import java.awt.image.BufferedImage;

/**
 * A 5 x 7 pixel font for the digits, {@code . - +} and {@code m}: enough for colour-bar labels in metres. Drawn
 * pixel by pixel, so pictures are identical on every machine and need no installed fonts.
 */
public final class BitmapFont {

    /** Glyph width in font pixels, without the one-pixel gap. */
    public static final int GLYPH_WIDTH = 5;
    /** Glyph height in font pixels. */
    public static final int GLYPH_HEIGHT = 7;

    private static final String CHARS = "0123456789.-+m ";
    private static final String[][] GLYPHS = {
        {" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "},
        {"  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "},
        {" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"},
        {"#####", "   # ", "  #  ", "   # ", "    #", "#   #", " ### "},
        {"   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "},
        {"#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "},
        {"  ## ", " #   ", "#    ", "#### ", "#   #", "#   #", " ### "},
        {"#####", "    #", "   # ", "  #  ", " #   ", " #   ", " #   "},
        {" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "},
        {" ### ", "#   #", "#   #", " ####", "    #", "   # ", " ##  "},
        {"     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "},
        {"     ", "     ", "     ", "#####", "     ", "     ", "     "},
        {"     ", "  #  ", "  #  ", "#####", "  #  ", "  #  ", "     "},
        {"     ", "     ", "## # ", "# # #", "# # #", "#   #", "#   #"},
        {"     ", "     ", "     ", "     ", "     ", "     ", "     "},
    };

    private BitmapFont() {
    }

    /**
     * The width in image pixels of a text drawn at a scale.
     *
     * @param text  the text
     * @param scale image pixels per font pixel
     * @return the width
     */
    public static int width(String text, int scale) {
        return text.isEmpty() ? 0 : (text.length() * (GLYPH_WIDTH + 1) - 1) * scale;
    }

    /**
     * Draws a text with its top-left corner at (x, y). Characters outside the font are drawn as spaces.
     *
     * @param image the image; modified
     * @param text  the text
     * @param x     left edge in image pixels
     * @param y     top edge in image pixels
     * @param scale image pixels per font pixel
     * @param rgb   the colour
     */
    public static void draw(BufferedImage image, String text, int x, int y, int scale, int rgb) {
        for (int i = 0; i < text.length(); i++) {
            int k = CHARS.indexOf(text.charAt(i));
            String[] glyph = GLYPHS[k < 0 ? CHARS.length() - 1 : k];
            int gx = x + i * (GLYPH_WIDTH + 1) * scale;
            for (int row = 0; row < GLYPH_HEIGHT; row++) {
                for (int col = 0; col < GLYPH_WIDTH; col++) {
                    if (glyph[row].charAt(col) == '#') {
                        fill(image, gx + col * scale, y + row * scale, scale, rgb);
                    }
                }
            }
        }
    }

    private static void fill(BufferedImage image, int x, int y, int size, int rgb) {
        for (int dy = 0; dy < size; dy++) {
            for (int dx = 0; dx < size; dx++) {
                int px = x + dx;
                int py = y + dy;
                if (px >= 0 && py >= 0 && px < image.getWidth() && py < image.getHeight()) {
                    image.setRGB(px, py, rgb);
                }
            }
        }
    }
}
