/**
 * Configuration-space obstacles (seed section 2): O ⊕ (−R) for a disc or a polygon footprint at a heading.
 */
package io.envrep.geometry.cspace;
