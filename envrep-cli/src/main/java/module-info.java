/**
 * The envrep command-line tool. Its command package is opened to picocli, which reads the annotated option
 * fields reflectively; nothing else here uses reflection.
 */
module io.envrep.cli {
    requires io.envrep.core;
    requires io.envrep.geometry;
    requires io.envrep.graph;
    requires info.picocli;
    requires com.fasterxml.jackson.databind;

    opens io.envrep.cli to info.picocli;
}
