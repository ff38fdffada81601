/**
 * Distance fields: for every cell, the distance from its centre to the nearest obstacle cell centre, exact
 * Euclidean (integer squared cells) or by Manhattan / chessboard brushfire.
 */
package io.envrep.core.distance;
