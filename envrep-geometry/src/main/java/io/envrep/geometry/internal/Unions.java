package io.envrep.geometry.internal;

import java.util.Collection;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.TopologyException;
import org.locationtech.jts.operation.union.UnaryUnionOp;

/** JTS's union, with invalid input refused as an {@link IllegalArgumentException} rather than JTS's exception. */
public final class Unions {

    private Unions() {
    }

    /**
     * The union of geometries ({@link UnaryUnionOp}).
     *
     * @param parts the geometries, not empty
     * @param what  what they are, for the message ("obstacles", "footprint pieces")
     * @return the union
     * @throws IllegalArgumentException if JTS cannot unite them (invalid polygons: self-intersecting rings, say)
     */
    public static Geometry union(Collection<Geometry> parts, String what) {
        try {
            return UnaryUnionOp.union(parts);
        } catch (TopologyException e) {
            throw new IllegalArgumentException(what + " are not valid polygons (JTS: " + e.getMessage()
                    + "); expected valid geometry (repair it first, as GeometryFiles.read with repair does)", e);
        }
    }
}
