package io.envrep.core.distance;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.io.Npy;
import io.envrep.core.io.ReadLimits;
import io.envrep.core.io.RosMap;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPInputStream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The exact EDT of every test map against scipy. Goldens: src/test/resources/golden/edt, made by generate.py there
 * with {@code scipy.ndimage.distance_transform_edt(free, return_distances=False, return_indices=True)} (scipy
 * 1.17.1), squared distances taken exactly from the feature transform. scipy's "inside" (non-zero) cells are the
 * free cells; occupied and unknown cells are its zeros, as envrep's default.
 */
class EdtGoldenTest {

    @ParameterizedTest
    @CsvSource({"warehouse/warehouse.yaml, warehouse", "depot/depot.yaml, depot", "tb3_sandbox/tb3_sandbox.yaml, "
        + "tb3_sandbox", "willow_full/willow-full-0.05.yaml, willow-full-0.05", "lse_arena/lse_arena.yaml, lse_arena",
        "ten_by_ten/TenByTen.yaml, TenByTen"})
    void edt_ofEveryTestMap_matchesScipyExactly(String map, String golden) throws IOException {
        OccupancyGrid grid = RosMap.read(Path.of("../testdata/maps").resolve(map)).grid();
        byte[] npy;
        try (InputStream in = new GZIPInputStream(Files.newInputStream(
                Path.of("src/test/resources/golden/edt").resolve(golden + ".npy.gz")))) {
            npy = in.readAllBytes();
        }
        Npy.Array expected = Npy.read(npy, golden, ReadLimits.defaults());
        GridGeometry g = grid.geometry();
        assertEquals(g.rows(), expected.rows());
        assertEquals(g.cols(), expected.cols());
        DistanceField f = DistanceTransform.compute(grid);
        int[] ours = f.copyStoredValues();
        for (int i = 0; i < ours.length; i++) {
            if (ours[i] != (int) expected.doubles()[i]) {
                assertEquals((int) expected.doubles()[i], ours[i], map + " at (" + i / g.cols() + ", " + i % g.cols()
                        + ")");
            }
        }
    }
}
