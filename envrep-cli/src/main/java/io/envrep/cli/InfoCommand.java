package io.envrep.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code envrep info MAP}: size, resolution, origin and cell counts. */
@Command(name = "info", mixinStandardHelpOptions = true,
        description = "Prints a map's size, resolution, origin and free / occupied / unknown cell counts.")
final class InfoCommand implements Callable<Integer> {

    @Spec
    private CommandSpec spec;

    @Parameters(index = "0", paramLabel = "MAP", description = "the map (.yaml, .npy, .csv or .json)")
    private Path map;

    @Mixin
    private MapInput input;

    @Option(names = "--json", description = "print one JSON object: rows, cols, resolution, origin {x, y, yaw}, "
            + "free, occupied, unknown")
    private boolean json;

    @Mixin
    private Verbosity verbosity;

    @Override
    public Integer call() throws Exception {
        OccupancyGrid grid = MapFiles.read(map, input).grid();
        GridGeometry g = grid.geometry();
        PrintWriter out = spec.commandLine().getOut();
        if (json) {
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("rows", g.rows());
            o.put("cols", g.cols());
            o.put("resolution", g.resolution());
            Map<String, Object> origin = new LinkedHashMap<>();
            origin.put("x", g.origin().x());
            origin.put("y", g.origin().y());
            origin.put("yaw", g.origin().yaw());
            o.put("origin", origin);
            o.put("free", grid.count(CellState.FREE));
            o.put("occupied", grid.count(CellState.OCCUPIED));
            o.put("unknown", grid.count(CellState.UNKNOWN));
            out.println(new ObjectMapper().writeValueAsString(o));
        } else {
            out.println("map: " + map);
            out.println("size: " + g.rows() + " rows x " + g.cols() + " cols (" + g.cellCount() + " cells), "
                    + PythonFloats.repr(Math.round(g.widthMeters() * 1e6) / 1e6) + " m x "
                    + PythonFloats.repr(Math.round(g.heightMeters() * 1e6) / 1e6) + " m");
            out.println("resolution: " + PythonFloats.repr(g.resolution()) + " m");
            out.println("origin: x " + PythonFloats.repr(g.origin().x()) + " m, y " + PythonFloats.repr(g.origin().y())
                    + " m, yaw " + PythonFloats.repr(g.origin().yaw()) + " rad");
            out.println("cells: free " + grid.count(CellState.FREE) + ", occupied " + grid.count(CellState.OCCUPIED)
                    + ", unknown " + grid.count(CellState.UNKNOWN));
        }
        out.flush();
        return 0;
    }
}
