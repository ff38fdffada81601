/**
 * Reading and writing grids and fields in envrep's file formats (here: the seed lab's CSV).
 */
package io.envrep.core.io;
