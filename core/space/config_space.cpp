#include "core/space/config_space.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/space/interpolation.h"
#include "core/util/demand.h"

namespace nudge {
namespace {

void CheckOffsetCount(const Configuration& q, std::size_t expected, const char* what) {
  NUDGE_DEMAND(q.offsets.size() == expected,
               std::string(what) + ": configuration has " + std::to_string(q.offsets.size()) +
                   " offsets, the space has " + std::to_string(expected) + " active parts");
}

}  // namespace

Configuration Merge(const Configuration& c0, const Configuration& c1, const ObjectSet& from_c1) {
  NUDGE_DEMAND(c0.offsets.size() == c1.offsets.size(),
               "Merge: configurations with " + std::to_string(c0.offsets.size()) + " and " +
                   std::to_string(c1.offsets.size()) + " offsets");
  Configuration out = c0;
  if (from_c1.robot) out.robot = c1.robot;
  for (const std::size_t i : from_c1.offsets) {
    NUDGE_DEMAND(i < c0.offsets.size(),
                 "Merge: offset index " + std::to_string(i) + " of " + std::to_string(c0.offsets.size()));
    out.offsets[i] = c1.offsets[i];
  }
  return out;
}

ConfigSpace::ConfigSpace(ConfigSpaceParams params) : params_(std::move(params)) {
  const auto& p = params_;
  NUDGE_DEMAND(p.bounds_min.allFinite() && p.bounds_max.allFinite() &&
                   (p.bounds_min.array() <= p.bounds_max.array()).all(),
               "ConfigSpace: bounds must be finite with min <= max on every axis");
  NUDGE_DEMAND(p.robot_radius >= 0.0 && std::isfinite(p.robot_radius),
               "ConfigSpace: robot radius must be finite and >= 0");
  for (const double play : p.plays)
    NUDGE_DEMAND(play > 0.0 && std::isfinite(play), "ConfigSpace: every play must be finite and > 0");
  NUDGE_DEMAND(p.obstacle_weight >= 0.0 && std::isfinite(p.obstacle_weight),
               "ConfigSpace: obstacle weight must be finite and >= 0");
  NUDGE_DEMAND(p.active_parts.empty() || p.active_parts.size() == p.plays.size(),
               "ConfigSpace: active_parts must be empty or as long as plays");
  position_tolerance_ = kTolerance * (p.bounds_max - p.bounds_min).norm();
}

ConfigSpace ConfigSpace::FromScene(const Scene& scene, const PlannerOptions& options) {
  ConfigSpaceParams p;
  p.bounds_min = scene.bounds.min;
  p.bounds_max = scene.bounds.max;
  p.robot_radius = scene.robot.BoundingRadius();
  p.active_parts = scene.ActivePartIndices();
  for (const std::size_t i : p.active_parts) p.plays.push_back(scene.parts[i].play);
  p.obstacle_weight = options.obstacle_weight;
  p.interpolation = options.interpolation;
  return ConfigSpace(std::move(p));
}

double ConfigSpace::RotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // 2 atan2(|vec|, |w|) of a^-1 b: accurate near 0 and pi (unlike acos), in [0, pi], and
  // independent of the quaternions' signs and norms.
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

double ConfigSpace::RobotDistance(const Configuration& a, const Configuration& b) const {
  const double arc = params_.robot_radius * RotationAngle(a.robot.rotation, b.robot.rotation);
  return std::sqrt((b.robot.position - a.robot.position).squaredNorm() + arc * arc);
}

double ConfigSpace::Distance(const Configuration& a, const Configuration& b) const {
  CheckOffsetCount(a, PartCount(), "Distance");
  CheckOffsetCount(b, PartCount(), "Distance");
  const double arc = params_.robot_radius * RotationAngle(a.robot.rotation, b.robot.rotation);
  double offsets2 = 0.0;
  for (std::size_t i = 0; i < a.offsets.size(); ++i)
    offsets2 += (b.offsets[i] - a.offsets[i]).squaredNorm();
  const double w = params_.obstacle_weight;
  return std::sqrt((b.robot.position - a.robot.position).squaredNorm() + arc * arc +
                   w * w * offsets2);
}

bool ConfigSpace::Satisfies(const Configuration& q) const {
  if (q.offsets.size() != PartCount()) return false;
  const Eigen::Vector3d& p = q.robot.position;
  if (!p.allFinite() || !q.robot.rotation.coeffs().allFinite()) return false;
  if (!(std::abs(q.robot.rotation.norm() - 1.0) <= kTolerance)) return false;
  if ((p.array() < params_.bounds_min.array() - position_tolerance_).any() ||
      (p.array() > params_.bounds_max.array() + position_tolerance_).any())
    return false;
  for (std::size_t i = 0; i < q.offsets.size(); ++i) {
    if (!q.offsets[i].allFinite()) return false;
    if (!(q.offsets[i].norm() <= params_.plays[i] * (1.0 + kTolerance))) return false;
  }
  return true;
}

Configuration ConfigSpace::Clamp(const Configuration& q) const {
  CheckOffsetCount(q, PartCount(), "Clamp");
  NUDGE_DEMAND(q.robot.rotation.norm() > 0.0, "Clamp: zero quaternion");
  Configuration out = q;
  out.robot.position = q.robot.position.cwiseMax(params_.bounds_min).cwiseMin(params_.bounds_max);
  out.robot.rotation.normalize();
  for (std::size_t i = 0; i < out.offsets.size(); ++i) {
    const double n = out.offsets[i].norm();
    if (n > params_.plays[i]) out.offsets[i] *= params_.plays[i] / n;
  }
  return out;
}

Configuration ConfigSpace::AtRest(const Pose& robot) const {
  Configuration out;
  out.robot = robot;
  out.offsets.assign(PartCount(), Eigen::Vector3d::Zero());
  return out;
}

Configuration ConfigSpace::Interpolate(const Configuration& a, const Configuration& b,
                                       double t) const {
  return nudge::Interpolate(a, b, t, params_.interpolation);
}

std::optional<std::size_t> ConfigSpace::OffsetIndexOfPart(std::size_t scene_part) const {
  const auto& parts = params_.active_parts;
  const auto it = std::find(parts.begin(), parts.end(), scene_part);
  if (it == parts.end()) return std::nullopt;
  return static_cast<std::size_t>(it - parts.begin());
}

ObjectSet ConfigSpace::ObjectsOfParts(const std::vector<std::size_t>& scene_parts,
                                      bool with_robot) const {
  ObjectSet set;
  set.robot = with_robot;
  for (const std::size_t part : scene_parts) {
    const auto index = OffsetIndexOfPart(part);
    NUDGE_DEMAND(index.has_value(), "ObjectsOfParts: scene part " + std::to_string(part) + " is not active");
    set.offsets.push_back(*index);
  }
  return set;
}

}  // namespace nudge
