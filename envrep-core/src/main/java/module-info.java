/**
 * envrep core: occupancy grids and their frames, exact Euclidean and brushfire distance fields, signed
 * distance fields, disc-robot inflation, the seed lab's CSV format and PNG pictures.
 *
 * <p>Conventions (fixed across envrep): cells are indexed {@code (row, col)}; rows grow along the map
 * frame's +y and columns along +x; row 0 is the bottom row (y min); storage is one flat row-major array,
 * {@code index = row * cols + col}. Public APIs use metres and radians; values in cells say so in their
 * names ({@code squaredDistanceCells}). Kernels live in the unexported {@code io.envrep.core.internal}.
 */
module io.envrep.core {
    requires transitive java.desktop; // GridPictures returns java.awt.image.BufferedImage
    requires org.yaml.snakeyaml;

    exports io.envrep.core.grid;
    exports io.envrep.core.distance;
    exports io.envrep.core.sdf;
    exports io.envrep.core.inflation;
    exports io.envrep.core.costmap;
    exports io.envrep.core.occupancy;
    exports io.envrep.core.io;
    exports io.envrep.core.picture;
}
