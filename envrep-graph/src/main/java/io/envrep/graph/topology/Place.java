package io.envrep.graph.topology;

import io.envrep.core.grid.WorldPoint;
import java.util.Objects;

/**
 * A place of a topological map: a room, a junction, a docking spot. Places are equal when their ids are.
 *
 * @param id             identifier, unique within a map
 * @param name           a human name, possibly empty
 * @param position       world position in metres
 * @param clearanceMeters the free distance around the place in metres (for roadmap nodes the signed distance at
 *                       the place), or NaN when unknown
 */
public record Place(long id, String name, WorldPoint position, double clearanceMeters) {

    /**
     * Validates the place.
     *
     * @param id the component of the same name
     * @param name the component of the same name
     * @param position the component of the same name
     * @param clearanceMeters the component of the same name
     * @throws NullPointerException     if name or position is null
     * @throws IllegalArgumentException if a coordinate is not finite or the clearance is negative
     */
    public Place {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(position, "position");
        if (!Double.isFinite(position.x()) || !Double.isFinite(position.y())) {
            throw new IllegalArgumentException("place " + id + " needs finite coordinates, got " + position);
        }
        if (clearanceMeters < 0) {
            throw new IllegalArgumentException("place " + id + " clearance must be >= 0 m or NaN, got "
                    + clearanceMeters);
        }
    }

    /**
     * A place whose clearance is unknown.
     *
     * @param id       identifier, unique within a map
     * @param name     a human name, possibly empty
     * @param position world position in metres
     */
    public Place(long id, String name, WorldPoint position) {
        this(id, name, position, Double.NaN);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Place && ((Place) o).id == id;
    }

    @Override
    public int hashCode() {
        return Long.hashCode(id);
    }
}
