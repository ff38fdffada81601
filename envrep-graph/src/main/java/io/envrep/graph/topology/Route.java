package io.envrep.graph.topology;

import java.util.List;
import java.util.Objects;

/**
 * The result of a route query: either a path of places with its cost {@code J = sum of weights}, or an explicit
 * "no route" (never null).
 *
 * @param found  whether a route exists
 * @param places the places from start to goal inclusive; empty when no route exists
 * @param cost   the total weight; {@code +Infinity} when no route exists
 */
public record Route(boolean found, List<Place> places, double cost) {

    /**
     * Validates the result and copies the list.
     *
     * @param found the component of the same name
     * @param places the component of the same name
     * @param cost the component of the same name
     * @throws IllegalArgumentException if a found route has no places or a missing route has some
     */
    public Route {
        places = List.copyOf(Objects.requireNonNull(places, "places"));
        if (found == places.isEmpty()) {
            throw new IllegalArgumentException("a found route must list its places and a missing one none, got found="
                    + found + " with " + places.size() + " places");
        }
    }

    /**
     * The result for "no route between these places".
     *
     * @return a route with {@code found == false}
     */
    public static Route none() {
        return new Route(false, List.of(), Double.POSITIVE_INFINITY);
    }
}
