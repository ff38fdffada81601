package io.envrep.graph.topology;

import io.envrep.core.grid.WorldPoint;
import java.util.List;

/**
 * A traversable connection between two places, with a weight {@code w >= 0} (seed section 6: for example the
 * expected traversal time, or the length in metres), the polyline it follows in the world (from the place it was
 * connected from to the other one), its length along that polyline and its minimum clearance. Connections are
 * distinct objects, compared by identity, as JGraphT requires of edges.
 */
public final class Connection {

    private final double weight;
    private final List<WorldPoint> polyline;
    private final double lengthMeters;
    private final double clearanceMeters;

    Connection(double weight, List<WorldPoint> polyline, double clearanceMeters) {
        this.weight = weight;
        this.polyline = List.copyOf(polyline);
        double length = 0;
        for (int i = 1; i < polyline.size(); i++) {
            length += Math.hypot(polyline.get(i).x() - polyline.get(i - 1).x(),
                    polyline.get(i).y() - polyline.get(i - 1).y());
        }
        this.lengthMeters = length;
        this.clearanceMeters = clearanceMeters;
    }

    /**
     * The weight of the connection.
     *
     * @return a finite value {@code >= 0}
     */
    public double weight() {
        return weight;
    }

    /**
     * The world polyline of the connection, from the place it was connected from to the other; its first and
     * last points are the two places' positions. A connection made without a polyline is the straight segment.
     *
     * @return at least two points, unmodifiable
     */
    public List<WorldPoint> polyline() {
        return polyline;
    }

    /**
     * The length of the polyline in metres.
     *
     * @return the length, {@code >= 0}
     */
    public double lengthMeters() {
        return lengthMeters;
    }

    /**
     * The minimum clearance along the connection in metres (for roadmap edges the least signed distance of the
     * cells it passes), or NaN when unknown.
     *
     * @return the clearance, or NaN
     */
    public double clearanceMeters() {
        return clearanceMeters;
    }

    @Override
    public String toString() {
        return "Connection[weight=" + weight + ", length=" + lengthMeters + " m, clearance=" + clearanceMeters
                + " m]";
    }
}
