package io.envrep.core.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.envrep.core.grid.CellState;
import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import io.envrep.core.grid.OccupancyValues;
import io.envrep.core.grid.Pose2D;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

class NpyTest {

    @Test
    void grid_roundTrips_andHeaderIsWhatNumpyWrites() throws IOException {
        OccupancyGrid g = OccupancyGrid.builder(GridGeometry.of(2, 3, 0.05)).set(0, 1, CellState.OCCUPIED)
                .set(1, 2, CellState.UNKNOWN).build();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        Npy.writeGrid(g, out);
        byte[] b = out.toByteArray();
        assertEquals(128 + 6, b.length); // numpy pads the header to a multiple of 64 bytes
        String header = new String(b, 10, 118, StandardCharsets.ISO_8859_1);
        assertTrue(header.startsWith("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3), }"), header);
        assertEquals('\n', header.charAt(117));
        assertEquals(g, Npy.readGrid(b, "g.npy", ReadLimits.defaults(), 0.05, Pose2D.ORIGIN));
    }

    @Test
    void doublesAndInt8_roundTrip() throws IOException {
        double[] v = {0.5, -1.25, Double.POSITIVE_INFINITY, 3e-9};
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        Npy.writeDoubles(v, 2, 2, out);
        Npy.Array a = Npy.read(out.toByteArray(), "f.npy", ReadLimits.defaults());
        assertEquals(Npy.DType.FLOAT64, a.dtype());
        assertArrayEquals(v, a.doubles());
        OccupancyValues ros = OccupancyValues.of(GridGeometry.of(1, 3, 1), new byte[] {-1, 0, 100});
        out.reset();
        Npy.writeValues(ros, out);
        OccupancyGrid grid = Npy.readGrid(out.toByteArray(), "v.npy", ReadLimits.defaults(), 1, Pose2D.ORIGIN);
        assertEquals(CellState.UNKNOWN, grid.state(0, 0));
        assertEquals(CellState.OCCUPIED, grid.state(0, 2));
    }

    @Test
    void fortranOrder_isTransposedIntoRowMajor() {
        String dict = "{'descr': '|u1', 'fortran_order': True, 'shape': (2, 3), }";
        byte[] h = npyHeader(dict);
        byte[] data = Arrays.copyOf(h, h.length + 6);
        byte[] columnMajor = {0, 1, 1, 0, 0, 255 - 256};
        System.arraycopy(columnMajor, 0, data, h.length, 6);
        OccupancyGrid g = Npy.readGrid(data, "f.npy", ReadLimits.defaults(), 1, Pose2D.ORIGIN);
        // column-major (0,0)=0 (1,0)=1 (0,1)=1 (1,1)=0 (0,2)=0 (1,2)=255
        assertEquals(CellState.OCCUPIED, g.state(1, 0));
        assertEquals(CellState.OCCUPIED, g.state(0, 1));
        assertEquals(CellState.UNKNOWN, g.state(1, 2));
    }

    @Test
    void malformed_isRefusedWithFileAndWhat() {
        assertTrue(assertThrows(MapFormatException.class, () -> Npy.read(new byte[] {1, 2, 3}, "x.npy",
                ReadLimits.defaults())).getMessage().startsWith("x.npy: byte 0: not a .npy file"));
        byte[] threeD = npyHeader("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3, 4), }");
        assertTrue(assertThrows(MapFormatException.class, () -> Npy.read(threeD, "x.npy", ReadLimits.defaults()))
                .getMessage().contains("not a 2-D shape"));
        byte[] maybe = npyHeader("{'descr': '|u1', 'fortran_order': 'maybe', 'shape': (2, 3), }");
        String m = assertThrows(MapFormatException.class, () -> Npy.read(maybe, "x.npy", ReadLimits.defaults()))
                .getMessage();
        assertTrue(m.startsWith("x.npy: header: 'fortran_order' is not in NumPy's form ('fortran_order': False or "
                + "True) in {"), m);
        byte[] quoted = npyHeader("{\"descr\": \"|u1\", 'fortran_order': False, 'shape': (2, 3), }");
        m = assertThrows(MapFormatException.class, () -> Npy.read(quoted, "x.npy", ReadLimits.defaults()))
                .getMessage();
        assertTrue(m.startsWith("x.npy: header: 'descr' is not in NumPy's form"), m);
        byte[] truncated = npyHeader("{'descr': '|u1', 'fortran_order': False, 'shape': (20, 30), }");
        assertTrue(assertThrows(MapFormatException.class, () -> Npy.read(truncated, "x.npy", ReadLimits.defaults()))
                .getMessage().contains("truncated data: 20 x 30 |u1 needs 600 bytes"));
        byte[] huge = npyHeader("{'descr': '<f8', 'fortran_order': False, 'shape': (100000, 100000), }");
        assertTrue(assertThrows(MapFormatException.class, () -> Npy.read(huge, "x.npy", new ReadLimits(1000)))
                .getMessage().contains("exceeds the limit of 1000 cells"));
        byte[] complex = npyHeader("{'descr': '<c16', 'fortran_order': False, 'shape': (1, 1), }");
        assertTrue(assertThrows(MapFormatException.class, () -> Npy.read(complex, "x.npy", ReadLimits.defaults()))
                .getMessage().contains("dtype '<c16' is not supported"));
    }

    private static byte[] npyHeader(String dict) {
        StringBuilder s = new StringBuilder(dict);
        while ((10 + s.length() + 1) % 64 != 0) {
            s.append(' ');
        }
        s.append('\n');
        byte[] d = s.toString().getBytes(StandardCharsets.ISO_8859_1);
        byte[] h = new byte[10 + d.length];
        h[0] = (byte) 0x93;
        System.arraycopy("NUMPY".getBytes(StandardCharsets.US_ASCII), 0, h, 1, 5);
        h[6] = 1;
        h[8] = (byte) d.length;
        System.arraycopy(d, 0, h, 10, d.length);
        return h;
    }
}
