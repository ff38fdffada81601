/**
 * Signed distance fields: positive in free space, negative inside obstacles, in the seed's (scipy's, MATLAB
 * bwdist's) cell-centre convention.
 */
package io.envrep.core.sdf;
