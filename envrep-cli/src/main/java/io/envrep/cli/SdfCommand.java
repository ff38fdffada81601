package io.envrep.cli;

import io.envrep.core.distance.DistanceTransform;
import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.io.Npy;
import io.envrep.core.io.SeedCsv;
import io.envrep.core.picture.GridPictures;
import io.envrep.core.sdf.SdfConvention;
import io.envrep.core.sdf.SignedDistanceField;
import java.io.OutputStreamWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code envrep sdf MAP --out FILE}: the signed distance field. */
@Command(name = "sdf", mixinStandardHelpOptions = true,
        description = "Computes the signed distance field in metres (+ in free space, - inside obstacles) and writes "
                + "it as .npy (float64), .csv (%%.6f, the seed's format) or .png (a picture with a colour bar).")
final class SdfCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "MAP", description = "the map (.yaml, .npy, .csv or .json)")
    private Path map;

    @Option(names = "--out", required = true, paramLabel = "FILE", description = "the .npy, .csv or .png to write")
    private Path out;

    @Mixin
    private MapInput input;

    @Option(names = "--metric", defaultValue = "euclidean", paramLabel = "NAME",
            description = "euclidean (exact, default), manhattan or chessboard")
    private DemoCommand.Metric metric;

    @Option(names = "--convention", defaultValue = "CENTER", paramLabel = "NAME",
            description = "center (cell centre to cell centre, scipy/bwdist; default) or boundary (to the cell "
                    + "border, grid_map)")
    private SdfConvention convention;

    @Option(names = "--unknown", defaultValue = "OCCUPIED", paramLabel = "AS",
            description = "count unknown cells as occupied (default) or free")
    private UnknownCells unknown;

    @Option(names = "--threads", defaultValue = "1", paramLabel = "N",
            description = "worker threads for the Euclidean kernel (default 1); the result does not depend on it")
    private int threads;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() {
        String ext = MapFiles.extension(out);
        if (!ext.equals("npy") && !ext.equals("csv") && !ext.equals("png")) {
            throw new CliException(CliException.USAGE, out + ": a signed distance field is written as .npy, .csv or "
                    + ".png, not ." + ext);
        }
        if (convention == SdfConvention.BOUNDARY && metric != DemoCommand.Metric.euclidean) {
            throw new CliException(CliException.USAGE, "--convention boundary: needs --metric euclidean, got "
                    + metric);
        }
        MapFiles.Loaded loaded = MapFiles.read(map, input);
        SignedDistanceField sdf = MapFiles.onMap(map, () -> Threads.run(threads, pool -> SignedDistanceField.compute(
                loaded.grid(), DistanceTransform.Options.of(metric.metric).withUnknownCells(unknown)
                        .withParallelism(pool), convention)));
        GridGeometry g = sdf.geometry();
        AtomicOutputs outputs = new AtomicOutputs();
        switch (ext) {
            case "npy":
                outputs.add(out, o -> Npy.writeDoubles(sdf.toMetersArray(), g.rows(), g.cols(), o));
                break;
            case "csv":
                outputs.add(out, o -> SeedCsv.writeField(sdf, new OutputStreamWriter(o, StandardCharsets.US_ASCII)));
                break;
            default:
                outputs.add(out, o -> GridPictures.writePng(GridPictures.signedDistance(sdf,
                        GridPictures.defaultPixelsPerCell(g)), o));
        }
        outputs.refuseOverwriting(loaded.files()).commit();
        return 0;
    }
}
