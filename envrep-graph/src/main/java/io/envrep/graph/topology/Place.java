package io.envrep.graph.topology;

import io.envrep.core.grid.WorldPoint;
import java.util.Objects;

/**
 * A place of a topological map: a room, a junction, a docking spot. Places are equal when their ids are.
 *
 * @param id       identifier, unique within a map
 * @param name     a human name, possibly empty
 * @param position world position in metres
 */
public record Place(long id, String name, WorldPoint position) {

    /**
     * Validates the place.
     *
     * @param id the component of the same name
     * @param name the component of the same name
     * @param position the component of the same name
     * @throws NullPointerException if name or position is null
     */
    public Place {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(position, "position");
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
