package io.envrep.graph.topology;

/**
 * A traversable connection between two places, with a weight {@code w >= 0} (seed section 6: for example the
 * expected traversal time, or the length in metres). Connections are distinct objects, compared by identity, as
 * JGraphT requires of edges.
 */
public final class Connection {

    private final double weight;

    Connection(double weight) {
        this.weight = weight;
    }

    /**
     * The weight of the connection.
     *
     * @return a finite value {@code >= 0}
     */
    public double weight() {
        return weight;
    }

    @Override
    public String toString() {
        return "Connection[weight=" + weight + "]";
    }
}
