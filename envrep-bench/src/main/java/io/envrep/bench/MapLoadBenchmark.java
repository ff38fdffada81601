package io.envrep.bench;

import io.envrep.core.io.RosMap;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Loading a ROS map (YAML + PGM) against only reading its image's bytes. Run from the project root (the default map
 * is {@code testdata/maps/warehouse/warehouse.yaml}) or give {@code -p map=FILE.yaml}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class MapLoadBenchmark {

    /** The map YAML. */
    @Param({"testdata/maps/warehouse/warehouse.yaml"})
    public String map;

    /**
     * Reads and decodes the map into occupancy values.
     *
     * @return the map
     * @throws IOException if reading fails
     */
    @Benchmark
    public RosMap.Loaded readRosMap() throws IOException {
        return RosMap.read(Path.of(map));
    }

    /**
     * Only reads the image file's bytes (the floor for any loader).
     *
     * @return the bytes
     * @throws IOException if reading fails
     */
    @Benchmark
    public byte[] readImageBytes() throws IOException {
        Path yaml = Path.of(map);
        return Files.readAllBytes(yaml.resolveSibling(RosMap.readMetadata(yaml).image()));
    }
}
