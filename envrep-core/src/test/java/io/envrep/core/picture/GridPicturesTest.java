package io.envrep.core.picture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.inflation.DiscInflation;
import io.envrep.core.sdf.SignedDistanceField;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

class GridPicturesTest {

    private static final OccupancyGrid GRID = OccupancyGrid.builder(GridGeometry.of(10, 20, 0.05))
            .set(0, 0, CellState.OCCUPIED).set(9, 19, CellState.UNKNOWN).build();

    @Test
    void occupancy_topImageRowIsTopGridRow() {
        BufferedImage img = GridPictures.occupancy(GRID, 2);
        assertEquals(40, img.getWidth());
        assertEquals(20, img.getHeight());
        assertEquals(0x000000, img.getRGB(0, 19) & 0xFFFFFF); // cell (0, 0) is bottom-left
        assertEquals(0xCDCDCD, img.getRGB(39, 0) & 0xFFFFFF); // cell (9, 19) is top-right
        assertEquals(0xFFFFFF, img.getRGB(0, 0) & 0xFFFFFF);
    }

    @Test
    void inflated_marksAddedCellsInAnotherColour() {
        OccupancyGrid inflated = DiscInflation.inflate(GRID, SignedDistanceField.compute(GRID), 0.1);
        BufferedImage img = GridPictures.inflated(GRID, inflated, 1);
        assertEquals(0x000000, img.getRGB(0, 9) & 0xFFFFFF);
        int added = img.getRGB(1, 9) & 0xFFFFFF;
        assertNotEquals(0x000000, added);
        assertNotEquals(0xFFFFFF, added);
        assertEquals(0xFFFFFF, img.getRGB(10, 5) & 0xFFFFFF);
    }

    @Test
    void signedDistance_hasColourBarAndZeroLevel_andEncodesAsPng() throws IOException {
        SignedDistanceField sdf = SignedDistanceField.compute(GRID);
        BufferedImage img = GridPictures.signedDistance(sdf, 4);
        assertTrue(img.getWidth() > 80 + 40, "map plus colour bar");
        // the zero level: cell (0, 0) is the obstacle; its right edge (x = 10 + 4 - 1) on the bottom row is black
        int bottom = 10 + 9 * 4;
        assertEquals(0x000000, img.getRGB(10 + 3, bottom + 1) & 0xFFFFFF);
        // the obstacle itself is red (negative), free space far from it blue (positive)
        int inside = img.getRGB(10 + 1, bottom + 2) & 0xFFFFFF;
        int far = img.getRGB(10 + 18 * 4 + 2, 10 + 2) & 0xFFFFFF;
        assertTrue((inside >> 16 & 0xFF) > (inside & 0xFF), "red inside: " + Integer.toHexString(inside));
        assertTrue((far & 0xFF) > (far >> 16 & 0xFF), "blue far away: " + Integer.toHexString(far));
        // the colour bar: its top is the far-from-obstacle blue end, its bottom the deep-inside red end
        int barX = 10 + 80 + 20 + 5;
        int top = img.getRGB(barX, 10) & 0xFFFFFF;
        int base = img.getRGB(barX, img.getHeight() - 11) & 0xFFFFFF;
        assertEquals(0x053061, top);
        assertEquals(0x67001F, base);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        GridPictures.writePng(img, out);
        BufferedImage back = ImageIO.read(new ByteArrayInputStream(out.toByteArray()));
        assertEquals(img.getWidth(), back.getWidth());
        assertEquals(img.getHeight(), back.getHeight());
    }

    @Test
    void picture_tooManyPixelsPerCell_isRefused() {
        assertThrows(IllegalArgumentException.class, () -> GridPictures.occupancy(GRID, 0));
        assertThrows(IllegalArgumentException.class, () -> GridPictures.occupancy(GRID, 65));
    }
}
