#include "core/space/interpolation.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace nudge {

Configuration Interpolate(const Configuration& a, const Configuration& b, double t,
                          ObstacleInterpolation mode) {
  assert(a.offsets.size() == b.offsets.size());
  if (t <= 0.0) return a;
  if (t >= 1.0) return b;
  Configuration out;
  out.robot.position = a.robot.position + t * (b.robot.position - a.robot.position);
  out.robot.rotation = a.robot.rotation.slerp(t, b.robot.rotation).normalized();
  if (mode == ObstacleInterpolation::kTeleport) {
    out.offsets = b.offsets;
  } else {
    out.offsets.resize(a.offsets.size());
    for (std::size_t i = 0; i < a.offsets.size(); ++i)
      out.offsets[i] = a.offsets[i] + t * (b.offsets[i] - a.offsets[i]);
  }
  return out;
}

Configuration JumpPose(const Configuration& a, const Configuration& b) {
  assert(a.offsets.size() == b.offsets.size());
  Configuration out;
  out.robot = a.robot;
  out.offsets = b.offsets;
  return out;
}

bool HasJumpPose(const Configuration& a, const Configuration& b, ObstacleInterpolation mode) {
  if (mode != ObstacleInterpolation::kTeleport || a.offsets == b.offsets) return false;
  return !(a.robot.position == b.robot.position &&
           a.robot.rotation.coeffs() == b.robot.rotation.coeffs());
}

double MotionSweepBound(const Configuration& a, const Configuration& b, double robot_radius,
                        ObstacleInterpolation mode) {
  const double translation = (b.robot.position - a.robot.position).norm();
  const double angle = a.robot.rotation.angularDistance(b.robot.rotation);
  double sweep = translation + robot_radius * angle;
  if (mode == ObstacleInterpolation::kLinear) {
    double largest = 0.0;
    for (std::size_t i = 0; i < a.offsets.size(); ++i)
      largest = std::max(largest, (b.offsets[i] - a.offsets[i]).norm());
    sweep += largest;
  }
  return sweep;
}

std::int64_t StepsFor(double sweep, double resolution) {
  const double steps = std::ceil(sweep / resolution);
  // Negated so that NaN (0 / 0, inf / inf) lands here too.
  if (!(steps <= static_cast<double>(kMaxMotionPoses))) return kMaxMotionPoses + 1;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(steps));
}

std::int64_t MotionSteps(const Configuration& a, const Configuration& b, double robot_radius,
                         double resolution, ObstacleInterpolation mode) {
  assert(resolution > 0.0);
  return StepsFor(MotionSweepBound(a, b, robot_radius, mode), resolution);
}

}  // namespace nudge
