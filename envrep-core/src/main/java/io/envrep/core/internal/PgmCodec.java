package io.envrep.core.internal;

import io.envrep.core.io.MapFormatException;
import io.envrep.core.io.ReadLimits;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * Netpbm grey maps (PGM): binary P5 and plain P2, 8-bit ({@code maxval <= 255}) and 16-bit big-endian
 * ({@code maxval <= 65535}), comments ({@code #} to the end of the line) between header tokens. Hardened: every
 * number is bounded, the size is checked against {@link ReadLimits} before the raster is allocated, and a
 * truncated raster or a sample above {@code maxval} is reported with its byte offset.
 */
public final class PgmCodec {

    /** How much of a file {@link #read} reads first, for the header. */
    private static final int HEAD_BYTES = 4096;
    /** About how many bytes of a streamed raster are read at a time (whole rows, at least one). */
    private static final int CHUNK_BYTES = 65536;

    private PgmCodec() {
    }

    /**
     * Decodes a PGM file held in memory.
     *
     * @param data   the file's bytes; not modified
     * @param source the file name, for messages
     * @param limits the size limit
     * @return the image
     * @throws MapFormatException if the bytes are not a valid PGM within the limits
     */
    public static GreyImage decode(byte[] data, String source, ReadLimits limits) {
        Cursor in = new Cursor(data, source);
        if (data.length < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '2')) {
            throw new MapFormatException(source + ": byte 0: not a PGM file; expected the magic number P5 or P2");
        }
        boolean plain = data[1] == '2';
        in.pos = 2;
        long width = in.headerNumber("width");
        long sizeAt = in.tokenStart;
        long height = in.headerNumber("height");
        limits.check(source + ": byte " + sizeAt + ": header", width, height);
        long maxValue = in.headerNumber("maxval");
        if (maxValue < 1 || maxValue > 65535) {
            throw new MapFormatException(source + ": byte " + in.tokenStart + ": maxval " + maxValue
                    + " out of range; expected 1..65535");
        }
        int n = (int) (width * height);
        char[] samples;
        if (plain) {
            // each sample takes a digit and a whitespace byte before it at least: refuse a short file before
            // allocating for the size its header claims
            long have = data.length - in.pos;
            if (have < 2L * n) {
                throw new MapFormatException(source + ": truncated raster: " + width + " x " + height + " plain "
                        + "samples need at least " + 2L * n + " bytes after maxval (byte " + in.pos + "), got "
                        + have);
            }
            samples = new char[n];
            for (int i = 0; i < n; i++) {
                long v = in.rasterNumber(i, n);
                if (v > maxValue) {
                    throw new MapFormatException(source + ": byte " + in.tokenStart + ": sample " + v
                            + " exceeds maxval " + maxValue);
                }
                samples[i] = (char) v;
            }
        } else {
            // exactly one whitespace byte separates maxval from the raster
            if (in.pos >= data.length || !isSpace(data[in.pos])) {
                throw new MapFormatException(source + ": byte " + in.pos
                        + ": expected one whitespace byte after maxval, then the raster");
            }
            in.pos++;
            int bytesPerSample = maxValue < 256 ? 1 : 2;
            long need = (long) n * bytesPerSample;
            long have = data.length - in.pos;
            if (have < need) {
                throw new MapFormatException(source + ": truncated raster: " + width + " x " + height + " at "
                        + bytesPerSample + " byte(s) per sample needs " + need + " bytes after the header (byte "
                        + in.pos + "), got " + have);
            }
            int p = in.pos;
            if (bytesPerSample == 1) {
                // 8-bit: the samples stay in the file's bytes; only a maxval below 255 needs a check
                if (maxValue < 255) {
                    for (int i = 0; i < n; i++) {
                        if ((data[p + i] & 0xFF) > maxValue) {
                            throw new MapFormatException(source + ": byte " + (p + i) + ": sample "
                                    + (data[p + i] & 0xFF) + " exceeds maxval " + maxValue);
                        }
                    }
                }
                return new GreyImage((int) width, (int) height, (int) maxValue, null, data, p, null);
            }
            samples = new char[n];
            for (int i = 0; i < n; i++) {
                samples[i] = (char) (((data[p + 2 * i] & 0xFF) << 8) | (data[p + 2 * i + 1] & 0xFF));
                if (samples[i] > maxValue) {
                    throw new MapFormatException(source + ": byte " + (p + 2L * i) + ": sample " + (int) samples[i]
                            + " exceeds maxval " + maxValue);
                }
            }
        }
        return new GreyImage((int) width, (int) height, (int) maxValue, samples, null, 0, null);
    }

    /**
     * Reads and decodes a PGM file. A binary 8-bit raster is read from the file straight into an array of its own
     * (the result's {@code bytes} at offset 0, exactly {@code width * height} long, owned by the caller, who may
     * overwrite it); every other file, and every malformed one, is decoded by {@link #decode} from the whole file,
     * with the same results and messages.
     *
     * @param file   the file
     * @param limits the size limit
     * @return the image
     * @throws IOException        if the file cannot be read
     * @throws MapFormatException if the file is not a valid PGM within the limits
     */
    public static GreyImage read(Path file, ReadLimits limits) throws IOException {
        return read(file, limits, null);
    }

    /** Receives the raster of an 8-bit binary PGM a chunk of whole rows at a time, top row first. */
    @FunctionalInterface
    public interface RowSink {
        /**
         * Takes rows {@code [firstRow, firstRow + rowCount)}, row {@code firstRow + k} at
         * {@code chunk[k * width]}; the chunk is reused for the next rows.
         *
         * @param chunk    the rows' samples, each at most maxval
         * @param firstRow the first row's index (0 = the top row)
         * @param rowCount how many rows
         */
        void rows(byte[] chunk, int firstRow, int rowCount);
    }

    /** Chooses, once an 8-bit binary PGM's header is read, whether its raster is streamed. */
    @FunctionalInterface
    public interface Streaming {
        /**
         * The sink for the rows, or null to read the image whole.
         *
         * @param width    columns
         * @param height   rows
         * @param maxValue the maxval, at most 255
         * @return the sink, or null
         */
        RowSink sink(int width, int height, int maxValue);
    }

    /**
     * Reads a PGM file, as {@link #read(Path, ReadLimits)}; the raster of an 8-bit binary PGM whose header lies in
     * its first 4096 bytes may instead be streamed: if {@code streaming} gives a sink, the rows go to it in chunks
     * of about {@value #CHUNK_BYTES} bytes (so that the caller maps them while they are in the cache, not after a
     * pass through memory), each checked against maxval first, and this returns null.
     *
     * @param file      the file
     * @param limits    the size limit
     * @param streaming chooses whether to stream, or null to read whole
     * @return the image, or null if its raster was streamed
     * @throws IOException        if the file cannot be read
     * @throws MapFormatException if the file is not a valid PGM within the limits (a streamed raster may have been
     *                            handed over in part)
     */
    public static GreyImage read(Path file, ReadLimits limits, Streaming streaming) throws IOException {
        String source = file.toString();
        try (FileChannel channel = FileChannel.open(file, StandardOpenOption.READ)) {
            long size = channel.size();
            if (size > Integer.MAX_VALUE - 8) {
                throw new MapFormatException(source + ": file of " + size + " bytes is larger than any PGM envrep "
                        + "reads (2 GiB)");
            }
            byte[] head = new byte[(int) Math.min(size, HEAD_BYTES)];
            readFully(channel, ByteBuffer.wrap(head), 0);
            if (head.length == size || head.length < 2 || head[0] != 'P' || head[1] != '5') {
                return decodeWhole(channel, head, size, source, limits);
            }
            Cursor in = new Cursor(head, source);
            in.pos = 2;
            long width;
            long height;
            long maxValue;
            try {
                width = in.headerNumber("width");
                long sizeAt = in.tokenStart;
                height = in.headerNumber("height");
                limits.check(source + ": byte " + sizeAt + ": header", width, height);
                maxValue = in.headerNumber("maxval");
            } catch (MapFormatException e) {
                // possibly only the end of the first bytes read; the whole file tells
                return decodeWhole(channel, head, size, source, limits);
            }
            // the whitespace byte after maxval inside the bytes read: every header token ended inside them, so
            // they parsed as in the whole file
            if (maxValue < 1 || maxValue > 255 || in.pos >= head.length || !isSpace(head[in.pos])) {
                return decodeWhole(channel, head, size, source, limits);
            }
            int start = in.pos + 1;
            int n = (int) (width * height);
            if (size - start < n) {
                return decodeWhole(channel, head, size, source, limits);
            }
            RowSink sink = streaming == null ? null : streaming.sink((int) width, (int) height, (int) maxValue);
            if (sink != null) {
                int w = (int) width;
                int h = (int) height;
                int rowsPerChunk = Math.max(1, Math.min(h, CHUNK_BYTES / w));
                byte[] chunk = new byte[rowsPerChunk * w];
                for (int row = 0; row < h; row += rowsPerChunk) {
                    int count = Math.min(rowsPerChunk, h - row);
                    long at = start + (long) row * w;
                    if (readFully(channel, ByteBuffer.wrap(chunk, 0, count * w), at) < count * w) {
                        throw new MapFormatException(source + ": truncated raster: the file shrank while it was read");
                    }
                    checkSamples(chunk, count * w, maxValue, at, source);
                    sink.rows(chunk, row, count);
                }
                return null;
            }
            byte[] raster = new byte[n];
            int fromHead = Math.min(n, head.length - start);
            System.arraycopy(head, start, raster, 0, fromHead);
            if (readFully(channel, ByteBuffer.wrap(raster, fromHead, n - fromHead), start + fromHead)
                    < n - fromHead) {
                throw new MapFormatException(source + ": truncated raster: the file shrank while it was read");
            }
            checkSamples(raster, n, maxValue, start, source);
            return new GreyImage((int) width, (int) height, (int) maxValue, null, raster, 0, null);
        }
    }

    /** Refuses a sample above maxval among the first {@code length} bytes, which lie at {@code at} in the file. */
    private static void checkSamples(byte[] samples, int length, long maxValue, long at, String source) {
        if (maxValue < 255) {
            for (int i = 0; i < length; i++) {
                if ((samples[i] & 0xFF) > maxValue) {
                    throw new MapFormatException(source + ": byte " + (at + i) + ": sample " + (samples[i] & 0xFF)
                            + " exceeds maxval " + maxValue);
                }
            }
        }
    }

    private static GreyImage decodeWhole(FileChannel channel, byte[] head, long size, String source,
            ReadLimits limits) throws IOException {
        byte[] data = new byte[(int) size];
        System.arraycopy(head, 0, data, 0, head.length);
        int got = head.length + readFully(channel, ByteBuffer.wrap(data, head.length, data.length - head.length),
                head.length);
        return decode(got == data.length ? data : java.util.Arrays.copyOf(data, got), source, limits);
    }

    /** Reads until the buffer is full or the file ends; returns the bytes read. */
    private static int readFully(FileChannel channel, ByteBuffer buffer, long position) throws IOException {
        int total = 0;
        while (buffer.hasRemaining()) {
            int r = channel.read(buffer, position + total);
            if (r < 0) {
                break;
            }
            total += r;
        }
        return total;
    }

    /**
     * Encodes an 8-bit binary PGM (P5, maxval 255) with map_saver's comment line.
     *
     * @param pixels     {@code width * height} grey values 0..255, top row first; not modified
     * @param width      columns
     * @param height     rows
     * @param resolution metres per pixel, for the comment
     * @param out        the destination; written, not closed
     * @throws IOException if writing fails
     */
    public static void encode(byte[] pixels, int width, int height, double resolution, OutputStream out)
            throws IOException {
        String header = String.format(java.util.Locale.ROOT, "P5\n# CREATOR: envrep %.3f m/pix\n%d %d\n255\n",
                resolution, width, height);
        out.write(header.getBytes(StandardCharsets.US_ASCII));
        out.write(pixels, 0, width * height);
    }

    private static boolean isSpace(byte b) {
        return b == ' ' || b == '\t' || b == '\n' || b == '\r' || b == 0x0B || b == 0x0C;
    }

    /** Reads decimal tokens with comment skipping. */
    private static final class Cursor {
        final byte[] data;
        final String source;
        int pos;
        int tokenStart;

        Cursor(byte[] data, String source) {
            this.data = data;
            this.source = source;
        }

        long headerNumber(String what) {
            skipSpaceAndComments();
            if (pos >= data.length) {
                throw new MapFormatException(source + ": byte " + pos + ": truncated header; expected " + what);
            }
            return number(what);
        }

        long rasterNumber(int index, int count) {
            skipSpaceAndComments();
            if (pos >= data.length) {
                throw new MapFormatException(source + ": byte " + pos + ": truncated raster: got " + index
                        + " of " + count + " samples");
            }
            return number("sample " + index);
        }

        private void skipSpaceAndComments() {
            while (pos < data.length) {
                byte b = data[pos];
                if (b == '#') {
                    while (pos < data.length && data[pos] != '\n' && data[pos] != '\r') {
                        pos++;
                    }
                } else if (isSpace(b)) {
                    pos++;
                } else {
                    return;
                }
            }
        }

        private long number(String what) {
            tokenStart = pos;
            long v = 0;
            int digits = 0;
            while (pos < data.length && data[pos] >= '0' && data[pos] <= '9') {
                v = v * 10 + (data[pos] - '0');
                pos++;
                if (++digits > 10) {
                    throw new MapFormatException(source + ": byte " + tokenStart + ": " + what
                            + " has more than 10 digits");
                }
            }
            if (digits == 0) {
                String found = data[pos] == '-' ? "a negative number" : "'" + (char) (data[pos] & 0xFF) + "'";
                throw new MapFormatException(source + ": byte " + tokenStart + ": expected " + what
                        + " as a non-negative decimal number, got " + found);
            }
            if (pos < data.length && !isSpace(data[pos]) && data[pos] != '#') {
                throw new MapFormatException(source + ": byte " + pos + ": expected whitespace after " + what
                        + ", got '" + (char) (data[pos] & 0xFF) + "'");
            }
            return v;
        }
    }
}
