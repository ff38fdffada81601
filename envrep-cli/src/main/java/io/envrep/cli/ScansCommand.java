package io.envrep.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.io.CarmenLog;
import io.envrep.core.io.RosMap;
import io.envrep.core.occupancy.LogOddsGrid;
import io.envrep.core.occupancy.RayTracer;
import io.envrep.core.occupancy.SensorModel;
import io.envrep.core.picture.GridPictures;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code envrep scans LOG --resolution R --out MAP}: an occupancy map from a CARMEN laser log. */
@Command(name = "scans", mixinStandardHelpOptions = true,
        description = "Builds an occupancy map from the FLASER scans of a CARMEN log (.gz read directly) with the "
                + "seed's log-odds model and OctoMap's sensor model (hit 0.7, miss 0.4, clamping 0.1192 / 0.971): "
                + "misses along each beam, a hit at its end; a reading >= --range-max is a no-return beam that "
                + "clears up to --clear-range and marks nothing; a reading of 0 or below is invalid and ignored. The "
                + "grid grows to fit the scans and is written cut to the observed cells plus --margin.")
final class ScansCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "LOG", description = "the CARMEN log (plain or .gz)")
    private Path log;

    @Option(names = "--resolution", required = true, paramLabel = "METRES", description = "metres per cell")
    private double resolution;

    @Option(names = "--out", required = true, paramLabel = "MAP",
            description = "the map to write (.yaml with its .pgm, .npy, .csv, .json or .png)")
    private Path out;

    @Option(names = "--picture", paramLabel = "FILE.png", description = "also write a picture of the map")
    private Path picture;

    @Option(names = "--range-max", defaultValue = "50", paramLabel = "METRES",
            description = "readings at or above this are no-return beams (default 50: the no-return readings of "
                    + "the Intel, Freiburg 079 and ACES logs are about 81.8 m and 50 m)")
    private double rangeMax;

    @Option(names = "--clear-range", defaultValue = "0", paramLabel = "METRES",
            description = "how far a no-return beam clears free space (default 0: such beams are skipped; 20 to 30 "
                    + "clears through open doors and windows as well)")
    private double clearRange;

    @Option(names = "--traversal", defaultValue = "EXACT", paramLabel = "NAME",
            description = "ray cells: exact (every cell the beam passes, default) or bresenham (as nav2)")
    private RayTracer.Traversal traversal;

    @Option(names = "--margin", defaultValue = "10", paramLabel = "CELLS",
            description = "unobserved cells kept round the observed ones (default 10); the map is cut to the box of "
                    + "the observed cells plus this margin")
    private int margin;

    @Option(names = "--quiet", description = "no progress on stderr")
    private boolean quiet;

    @Option(names = "--json", description = "print one JSON summary object")
    private boolean json;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() throws Exception {
        if (!(resolution > 0) || !Double.isFinite(resolution)) {
            throw new ParameterException(spec.commandLine(), "--resolution: must be finite and > 0, got " + resolution);
        }
        if (!(rangeMax > 0) || !Double.isFinite(rangeMax)) {
            throw new ParameterException(spec.commandLine(), "--range-max: must be finite and > 0, got " + rangeMax);
        }
        if (!(clearRange >= 0) || !Double.isFinite(clearRange)) {
            throw new ParameterException(spec.commandLine(), "--clear-range: must be finite and >= 0, got "
                    + clearRange);
        }
        if (margin < 0) {
            throw new ParameterException(spec.commandLine(), "--margin: must be >= 0 cells, got " + margin);
        }
        MapFiles.requireGridOutput(out);
        if (picture != null && !MapFiles.extension(picture).equals("png")) {
            throw new ParameterException(spec.commandLine(), "--picture: " + picture + " must be a .png file");
        }
        LogOddsGrid grid = LogOddsGrid.growing(resolution, SensorModel.OCTOMAP);
        boolean progress = !quiet && Verbosity.stderrIsTerminal();
        PrintWriter err = spec.commandLine().getErr();
        long start = System.nanoTime();
        long[] updates = {0};
        long scans;
        try {
            scans = CarmenLog.read(log, rangeMax, (scan, line) -> {
                try {
                    updates[0] += grid.insert(scan, clearRange, traversal);
                } catch (IllegalArgumentException | IllegalStateException e) {
                    // a pose or range the grid cannot take (too far, too many cells at this resolution)
                    throw new CliException(CliException.DATA, log + ": line " + line + ": " + e.getMessage(), e);
                }
                if (progress && updates[0] > 0 && line % 500 == 0) {
                    err.print("\rscans: line " + line + ", " + (System.nanoTime() - start) / 1_000_000 + " ms");
                    err.flush();
                }
            });
        } catch (NoSuchFileException e) {
            throw new CliException(CliException.FAILED, log + ": no such file");
        } catch (java.util.zip.ZipException | java.io.EOFException e) {
            throw new CliException(CliException.DATA, log + ": corrupt or truncated compressed log: " + e.getMessage());
        } catch (IOException e) {
            throw new CliException(CliException.FAILED, log + ": cannot read: " + e.getMessage(), e);
        } finally {
            if (progress) {
                // end the progress line, also before an error's line
                err.println();
                err.flush();
            }
        }
        if (scans == 0) {
            throw new CliException(CliException.DATA, log + ": no FLASER lines; expected a CARMEN laser log");
        }
        OccupancyGrid map;
        try {
            map = grid.trimmed(margin).toGrid();
        } catch (IllegalArgumentException e) {
            throw new CliException(CliException.DATA, "--margin: " + e.getMessage(), e);
        }
        AtomicOutputs outputs = new AtomicOutputs();
        MapFiles.addGrid(outputs, out, OccupancyValues.of(map), RosMap.Mode.TRINARY, RosMap.ImageFormat.PGM);
        if (picture != null) {
            outputs.add(picture, o -> GridPictures.writePng(GridPictures.occupancy(map,
                    GridPictures.defaultPixelsPerCell(map.geometry())), o));
        }
        outputs.refuseOverwriting(java.util.List.of(log)).commit();
        long millis = (System.nanoTime() - start) / 1_000_000;
        GridGeometry g = map.geometry();
        PrintWriter stdout = spec.commandLine().getOut();
        if (json) {
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("scans", scans);
            o.put("cell_updates", updates[0]);
            o.put("rows", g.rows());
            o.put("cols", g.cols());
            // (insertion order, as info --json: Map.of iterates in an order that changes from run to run)
            Map<String, Object> origin = new LinkedHashMap<>();
            origin.put("x", g.origin().x());
            origin.put("y", g.origin().y());
            origin.put("yaw", g.origin().yaw());
            o.put("origin", origin);
            o.put("free", map.count(CellState.FREE));
            o.put("occupied", map.count(CellState.OCCUPIED));
            o.put("unknown", map.count(CellState.UNKNOWN));
            o.put("millis", millis);
            stdout.println(new ObjectMapper().writeValueAsString(o));
        } else if (!quiet) {
            stdout.println("scans: " + scans + ", cell updates: " + updates[0] + ", map: " + g.rows() + " x " + g.cols()
                    + " cells, " + millis + " ms");
        }
        stdout.flush();
        return 0;
    }
}
