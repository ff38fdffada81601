package io.envrep.cli;

import io.envrep.geometry.io.GeometryFiles;
import io.envrep.geometry.vector.GridVectorizer;
import java.io.OutputStreamWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.locationtech.jts.geom.Geometry;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code envrep vectorize MAP [--simplify TOL] [--segments] --out FILE}: the occupied cells' outline as polygons, or
 * as its boundary segments.
 */
@Command(name = "vectorize", mixinStandardHelpOptions = true,
        description = "Writes the outline of a map's occupied cells as polygons with holes (.geojson or .wkt). "
                + "Without --simplify, rasterising the result by cell centres gives the occupied cells back exactly. "
                + "With --segments, writes the outline's rings (shells and holes) instead, as a MultiLineString of "
                + "maximal straight pieces: a segment map.")
final class VectorizeCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "MAP", description = "the map (.yaml, .npy, .csv or .json)")
    private Path map;

    @Option(names = "--simplify", defaultValue = "0", paramLabel = "METRES",
            description = "simplification tolerance (JTS TopologyPreservingSimplifier; default 0: exact)")
    private double tolerance;

    @Option(names = "--segments", description = "write the (simplified) boundary rings as a MultiLineString "
            + "instead of polygons")
    private boolean segments;

    @Option(names = "--out", required = true, paramLabel = "FILE", description = "the .geojson or .wkt to write")
    private Path out;

    @Mixin
    private MapInput input;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() {
        if (!(tolerance >= 0) || !Double.isFinite(tolerance)) {
            throw new ParameterException(spec.commandLine(), "--simplify: must be finite and >= 0, got " + tolerance);
        }
        String ext = MapFiles.extension(out);
        if (!ext.equals("geojson") && !ext.equals("wkt")) {
            throw new CliException(CliException.USAGE, out + ": " + (segments ? "segments" : "polygons")
                    + " are written as .geojson or .wkt, not ." + ext);
        }
        MapFiles.Loaded loaded = MapFiles.read(map, input);
        Geometry outline = segments ? GridVectorizer.boundaries(loaded.grid(), tolerance)
                : GridVectorizer.vectorize(loaded.grid(), tolerance);
        new AtomicOutputs()
                .add(out, o -> GeometryFiles.write(outline, out.getFileName().toString(),
                        new OutputStreamWriter(o, StandardCharsets.UTF_8)))
                .refuseOverwriting(loaded.files()).commit();
        return 0;
    }
}
