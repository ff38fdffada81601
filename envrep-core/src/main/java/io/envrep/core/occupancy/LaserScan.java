package io.envrep.core.occupancy;

import io.envrep.core.grid.Pose2D;
import java.util.Objects;

/**
 * One planar laser scan: the sensor's world pose, the beam angles and the ranges, as {@code sensor_msgs/LaserScan}.
 * Beam i points at {@code pose.yaw + angleMin + i * angleIncrement}. A range {@code >= rangeMax} (+Inf included)
 * is a beam with no return; NaN, 0 or a negative range (-Inf included) is an invalid reading, which insertion
 * ignores (REP 117's conventions).
 *
 * @param pose           the sensor pose in the world frame
 * @param angleMin       the angle of beam 0 relative to the sensor's heading, radians
 * @param angleIncrement the angle between beams, radians (non-zero, finite)
 * @param ranges         the ranges in metres, one per beam; not copied: do not modify it afterwards
 * @param rangeMax       readings at or above this are no-return beams, metres ({@code > 0})
 */
public record LaserScan(Pose2D pose, double angleMin, double angleIncrement, float[] ranges, double rangeMax) {

    /**
     * Validates the scan.
     *
     * @param pose           the component of the same name
     * @param angleMin       the component of the same name
     * @param angleIncrement the component of the same name
     * @param ranges         the component of the same name
     * @param rangeMax       the component of the same name
     * @throws IllegalArgumentException if an angle is not finite, the increment is 0 or rangeMax is not positive
     */
    public LaserScan {
        Objects.requireNonNull(pose, "pose");
        Objects.requireNonNull(ranges, "ranges");
        if (!Double.isFinite(angleMin) || !Double.isFinite(angleIncrement) || angleIncrement == 0) {
            throw new IllegalArgumentException("scan angles must be finite with a non-zero increment, got angle_min "
                    + angleMin + ", angle_increment " + angleIncrement);
        }
        if (!(rangeMax > 0) || !Double.isFinite(rangeMax)) {
            throw new IllegalArgumentException("range_max must be finite and > 0 m, got " + rangeMax);
        }
    }
}
