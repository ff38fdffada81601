package io.envrep.cli;

import io.envrep.core.grid.Pose2D;
import io.envrep.core.io.ReadLimits;
import io.envrep.core.io.RosMap;
import picocli.CommandLine.Option;

/**
 * Options for reading a map file, shared by every command that reads one (a picocli mixin).
 */
final class MapInput {

    @Option(names = "--resolution", paramLabel = "METRES",
            description = "metres per cell, needed to read .csv and .npy maps (their files carry no frame)")
    Double resolution;

    @Option(names = "--origin", paramLabel = "X,Y,YAW", converter = PoseConverter.class,
            description = "pose of cell (0, 0)'s outer corner for .csv and .npy maps (default 0,0,0)")
    Pose2D origin = Pose2D.ORIGIN;

    @Option(names = "--rule", paramLabel = "RULE", defaultValue = "NAV2",
            description = "threshold rule for .yaml maps: nav2 (>=, <=; default) or ros1 (>, <)")
    RosMap.ThresholdRule rule;

    @Option(names = "--max-cells", paramLabel = "N",
            description = "refuse maps with more cells (default: what fits in an array and in the heap)")
    Long maxCells;

    ReadLimits limits() {
        if (maxCells == null) {
            return ReadLimits.defaults();
        }
        if (maxCells < 1 || maxCells > io.envrep.core.grid.GridGeometry.MAX_CELLS) {
            throw new CliException(CliException.USAGE, "--max-cells: must be in 1.."
                    + io.envrep.core.grid.GridGeometry.MAX_CELLS + ", got " + maxCells);
        }
        return new ReadLimits(maxCells);
    }

    /** Parses "x,y,yaw". */
    static final class PoseConverter implements picocli.CommandLine.ITypeConverter<Pose2D> {
        @Override
        public Pose2D convert(String value) {
            String[] parts = value.split(",", -1);
            if (parts.length != 3) {
                throw new picocli.CommandLine.TypeConversionException("expected x,y,yaw (three numbers), got '"
                        + value + "'");
            }
            try {
                return new Pose2D(Double.parseDouble(parts[0].trim()), Double.parseDouble(parts[1].trim()),
                        Double.parseDouble(parts[2].trim()));
            } catch (IllegalArgumentException e) {
                throw new picocli.CommandLine.TypeConversionException("expected x,y,yaw as finite numbers, got '"
                        + value + "'");
            }
        }
    }
}
