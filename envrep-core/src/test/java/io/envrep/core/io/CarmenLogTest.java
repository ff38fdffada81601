package io.envrep.core.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.occupancy.LaserScan;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** CARMEN logs generated here (the real logs' licence is unclear, so they are not part of the project). */
class CarmenLogTest {

    @TempDir
    Path dir;

    static String flaser(int n, double range, double x, double y, double theta) {
        StringBuilder sb = new StringBuilder("FLASER ").append(n);
        for (int i = 0; i < n; i++) {
            sb.append(' ').append(range);
        }
        sb.append(' ').append(x).append(' ').append(y).append(' ').append(theta);
        sb.append(' ').append(x).append(' ').append(y).append(' ').append(theta);
        sb.append(" 12.5 pippo 12.5");
        return sb.toString();
    }

    @Test
    void read_gzipLog_yieldsTheFlaserScansWithCarmensAngles() throws IOException {
        Path log = dir.resolve("small.log.gz");
        try (OutputStream out = new GZIPOutputStream(Files.newOutputStream(log))) {
            String text = "# a comment\nPARAM robot_frontlaser_offset 0.0 0 pippo 0\n"
                    + flaser(180, 2.5, 1.0, 2.0, 0.5) + "\nODOM 1 2 0.5 0 0 0 0 pippo 0\nNEFF 30\n"
                    + flaser(360, 81.83, -1.0, 0.0, -3.1) + "\n";
            out.write(text.getBytes(StandardCharsets.US_ASCII));
        }
        List<LaserScan> scans = new ArrayList<>();
        List<Long> lines = new ArrayList<>();
        long n = CarmenLog.read(log, 50, (s, line) -> {
            scans.add(s);
            lines.add(line);
        });
        assertEquals(2, n);
        assertEquals(List.of(3L, 6L), lines);
        assertEquals(Math.PI / 180, scans.get(0).angleIncrement(), 1e-15);
        assertEquals(Math.PI / 360, scans.get(1).angleIncrement(), 1e-15);
        assertEquals(-Math.PI / 2, scans.get(0).angleMin());
        assertEquals(0.5, scans.get(0).pose().yaw());
        assertEquals(2.5f, scans.get(0).ranges()[179]);
        assertEquals(50, scans.get(1).rangeMax());
    }

    @Test
    void read_malformedFlaser_namesTheLineAndWhatWasExpected() throws IOException {
        Path log = dir.resolve("bad.log");
        Files.writeString(log, flaser(180, 1, 0, 0, 0) + "\n" + "FLASER 180 1 2 3\n");
        MapFormatException e = assertThrows(MapFormatException.class, () -> CarmenLog.read(log, 50, (s, l) -> { }));
        assertEquals(log + ": line 2: FLASER with 180 readings needs 191 fields, got 5", e.getMessage());
        Files.writeString(log, flaser(2, 1, 0, 0, 0).replace("FLASER 2 1.0", "FLASER 2 x"));
        e = assertThrows(MapFormatException.class, () -> CarmenLog.read(log, 50, (s, l) -> { }));
        assertTrue(e.getMessage().contains("line 1, field 3: 'x' is not a finite number"), e.getMessage());
        Files.writeString(log, "FLASER many 1 2\n");
        e = assertThrows(MapFormatException.class, () -> CarmenLog.read(log, 50, (s, l) -> { }));
        assertTrue(e.getMessage().contains("'many' is not an integer reading count"), e.getMessage());
        // a count beyond an int is reported as written, not wrapped round
        Files.writeString(log, "FLASER 999999999999 1 2 3\n");
        e = assertThrows(MapFormatException.class, () -> CarmenLog.read(log, 50, (s, l) -> { }));
        assertEquals(log + ": line 1: reading count 999999999999 out of range; expected 1..100000", e.getMessage());
        // tabs and leading spaces separate fields too: the field numbers stay right
        Files.writeString(log, "  FLASER\t2 1.0\tx 0 0 0 0 0 0 0 h 0\n");
        e = assertThrows(MapFormatException.class, () -> CarmenLog.read(log, 50, (s, l) -> { }));
        assertEquals(log + ": line 1, field 4: 'x' is not a finite number", e.getMessage());
        // a gzip that stops after its magic bytes is bad data naming the file, not an EOFException
        Path gz = log.resolveSibling("cut.log.gz");
        Files.write(gz, new byte[] {0x1f, (byte) 0x8b});
        e = assertThrows(MapFormatException.class, () -> CarmenLog.read(gz, 50, (s, l) -> { }));
        assertTrue(e.getMessage().startsWith(gz + ": corrupt or truncated compressed log: "), e.getMessage());
        // a log without line breaks is refused at the line limit, not read whole into memory
        Files.write(log, ("ODOM " + "9".repeat(CarmenLog.MAX_LINE_CHARS)).getBytes(StandardCharsets.US_ASCII));
        e = assertThrows(MapFormatException.class, () -> CarmenLog.read(log, 50, (s, l) -> { }));
        assertEquals(log + ": line 1: longer than " + CarmenLog.MAX_LINE_CHARS + " characters; a FLASER line of "
                + "100000 readings is far shorter", e.getMessage());
    }
}
