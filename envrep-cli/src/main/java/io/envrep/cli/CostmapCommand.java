package io.envrep.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.costmap.CostGrid;
import io.envrep.core.costmap.Footprint;
import io.envrep.core.costmap.InflationLayer;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.io.Npy;
import io.envrep.core.io.RosMap;
import io.envrep.core.picture.GridPictures;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code envrep costmap}: nav2 inflation-layer costs. */
@Command(name = "costmap", mixinStandardHelpOptions = true,
        description = "Computes nav2 inflation-layer costs 0..255 (254 lethal, 253 inscribed, "
                + "252 exp(-k (d - R_in)) decay out to ceil(inflation radius / resolution) cells, 255 unknown) and "
                + "writes .npy (uint8), .csv, .yaml / .json (as nav2's costmap publisher's OccupancyGrid values) or a "
                + ".png picture.")
final class CostmapCommand implements Callable<Integer> {

    /** Exactly one way to give the inscribed radius. */
    static final class Robot {
        @Option(names = "--inscribed-radius", required = true, paramLabel = "METRES",
                description = "the inscribed radius directly")
        Double inscribed;

        @Option(names = "--robot-radius", required = true, paramLabel = "METRES",
                description = "nav2 robot_radius: a 16-gon, padded by --footprint-padding")
        Double robotRadius;

        @Option(names = "--footprint", required = true, paramLabel = "X,Y;X,Y;...",
                description = "nav2 footprint polygon in the robot frame (metres), padded by --footprint-padding")
        String footprint;
    }

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "MAP", description = "the map (.yaml, .npy, .csv or .json)")
    private Path map;

    @Option(names = "--inflation-radius", required = true, paramLabel = "METRES",
            description = "nav2 inflation_radius (default in nav2: 0.55)")
    private double inflationRadius;

    @Option(names = "--cost-scaling", required = true, paramLabel = "K",
            description = "nav2 cost_scaling_factor (default in nav2: 10)")
    private double costScaling;

    @ArgGroup(exclusive = true, multiplicity = "1")
    private Robot robot;

    @Option(names = "--footprint-padding", defaultValue = "0.01", paramLabel = "METRES",
            description = "nav2 footprint_padding for --robot-radius and --footprint (default 0.01)")
    private double padding;

    @Option(names = "--track-unknown", description = "nav2 track_unknown_space: unknown cells stay 255 (else free)")
    private boolean trackUnknown;

    @Option(names = "--inflate-unknown", description = "nav2 inflate_unknown: unknown cells take any positive cost")
    private boolean inflateUnknown;

    @Option(names = "--inflate-around-unknown", description = "nav2 inflate_around_unknown: inflate from unknown "
            + "cells too")
    private boolean inflateAroundUnknown;

    @Option(names = "--out", required = true, paramLabel = "FILE", description = "the file to write")
    private Path out;

    @Option(names = "--json", description = "print one JSON summary object")
    private boolean json;

    @Mixin
    private MapInput input;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() throws Exception {
        double inscribed = inscribedRadius();
        InflationLayer.Options options;
        try {
            options = new InflationLayer.Options(inflationRadius, costScaling, inscribed, inflateUnknown,
                    inflateAroundUnknown);
        } catch (IllegalArgumentException e) {
            // name the option the library's message is about
            String m = e.getMessage();
            throw new ParameterException(spec.commandLine(), (m.startsWith("cost scaling") ? "--cost-scaling: "
                    : m.startsWith("inscribed") ? "--inscribed-radius: " : "--inflation-radius: ") + m);
        }
        MapFiles.Loaded loaded = MapFiles.read(map, input);
        CostGrid costs = MapFiles.onMap(map, () -> InflationLayer.inflate(CostGrid.fromOccupancy(loaded.grid(),
                trackUnknown), options));
        GridGeometry g = costs.geometry();
        AtomicOutputs outputs = new AtomicOutputs();
        String ext = MapFiles.extension(out);
        switch (ext) {
            case "npy":
                outputs.add(out, o -> Npy.writeBytes(costs.costsView(), g.rows(), g.cols(), Npy.DType.UINT8, o));
                break;
            case "csv":
                outputs.add(out, o -> io.envrep.core.io.SeedCsv.writeUnsigned(costs.costsView(), g.rows(), g.cols(),
                        new OutputStreamWriter(o, StandardCharsets.US_ASCII)));
                break;
            case "png":
                outputs.add(out, o -> GridPictures.writePng(GridPictures.costs(costs,
                        GridPictures.defaultPixelsPerCell(g)), o));
                break;
            case "yaml":
            case "yml":
                MapFiles.addGrid(outputs, out, costs.toOccupancyValues(), RosMap.Mode.RAW, RosMap.ImageFormat.PGM);
                break;
            case "json":
                outputs.add(out, o -> OccupancyGridJson.write(costs.toOccupancyValues(), o));
                break;
            default:
                throw new CliException(CliException.USAGE, out + ": a costmap is written as .npy, .csv, .yaml, .json "
                        + "or .png, not ." + ext);
        }
        outputs.refuseOverwriting(loaded.files()).commit();
        if (json) {
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("rows", g.rows());
            o.put("cols", g.cols());
            o.put("inscribed_radius", inscribed);
            o.put("cell_inflation_radius", InflationLayer.cellRadius(inflationRadius, g.resolution()));
            o.put("lethal", costs.count(CostGrid.LETHAL));
            o.put("inscribed", costs.count(CostGrid.INSCRIBED));
            o.put("unknown", costs.count(CostGrid.NO_INFORMATION));
            o.put("free", costs.count(CostGrid.FREE));
            PrintWriter stdout = spec.commandLine().getOut();
            stdout.println(new ObjectMapper().writeValueAsString(o));
            stdout.flush();
        }
        return 0;
    }

    private double inscribedRadius() {
        if (robot.inscribed != null) {
            if (!(robot.inscribed >= 0) || !Double.isFinite(robot.inscribed)) {
                throw new ParameterException(spec.commandLine(), "--inscribed-radius: must be finite and >= 0, got "
                        + robot.inscribed);
            }
            return robot.inscribed;
        }
        Footprint f;
        try {
            f = robot.robotRadius != null ? Footprint.ofRadius(robot.robotRadius)
                    : new Footprint(parseFootprint(robot.footprint));
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), (robot.robotRadius != null ? "--robot-radius: "
                    : "--footprint: ") + e.getMessage());
        }
        try {
            return f.padded(padding).inscribedRadius();
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), "--footprint-padding: " + e.getMessage());
        }
    }

    private static List<WorldPoint> parseFootprint(String text) {
        List<WorldPoint> v = new ArrayList<>();
        for (String pair : text.split(";")) {
            String[] xy = pair.split(",");
            if (xy.length != 2) {
                throw new IllegalArgumentException("expected x,y;x,y;... with at least 3 vertices, got '" + text + "'");
            }
            try {
                v.add(new WorldPoint(Double.parseDouble(xy[0].trim()), Double.parseDouble(xy[1].trim())));
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("'" + pair + "' is not a vertex x,y of two numbers");
            }
        }
        return v;
    }
}
