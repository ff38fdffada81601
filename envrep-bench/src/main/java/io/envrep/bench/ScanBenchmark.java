package io.envrep.bench;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.Pose2D;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.io.CarmenLog;
import io.envrep.core.occupancy.LaserScan;
import io.envrep.core.occupancy.LogOddsGrid;
import io.envrep.core.occupancy.RayTracer;
import io.envrep.core.occupancy.SensorModel;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.AuxCounters;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Scan insertion throughput. The default log is shaped like the Intel one: 910 scans of 180 beams at 1 degree,
 * ranges up to about 25 m, simulated by raycasting in a generated 1024^2 office map at 0.05 m from poses 0.55 m
 * apart. {@code -p log=FILE} runs a real CARMEN log instead (for example the Intel log, which is not part of the
 * project). The score is logs per second; the {@code cellUpdates} counter is cell updates per second.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.Throughput)
@OutputTimeUnit(TimeUnit.SECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgsAppend = {"-Xmx4g"})
public class ScanBenchmark {

    /** A CARMEN log to insert instead of the simulated one. */
    @Param({""})
    public String log;

    /**
     * 0 (the default): a fresh growing grid; more: a preset square grid of this many metres a side centred on the
     * first scan's pose, so that beams leave it (as in a rolling window round a robot).
     */
    @Param({"0"})
    public double presetMeters;

    /** Ray traversal. */
    @Param({"EXACT", "BRESENHAM"})
    public RayTracer.Traversal traversal;

    private final List<LaserScan> scans = new ArrayList<>();

    /** Cell updates, reported as a rate. */
    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.OPERATIONS)
    public static class Counters {
        /** Cell updates made. */
        public long cellUpdates;
    }

    /** Builds or reads the scans once. */
    @Setup(Level.Trial)
    public void setUp() {
        if (!log.isEmpty()) {
            try {
                CarmenLog.read(Path.of(log), 50, (s, line) -> scans.add(s));
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
            return;
        }
        OccupancyGrid world = OfficeMaps.generate(1024, 0.05, 7L);
        GridGeometry g = world.geometry();
        Random random = new Random(910L);
        double x = 25;
        double y = 25;
        double heading = 0;
        while (scans.size() < 910) {
            heading += random.nextGaussian() * 0.3;
            double nx = x + 0.55 * Math.cos(heading);
            double ny = y + 0.55 * Math.sin(heading);
            var cell = g.worldToCell(new WorldPoint(nx, ny));
            if (cell.isEmpty() || world.state(cell.get().row(), cell.get().col()) != CellState.FREE
                    || RayTracer.firstHit(world, new WorldPoint(x, y), new WorldPoint(nx, ny)).isPresent()) {
                heading += Math.PI / 2;
                continue;
            }
            x = nx;
            y = ny;
            float[] ranges = new float[180];
            WorldPoint here = new WorldPoint(x, y);
            for (int i = 0; i < 180; i++) {
                double a = heading - Math.PI / 2 + i * Math.PI / 180;
                WorldPoint far = new WorldPoint(x + 25 * Math.cos(a), y + 25 * Math.sin(a));
                ranges[i] = RayTracer.firstHit(world, here, far).map(c -> {
                    WorldPoint w = g.cellCenter(c.row(), c.col());
                    return (float) Math.hypot(w.x() - here.x(), w.y() - here.y());
                }).orElse(81.83f);
            }
            scans.add(new LaserScan(new Pose2D(x, y, heading), -Math.PI / 2, Math.PI / 180, ranges, 50));
        }
    }

    /**
     * Inserts every scan into a fresh growing grid at 0.05 m (or the preset grid of {@link #presetMeters}).
     *
     * @param counters receives the number of cell updates
     * @return the grid
     */
    @Benchmark
    public LogOddsGrid insertLog(Counters counters) {
        LogOddsGrid grid;
        if (presetMeters > 0) {
            int n = (int) Math.ceil(presetMeters / 0.05);
            Pose2D first = scans.get(0).pose();
            grid = LogOddsGrid.of(new GridGeometry(n, n, 0.05, new Pose2D(first.x() - presetMeters / 2,
                    first.y() - presetMeters / 2, 0)), SensorModel.OCTOMAP);
        } else {
            grid = LogOddsGrid.growing(0.05, SensorModel.OCTOMAP);
        }
        long updates = 0;
        for (LaserScan s : scans) {
            updates += grid.insert(s, 0, traversal);
        }
        counters.cellUpdates += updates;
        return grid;
    }
}
