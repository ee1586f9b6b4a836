#include "core/geometry/pose.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace nudge {
namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
}

Pose Pose::operator*(const Pose& other) const {
  Pose out;
  out.rotation = (rotation * other.rotation).normalized();
  out.position = rotation * other.position + position;
  return out;
}

Pose Pose::Inverse() const {
  Pose out;
  out.rotation = rotation.conjugate();
  out.position = -(out.rotation * position);
  return out;
}

Eigen::Isometry3d Pose::ToIsometry() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rotation.toRotationMatrix();
  X.translation() = position;
  return X;
}

Eigen::Quaterniond RotationFromRpyDeg(double roll_deg, double pitch_deg, double yaw_deg) {
  const Eigen::AngleAxisd rx(roll_deg * kDegToRad, Eigen::Vector3d::UnitX());
  const Eigen::AngleAxisd ry(pitch_deg * kDegToRad, Eigen::Vector3d::UnitY());
  const Eigen::AngleAxisd rz(yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ());
  return Eigen::Quaterniond(rz * ry * rx).normalized();
}

Eigen::Quaterniond RotationFromAxisAngle(const Eigen::Vector3d& axis, double angle_rad) {
  assert(axis.norm() > 0.0);
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, axis.normalized())).normalized();
}

Eigen::Quaterniond RotationFromWxyz(double w, double x, double y, double z) {
  Eigen::Quaterniond q(w, x, y, z);
  assert(q.norm() > 0.0);
  return q.normalized();
}

Eigen::Vector3d RpyDegFromRotation(const Eigen::Quaterniond& rotation) {
  const Eigen::Matrix3d R = rotation.toRotationMatrix();
  // atan2 of (sin, cos) keeps full precision near +-90 degrees of pitch, where asin does not.
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  double roll = 0.0;
  double yaw = 0.0;
  if (cos_pitch > 1e-12) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: roll and yaw turn about the same axis; put it all into yaw
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return Eigen::Vector3d(roll, pitch, yaw) / kDegToRad;
}

AxisAngleDeg AxisAngleDegFromRotation(const Eigen::Quaterniond& rotation) {
  // q and -q are one rotation: w >= 0 gives the turn of at most 180 degrees.
  const Eigen::Quaterniond q = rotation.w() < 0.0 ? Eigen::Quaterniond(-rotation.coeffs()) : rotation;
  const double s = q.vec().norm();
  AxisAngleDeg out;
  if (!(s > 0.0)) return out;
  out.axis = q.vec() / s;
  // atan2 keeps full precision at small angles, where acos(w) does not.
  out.degrees = 2.0 * std::atan2(s, q.w()) * 180.0 / std::numbers::pi;
  return out;
}

}  // namespace nudge
