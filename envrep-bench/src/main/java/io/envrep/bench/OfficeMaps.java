package io.envrep.bench;

import io.envrep.core.grid.GridGeometry;
import io.envrep.core.grid.OccupancyGrid;
import java.util.Random;

/**
 * Generated office-like maps for benchmarks: outer walls, an 8 x 8 grid of rooms whose interior walls have a door
 * gap in every segment, and furniture (rectangles) in the rooms until 15 % of the cells are occupied.
 * Deterministic for a given size and seed.
 */
public final class OfficeMaps {

    /** The fraction of occupied cells the furniture fills up to. */
    static final double TARGET_OCCUPIED = 0.15;

    private OfficeMaps() {
    }

    /**
     * A square office map.
     *
     * @param size       cells per side, {@code >= 64}
     * @param resolution metres per cell
     * @param seed       the random seed
     * @return the map
     */
    public static OccupancyGrid generate(int size, double resolution, long seed) {
        if (size < 64) {
            throw new IllegalArgumentException("office map size must be >= 64 cells, got " + size);
        }
        Random random = new Random(seed);
        OccupancyGrid.Builder builder = OccupancyGrid.builder(GridGeometry.of(size, size, resolution));
        Canvas canvas = new Canvas(builder.codesView(), size);
        int wall = Math.max(2, size / 256);
        int last = size - 1;
        canvas.fill(0, 0, wall - 1, last);
        canvas.fill(last - wall + 1, 0, last, last);
        canvas.fill(0, 0, last, wall - 1);
        canvas.fill(0, last - wall + 1, last, last);
        int rooms = 8;
        int room = size / rooms;
        int door = Math.max(4, size / 48);
        for (int k = 1; k < rooms; k++) {
            int line = k * room + random.nextInt(room / 4) - room / 8;
            for (int s = 0; s < rooms; s++) {
                int from = s * room;
                int to = Math.min(last, from + room - 1);
                int gap = from + 2 * wall + random.nextInt(Math.max(1, room - 4 * wall - door));
                // horizontal wall (rows line..line+wall-1) and vertical wall (the same columns), door left open
                canvas.fill(line, from, line + wall - 1, gap - 1);
                canvas.fill(line, gap + door, line + wall - 1, to);
                canvas.fill(from, line, gap - 1, line + wall - 1);
                canvas.fill(gap + door, line, to, line + wall - 1);
            }
        }
        long target = (long) (TARGET_OCCUPIED * size * size);
        int small = Math.max(2, size / 100);
        int large = Math.max(small + 1, size / 30);
        while (canvas.occupied < target) {
            int h = small + random.nextInt(large - small);
            int w = small + random.nextInt(large - small);
            int r = wall + random.nextInt(size - 2 * wall - h);
            int c = wall + random.nextInt(size - 2 * wall - w);
            canvas.fill(r, c, r + h - 1, c + w - 1);
        }
        return builder.build();
    }

    /** Fills rectangles in the code array and counts the occupied cells. */
    private static final class Canvas {
        final byte[] codes;
        final int size;
        long occupied;

        Canvas(byte[] codes, int size) {
            this.codes = codes;
            this.size = size;
        }

        void fill(int r0, int c0, int r1, int c1) {
            for (int r = Math.max(0, r0); r <= Math.min(size - 1, r1); r++) {
                for (int c = Math.max(0, c0); c <= Math.min(size - 1, c1); c++) {
                    int i = r * size + c;
                    if (codes[i] == 0) {
                        codes[i] = 1;
                        occupied++;
                    }
                }
            }
        }
    }
}
