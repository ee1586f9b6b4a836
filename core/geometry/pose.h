#pragma once
// A rigid pose X_WP: maps a part's local (mesh) coordinates to the world.
// p_W = rotation * p_P + position.

#include <Eigen/Geometry>

namespace nudge {

struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  ///< unit norm

  static Pose Identity() { return {}; }

  /// Maps a point of the local frame to the world.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_P) const { return rotation * p_P + position; }
  /// Composition: (this * other) applies other first.
  Pose operator*(const Pose& other) const;
  Pose Inverse() const;
  Eigen::Isometry3d ToIsometry() const;
};

/// R = Rz(yaw) * Ry(pitch) * Rx(roll), angles in degrees (the scene format's `rpy_deg`).
Eigen::Quaterniond RotationFromRpyDeg(double roll_deg, double pitch_deg, double yaw_deg);
/// Rotation of angle_rad about axis; the axis must be non-zero and is normalised.
Eigen::Quaterniond RotationFromAxisAngle(const Eigen::Vector3d& axis, double angle_rad);
/// Quaternion given as [w, x, y, z]; must be non-zero and is normalised.
Eigen::Quaterniond RotationFromWxyz(double w, double x, double y, double z);
/// Roll, pitch, yaw in degrees of a rotation, with R = Rz(yaw) Ry(pitch) Rx(roll),
/// pitch in [-90, 90].
Eigen::Vector3d RpyDegFromRotation(const Eigen::Quaterniond& rotation);

/// A rotation as a turn of `degrees` in [0, 180] about the unit `axis` (right-handed);
/// the identity is 0 degrees about +z.
struct AxisAngleDeg {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double degrees = 0.0;
};
AxisAngleDeg AxisAngleDegFromRotation(const Eigen::Quaterniond& rotation);

}  // namespace nudge
