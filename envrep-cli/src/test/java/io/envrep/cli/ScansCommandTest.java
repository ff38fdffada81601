package io.envrep.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.envrep.core.grid.CellState;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.WorldPoint;
import io.envrep.core.io.RosMap;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code envrep scans} on a generated log: a robot in a 6 m x 4 m room scanning its walls from two poses. */
class ScansCommandTest {

    @TempDir
    Path dir;

    /** Ranges of a 180-beam CARMEN scan (beam i at theta - 90 deg + i deg) from (x, y, theta) in the room. */
    static String roomScan(double x, double y, double theta) {
        StringBuilder sb = new StringBuilder("FLASER 180");
        for (int i = 0; i < 180; i++) {
            double a = theta - Math.PI / 2 + i * Math.PI / 180;
            double c = Math.cos(a);
            double s = Math.sin(a);
            double t = Double.POSITIVE_INFINITY;
            if (c > 1e-9) {
                t = Math.min(t, (6 - x) / c);
            } else if (c < -1e-9) {
                t = Math.min(t, -x / c);
            }
            if (s > 1e-9) {
                t = Math.min(t, (4 - y) / s);
            } else if (s < -1e-9) {
                t = Math.min(t, -y / s);
            }
            sb.append(' ').append(i == 45 ? 81.83 : Math.round(t * 1000) / 1000.0);
        }
        sb.append(' ').append(x).append(' ').append(y).append(' ').append(theta).append(' ').append(x).append(' ')
                .append(y).append(' ').append(theta).append(" 1.0 pippo 1.0\n");
        return sb.toString();
    }

    @Test
    void scans_roomLog_buildsItsWallsAndFreeInside() throws IOException {
        Path log = dir.resolve("room.log.gz");
        try (OutputStream out = new GZIPOutputStream(Files.newOutputStream(log))) {
            out.write(("# generated\n" + roomScan(2, 2, 0) + "ODOM 2 2 0 0 0 0 1 pippo 1\n" + roomScan(4, 2, Math.PI))
                    .getBytes(StandardCharsets.US_ASCII));
        }
        Path map = dir.resolve("room.yaml");
        DemoCommandTest.Result r = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                map.toString(), "--picture", dir.resolve("room.png").toString(), "--json");
        assertEquals(0, r.code(), r.err());
        JsonNode j = new ObjectMapper().readTree(r.out());
        assertEquals(2, j.get("scans").asInt());
        // a fixed key order, so that outputs diff cleanly from run to run
        java.util.List<String> originKeys = new java.util.ArrayList<>();
        j.get("origin").fieldNames().forEachRemaining(originKeys::add);
        assertEquals(java.util.List.of("x", "y", "yaw"), originKeys, r.out());
        OccupancyGrid grid = RosMap.read(map).grid();
        // the room's inside is free, its right wall (x = 6) occupied where the beams hit it
        var inside = grid.geometry().worldToCell(new WorldPoint(3.0, 2.02)).orElseThrow();
        assertEquals(CellState.FREE, grid.state(inside.row(), inside.col()));
        var wall = grid.geometry().worldToCell(new WorldPoint(6.0, 2.02)).orElseThrow();
        assertEquals(CellState.OCCUPIED, grid.state(wall.row(), wall.col()));
        assertTrue(j.get("occupied").asInt() > 100 && j.get("free").asInt() > 2000, r.out());
        assertTrue(Files.exists(dir.resolve("room.png")));
        // cut to the observed cells (the 6 m x 4 m room and its walls: 121 x 81 cells) plus 10 cells a side
        assertEquals(grid.geometry().rows(), j.get("rows").asInt());
        assertTrue(grid.geometry().cols() <= 123 + 20 && grid.geometry().rows() <= 83 + 20, r.out());
        Path tight = dir.resolve("tight.npy");
        DemoCommandTest.Result r0 = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                tight.toString(), "--margin", "0", "--json");
        assertEquals(0, r0.code(), r0.err());
        JsonNode j0 = new ObjectMapper().readTree(r0.out());
        assertEquals(j.get("rows").asInt() - 20, j0.get("rows").asInt());
        assertEquals(j.get("cols").asInt() - 20, j0.get("cols").asInt());
        assertEquals(j.get("free").asInt(), j0.get("free").asInt());
        assertEquals(j.get("occupied").asInt(), j0.get("occupied").asInt());
        // a margin wider than the growing grid's own (64 cells) is kept all the same
        DemoCommandTest.Result wide = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                dir.resolve("wide.npy").toString(), "--margin", "100", "--json");
        assertEquals(0, wide.code(), wide.err());
        JsonNode jw = new ObjectMapper().readTree(wide.out());
        assertEquals(j0.get("rows").asInt() + 200, jw.get("rows").asInt());
        assertEquals(j0.get("cols").asInt() + 200, jw.get("cols").asInt());
        DemoCommandTest.Result huge = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                dir.resolve("huge.npy").toString(), "--margin", "2000000000");
        assertEquals(3, huge.code(), huge.err());
        assertTrue(huge.err().startsWith("envrep: --margin: a margin of 2000000000 cells makes "), huge.err());
        assertTrue(Files.notExists(dir.resolve("huge.npy")));
        // one file named for both outputs is a usage error, and nothing is written
        DemoCommandTest.Result same = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                dir.resolve("same.png").toString(), "--picture", dir.resolve("same.png").toString());
        assertEquals(2, same.code(), same.err());
        assertTrue(same.err().contains("named for two outputs"), same.err());
        assertTrue(Files.notExists(dir.resolve("same.png")));
        // the same file through a link to its folder is the same file; a different one reached through ".." is not
        Files.createDirectories(dir.resolve("deep/sub"));
        Path link = Files.createSymbolicLink(dir.resolve("link"), dir.resolve("deep/sub"));
        DemoCommandTest.Result linked = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                dir.resolve("deep/sub/m.png").toString(), "--picture", link.resolve("m.png").toString());
        assertEquals(2, linked.code(), linked.err());
        DemoCommandTest.Result apart = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                link.resolve("../m.png").toString(), "--picture", dir.resolve("m.png").toString());
        assertEquals(0, apart.code(), apart.err());
        assertTrue(Files.exists(dir.resolve("deep/m.png")) && Files.exists(dir.resolve("m.png")));
        DemoCommandTest.Result bad = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                dir.resolve("bad.npy").toString(), "--margin", "-1");
        assertEquals(2, bad.code(), bad.err());
        assertTrue(bad.err().contains("--margin"), bad.err());
        assertTrue(Files.notExists(dir.resolve("bad.npy")));
    }

    @Test
    void scans_malformedLog_exitsDataErrorAndWritesNothing() throws IOException {
        Path log = dir.resolve("bad.log");
        Files.writeString(log, "FLASER 180 1 2 3\n");
        DemoCommandTest.Result r = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                dir.resolve("m.yaml").toString());
        assertEquals(3, r.code());
        assertEquals(log + ": line 1: FLASER with 180 readings needs 191 fields, got 5\n", r.err().replace("envrep: ",
                ""));
        assertFalse(Files.exists(dir.resolve("m.yaml")));
        Files.writeString(log, "# nothing\n");
        assertEquals(3, DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                dir.resolve("m.yaml").toString()).code());
        assertEquals(2, DemoCommandTest.run("scans", log.toString(), "--resolution", "-1", "--out",
                dir.resolve("m.yaml").toString()).code());
        // a pose the grid cannot take is named by its file and line
        Files.writeString(log, "# far away\n" + roomScan(2, 2, 0).replace(" 2.0 2.0 0.0 2.0 2.0 0.0 ",
                " 1e18 2.0 0.0 2.0 2.0 0.0 "));
        DemoCommandTest.Result far = DemoCommandTest.run("scans", log.toString(), "--resolution", "0.05", "--out",
                dir.resolve("m.yaml").toString());
        assertEquals(3, far.code(), far.err());
        assertTrue(far.err().startsWith("envrep: " + log + ": line 2: "), far.err());
        assertFalse(Files.exists(dir.resolve("m.yaml")));
    }
}
