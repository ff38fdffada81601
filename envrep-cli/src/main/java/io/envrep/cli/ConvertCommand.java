package io.envrep.cli;

import io.envrep.core.io.RosMap;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code envrep convert IN OUT}: between map formats. */
@Command(name = "convert", mixinStandardHelpOptions = true,
        description = "Converts a map between formats, chosen by the file extensions (.yaml, .npy, .csv, .json; "
                + ".png writes a picture).")
final class ConvertCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "IN", description = "the map to read")
    private Path in;

    @Parameters(index = "1", paramLabel = "OUT", description = "the file to write")
    private Path out;

    @Mixin
    private MapInput input;

    @Option(names = "--mode", defaultValue = "TRINARY", paramLabel = "MODE",
            description = "for .yaml output: trinary (map_saver, default), scale or raw")
    private RosMap.Mode mode;

    @Option(names = "--image-format", paramLabel = "FORMAT",
            description = "for .yaml output: pgm (the default) or png (the default for --mode scale, as nav2: "
                    + "its unknown cells are transparent pixels)")
    private RosMap.ImageFormat imageFormat;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() {
        MapFiles.Loaded map = MapFiles.read(in, input);
        AtomicOutputs outputs = new AtomicOutputs();
        RosMap.ImageFormat format = imageFormat != null ? imageFormat
                : mode == RosMap.Mode.SCALE ? RosMap.ImageFormat.PNG : RosMap.ImageFormat.PGM;
        MapFiles.addGrid(outputs, out, map.values(), mode, format);
        outputs.refuseOverwriting(map.files()).commit();
        return 0;
    }
}
