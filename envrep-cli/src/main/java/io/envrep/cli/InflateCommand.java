package io.envrep.cli;

import io.envrep.core.distance.UnknownCells;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.inflation.CollisionRule;
import io.envrep.core.inflation.DiscInflation;
import io.envrep.core.io.RosMap;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code envrep inflate MAP --radius R --out FILE}: C-space obstacles of a disc robot. */
@Command(name = "inflate", mixinStandardHelpOptions = true,
        description = "Inflates the obstacles for a disc robot: a cell is occupied iff sdf < R (the seed's rule). "
                + "Writes .yaml, .npy, .csv, .json or a .png picture.")
final class InflateCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "MAP", description = "the map (.yaml, .npy, .csv or .json)")
    private Path map;

    @Option(names = "--radius", required = true, paramLabel = "METRES", description = "the robot radius in metres")
    private double radius;

    @Option(names = "--out", required = true, paramLabel = "FILE", description = "the file to write")
    private Path out;

    @Option(names = "--conservative", description = "add the sqrt(2)/2 cell discretisation margin (seed Problem 3), so "
            + "that every point closer than R to the true obstacles is blocked")
    private boolean conservative;

    @Option(names = "--closed", description = "block cells at exactly R too (sdf <= R, the seed's Problem 1)")
    private boolean closed;

    @Option(names = "--unknown", defaultValue = "OCCUPIED", paramLabel = "AS",
            description = "count unknown cells as occupied (default) or free")
    private UnknownCells unknown;

    @Option(names = "--image-format", defaultValue = "PGM", paramLabel = "FORMAT",
            description = "for .yaml output: pgm (default) or png")
    private RosMap.ImageFormat imageFormat;

    @Mixin
    private MapInput input;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() {
        if (!Double.isFinite(radius) || radius < 0) {
            throw new ParameterException(spec.commandLine(), "--radius: must be a finite number of metres >= 0, got "
                    + radius);
        }
        MapFiles.Loaded loaded = MapFiles.read(map, input);
        OccupancyGrid inflated = MapFiles.onMap(map, () -> DiscInflation.inflate(loaded.grid(),
                new DiscInflation.Options(radius, closed ? CollisionRule.CLOSED : CollisionRule.OPEN, conservative),
                unknown));
        AtomicOutputs outputs = new AtomicOutputs();
        MapFiles.addGrid(outputs, out, OccupancyValues.of(inflated), RosMap.Mode.TRINARY, imageFormat);
        outputs.refuseOverwriting(loaded.files()).commit();
        return 0;
    }
}
