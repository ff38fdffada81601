package io.envrep.core.picture;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.internal.BitmapFont;
import io.envrep.core.sdf.SignedDistanceField;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.util.Locale;
import java.util.Objects;
import javax.imageio.ImageIO;

/**
 * Renders grids and fields as pictures. Every picture shows the map as seen from above: the top image row is the
 * grid's top row (max y), each cell a square of {@code pixelsPerCell} pixels.
 *
 * <ul>
 *   <li>Occupancy: free white, occupied black, unknown grey (205, map_saver's grey).</li>
 *   <li>Inflated: original obstacles black, cells added by inflation orange, free white, unknown grey.</li>
 *   <li>Signed distance: a diverging colour map, red inside obstacles (negative) through white to blue in free
 *       space (positive), each side scaled to its own extreme; the zero level (every edge between cells of
 *       opposite sign) drawn black; a colour bar labelled in metres on the right.</li>
 * </ul>
 */
public final class GridPictures {

    private static final int WHITE = 0xFFFFFF;
    private static final int BLACK = 0x000000;
    private static final int GREY = 0xCDCDCD;
    private static final int ORANGE = 0xFFA040;
    private static final int MARGIN = 10;
    private static final int BAR_WIDTH = 20;
    private static final int FONT_SCALE = 2;
    /** Diverging colour map anchors from t = -1 (deep inside) to t = +1 (far from obstacles): RdBu. */
    private static final int[] DIVERGING = {0x67001F, 0xD6604D, 0xF7F7F7, 0x4393C3, 0x053061};

    private GridPictures() {
    }

    /**
     * A pixel scale that makes the longer side of a grid about 600 pixels: between 1 and 8 pixels per cell.
     *
     * @param geometry the frame
     * @return pixels per cell
     */
    public static int defaultPixelsPerCell(GridGeometry geometry) {
        int longer = Math.max(geometry.rows(), geometry.cols());
        return Math.max(1, Math.min(8, 600 / longer));
    }

    /**
     * Occupancy picture.
     *
     * @param grid          the grid; not modified
     * @param pixelsPerCell pixels per cell side, 1..64
     * @return the picture
     * @throws IllegalArgumentException if pixelsPerCell is out of range or the picture would exceed 2^28 pixels
     */
    public static BufferedImage occupancy(OccupancyGrid grid, int pixelsPerCell) {
        Objects.requireNonNull(grid, "grid");
        GridGeometry g = grid.geometry();
        BufferedImage image = newImage(g.cols(), g.rows(), pixelsPerCell);
        byte[] codes = grid.codesView();
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                paintCell(image, g, r, c, pixelsPerCell, 0, stateColour(codes[r * g.cols() + c] & 0xFF));
            }
        }
        return image;
    }

    /**
     * Inflation picture: what the robot radius adds to the obstacles.
     *
     * @param original      the grid before inflation; not modified
     * @param inflated      the inflated grid, same geometry; not modified
     * @param pixelsPerCell pixels per cell side, 1..64
     * @return the picture
     * @throws IllegalArgumentException if the geometries differ or pixelsPerCell is out of range
     */
    public static BufferedImage inflated(OccupancyGrid original, OccupancyGrid inflated, int pixelsPerCell) {
        Objects.requireNonNull(original, "original");
        Objects.requireNonNull(inflated, "inflated");
        GridGeometry g = original.geometry();
        if (!g.equals(inflated.geometry())) {
            throw new IllegalArgumentException("inflated must have the original's geometry " + g + ", got "
                    + inflated.geometry());
        }
        BufferedImage image = newImage(g.cols(), g.rows(), pixelsPerCell);
        byte[] before = original.codesView();
        byte[] after = inflated.codesView();
        int occupied = CellState.OCCUPIED.code();
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                int i = r * g.cols() + c;
                int b = before[i] & 0xFF;
                int a = after[i] & 0xFF;
                int rgb = b == occupied ? BLACK : a == occupied ? ORANGE : stateColour(a);
                paintCell(image, g, r, c, pixelsPerCell, 0, rgb);
            }
        }
        return image;
    }

    /**
     * nav2 cost picture: free white, decaying costs 1..252 from light yellow to dark red, inscribed (253) cyan,
     * lethal (254) black, unknown (255) grey.
     *
     * @param costs         the costs; not modified
     * @param pixelsPerCell pixels per cell side, 1..64
     * @return the picture
     * @throws IllegalArgumentException if pixelsPerCell is out of range
     */
    public static BufferedImage costs(io.envrep.core.costmap.CostGrid costs, int pixelsPerCell) {
        Objects.requireNonNull(costs, "costs");
        GridGeometry g = costs.geometry();
        BufferedImage image = newImage(g.cols(), g.rows(), pixelsPerCell);
        byte[] c = costs.costsView();
        for (int r = 0; r < g.rows(); r++) {
            for (int col = 0; col < g.cols(); col++) {
                int v = c[r * g.cols() + col] & 0xFF;
                int rgb;
                if (v == 0) {
                    rgb = WHITE;
                } else if (v == 253) {
                    rgb = 0x00B0D0;
                } else if (v == 254) {
                    rgb = BLACK;
                } else if (v == 255) {
                    rgb = GREY;
                } else {
                    double t = (v - 1) / 251.0;
                    int red = (int) Math.round(255 - 115 * t);
                    int green = (int) Math.round(240 * (1 - t));
                    int blue = (int) Math.round(160 * (1 - t));
                    rgb = (red << 16) | (green << 8) | blue;
                }
                paintCell(image, g, r, col, pixelsPerCell, 0, rgb);
            }
        }
        return image;
    }

    /**
     * Signed distance picture with its colour bar.
     *
     * @param sdf           the field; not modified
     * @param pixelsPerCell pixels per cell side, 1..64
     * @return the picture
     * @throws IllegalArgumentException if pixelsPerCell is out of range
     */
    public static BufferedImage signedDistance(SignedDistanceField sdf, int pixelsPerCell) {
        Objects.requireNonNull(sdf, "sdf");
        GridGeometry g = sdf.geometry();
        double[] v = sdf.toMetersArray();
        double max = 0;
        double min = 0;
        for (double x : v) {
            if (Double.isFinite(x)) {
                max = Math.max(max, x);
                min = Math.min(min, x);
            }
        }
        String[] labels = tickLabels(min, max);
        int labelWidth = 0;
        for (String s : labels) {
            labelWidth = Math.max(labelWidth, BitmapFont.width(s, FONT_SCALE));
        }
        int mapWidth = checkedPixels(g.cols(), pixelsPerCell);
        int mapHeight = checkedPixels(g.rows(), pixelsPerCell);
        int barHeight = Math.max(mapHeight, 140);
        int width = MARGIN + mapWidth + 2 * MARGIN + BAR_WIDTH + 9 + labelWidth + MARGIN;
        int height = 2 * MARGIN + barHeight;
        BufferedImage image = newImage(width, height);
        for (int r = 0; r < g.rows(); r++) {
            for (int c = 0; c < g.cols(); c++) {
                paintCell(image, g, r, c, pixelsPerCell, MARGIN, colourOf(v[r * g.cols() + c], min, max));
            }
        }
        drawZeroLevel(image, g, v, pixelsPerCell);
        int barX = MARGIN + mapWidth + 2 * MARGIN;
        for (int y = 0; y < barHeight; y++) {
            // Top of the bar is max, bottom is min; the middle is zero.
            double t = 1.0 - 2.0 * y / (barHeight - 1);
            int rgb = diverging(t);
            for (int x = 0; x < BAR_WIDTH; x++) {
                image.setRGB(barX + x, MARGIN + y, rgb);
            }
        }
        int glyphHeight = BitmapFont.GLYPH_HEIGHT * FONT_SCALE;
        for (int k = 0; k < labels.length; k++) {
            int y = MARGIN + (int) Math.round(k * (barHeight - 1) / (double) (labels.length - 1));
            for (int x = 0; x < 4; x++) {
                image.setRGB(barX + BAR_WIDTH + x, y, BLACK);
            }
            int ty = Math.max(0, Math.min(height - glyphHeight, y - glyphHeight / 2));
            BitmapFont.draw(image, labels[k], barX + BAR_WIDTH + 9, ty, FONT_SCALE, BLACK);
        }
        return image;
    }

    /**
     * Writes a picture as PNG.
     *
     * @param image the picture; not modified
     * @param out   the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void writePng(BufferedImage image, OutputStream out) throws IOException {
        if (!ImageIO.write(image, "png", out)) {
            throw new IOException("no PNG writer available in this Java runtime");
        }
    }

    /** Labels top to bottom: max, max/2, 0, min/2, min, in metres. */
    private static String[] tickLabels(double min, double max) {
        double[] ticks = {max, max / 2, 0, min / 2, min};
        String[] labels = new String[ticks.length];
        for (int i = 0; i < ticks.length; i++) {
            String s = String.format(Locale.ROOT, "%.2f", ticks[i]);
            if (ticks[i] > 0) {
                s = "+" + s;
            }
            labels[i] = s + " m";
        }
        return labels;
    }

    private static void drawZeroLevel(BufferedImage image, GridGeometry g, double[] v, int ppc) {
        int rows = g.rows();
        int cols = g.cols();
        for (int r = 0; r < rows; r++) {
            int top = MARGIN + (rows - 1 - r) * ppc;
            for (int c = 0; c < cols; c++) {
                int left = MARGIN + c * ppc;
                boolean negative = v[r * cols + c] < 0;
                if (c + 1 < cols && (v[r * cols + c + 1] < 0) != negative) {
                    for (int y = 0; y < ppc; y++) {
                        image.setRGB(left + ppc - 1, top + y, BLACK);
                    }
                }
                if (r + 1 < rows && (v[(r + 1) * cols + c] < 0) != negative) {
                    for (int x = 0; x < ppc; x++) {
                        image.setRGB(left + x, top, BLACK);
                    }
                }
            }
        }
    }

    private static int colourOf(double value, double min, double max) {
        if (value == Double.POSITIVE_INFINITY) {
            return DIVERGING[DIVERGING.length - 1];
        }
        if (value == Double.NEGATIVE_INFINITY) {
            return DIVERGING[0];
        }
        double t = value >= 0 ? (max > 0 ? value / max : 0) : (min < 0 ? -value / min : 0);
        return diverging(t);
    }

    /** Piecewise-linear interpolation of {@link #DIVERGING} at t in [-1, 1]. */
    private static int diverging(double t) {
        double x = (Math.max(-1, Math.min(1, t)) + 1) / 2 * (DIVERGING.length - 1);
        int i = Math.min(DIVERGING.length - 2, (int) Math.floor(x));
        double f = x - i;
        int a = DIVERGING[i];
        int b = DIVERGING[i + 1];
        int red = (int) Math.round(((a >> 16) & 0xFF) * (1 - f) + ((b >> 16) & 0xFF) * f);
        int green = (int) Math.round(((a >> 8) & 0xFF) * (1 - f) + ((b >> 8) & 0xFF) * f);
        int blue = (int) Math.round((a & 0xFF) * (1 - f) + (b & 0xFF) * f);
        return (red << 16) | (green << 8) | blue;
    }

    private static int stateColour(int code) {
        if (code == CellState.OCCUPIED.code()) {
            return BLACK;
        }
        return code == CellState.UNKNOWN.code() ? GREY : WHITE;
    }

    private static void paintCell(BufferedImage image, GridGeometry g, int row, int col, int ppc, int offset,
            int rgb) {
        int top = offset + (g.rows() - 1 - row) * ppc;
        int left = offset + col * ppc;
        for (int y = 0; y < ppc; y++) {
            for (int x = 0; x < ppc; x++) {
                image.setRGB(left + x, top + y, rgb);
            }
        }
    }

    private static BufferedImage newImage(int cols, int rows, int pixelsPerCell) {
        return newImage(checkedPixels(cols, pixelsPerCell), checkedPixels(rows, pixelsPerCell));
    }

    private static int checkedPixels(int cells, int pixelsPerCell) {
        if (pixelsPerCell < 1 || pixelsPerCell > 64) {
            throw new IllegalArgumentException("pixelsPerCell must be in 1..64, got " + pixelsPerCell);
        }
        long pixels = (long) cells * pixelsPerCell;
        if (pixels > (1L << 28)) {
            throw new IllegalArgumentException(cells + " cells at " + pixelsPerCell
                    + " pixels per cell exceed the picture limit of 2^28 pixels per side");
        }
        return (int) pixels;
    }

    private static BufferedImage newImage(int width, int height) {
        if ((long) width * height > (1L << 28)) {
            throw new IllegalArgumentException("picture of " + width + " x " + height
                    + " pixels exceeds the limit of 2^28 pixels; use fewer pixels per cell");
        }
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        int[] white = new int[width];
        java.util.Arrays.fill(white, WHITE);
        for (int y = 0; y < height; y++) {
            image.setRGB(0, y, width, 1, white, 0, width);
        }
        return image;
    }
}
