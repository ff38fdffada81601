/**
 * envrep geometry: the bridge between JTS vector geometry and envrep grids.
 *
 * <p>JTS types ({@code org.locationtech.jts.geom.Geometry} and its subclasses) are part of this module's API:
 * users pass JTS geometries, and envrep does not define a second geometry model. Hence
 * {@code requires transitive org.locationtech.jts}. Kernels live in the unexported
 * {@code io.envrep.geometry.internal}.
 */
module io.envrep.geometry {
    requires transitive io.envrep.core;
    requires transitive org.locationtech.jts;
    requires org.locationtech.jts.io;
    requires com.fasterxml.jackson.databind;

    exports io.envrep.geometry.raster;
    exports io.envrep.geometry.segment;
    exports io.envrep.geometry.io;
    exports io.envrep.geometry.vector;
    exports io.envrep.geometry.cspace;
}
