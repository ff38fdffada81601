/**
 * Topological maps: a graph of places joined by weighted connections, and shortest routes on it (seed section 6).
 */
package io.envrep.graph.topology;
