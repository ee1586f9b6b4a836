#pragma once
// The planner's configuration space (the paper's augmented device, section II.B): the
// robot's pose in SE(3) plus one translation offset per active part, each inside the ball
// of radius play about the part's original pose (eq. 1).
//
// Distance (eq. 2, a weighted DOF difference, with the rotation measured as an arc):
//   d(a, b) = sqrt(|p_b - p_a|^2 + (R * angle(R_a^-1 R_b))^2 + sum_i (w * |o_b,i - o_a,i|)^2)
// where R is the robot's bounding radius about its reference point (so R * angle is the
// longest arc a robot point travels under the rotation), angle is the geodesic angle on
// SO(3) in [0, pi] (q and -q are the same rotation), and w is the obstacle weight
// (PlannerOptions::obstacle_weight: very small but positive, section III.B). d is a metric
// (a product of metrics combined in the 2-norm): symmetric, zero exactly on equal poses and
// offsets (rotations up to sign), and it satisfies the triangle inequality; with w = 0 it
// is a pseudo-metric that ignores the offsets.
//
// Objects: the robot is one object (its six DOFs), each active part is one (its three
// offset DOFs). Merge() is the paper's m(c0, c1, L) (eq. 5).
//
// Interpolation is core/space/interpolation.h; Interpolate() here only forwards it with the
// space's ObstacleInterpolation mode.

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/space/configuration.h"
#include "core/scene/planner_options.h"
#include "core/geometry/pose.h"
#include "core/scene/scene.h"

namespace nudge {

/// A set of objects of a configuration: the robot and/or some active parts, the latter
/// as indices into Configuration::offsets (the order of Scene::ActivePartIndices()).
struct ObjectSet {
  bool robot = false;
  std::vector<std::size_t> offsets;

  static ObjectSet Robot() { return {true, {}}; }
  static ObjectSet Offsets(std::vector<std::size_t> offsets) { return {false, std::move(offsets)}; }
  static ObjectSet RobotAnd(std::vector<std::size_t> offsets) { return {true, std::move(offsets)}; }
};

/// The paper's m(c0, c1, L) (eq. 5): the DOFs of the objects in `from_c1` from c1, every
/// other DOF from c0. c0 and c1 must have the same number of offsets and every index in
/// from_c1.offsets must be below it (else it aborts).
Configuration Merge(const Configuration& c0, const Configuration& c1, const ObjectSet& from_c1);

/// Everything the space is made of, in plain values (ConfigSpace::FromScene fills it).
struct ConfigSpaceParams {
  Eigen::Vector3d bounds_min = Eigen::Vector3d::Zero();  ///< box of the robot's reference point
  Eigen::Vector3d bounds_max = Eigen::Vector3d::Zero();  ///< min <= max on every axis
  double robot_radius = 0.0;        ///< R >= 0, scene units
  std::vector<double> plays;        ///< one per active part, each > 0
  /// Indices into Scene::parts of the active parts (same length as plays), or empty when
  /// the space was not built from a scene.
  std::vector<std::size_t> active_parts;
  double obstacle_weight = 1e-3;    ///< w >= 0
  ObstacleInterpolation interpolation = ObstacleInterpolation::kTeleport;
};

class ConfigSpace {
 public:
  /// Relative tolerance of Satisfies(): a position may lie outside the bounds by this times
  /// the bounds' diagonal, an offset's norm may exceed its play by this times the play, a
  /// quaternion's norm may differ from 1 by this.
  static constexpr double kTolerance = 1e-9;

  /// Aborts with a message when the parameters are inconsistent (min > max, R < 0, a play
  /// <= 0, w < 0, active_parts neither empty nor as long as plays, a non-finite value).
  explicit ConfigSpace(ConfigSpaceParams params);
  /// The space of a scene: scene.bounds, the robot's bounding radius, the plays of the
  /// parts Scene::ActivePartIndices() names (in that order), options.obstacle_weight and
  /// options.interpolation.
  static ConfigSpace FromScene(const Scene& scene, const PlannerOptions& options);

  /// Weighted distance, eq. (2) as above. Both must have PartCount() offsets.
  double Distance(const Configuration& a, const Configuration& b) const;
  /// The robot's share of Distance: sqrt(|dp|^2 + (R angle)^2).
  double RobotDistance(const Configuration& a, const Configuration& b) const;
  /// The geodesic angle in [0, pi] between two rotations (q and -q are equal).
  static double RotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

  /// Whether q is a point of the space within kTolerance: PartCount() offsets, finite
  /// values, a unit quaternion, the position inside the bounds and every offset inside its
  /// ball.
  bool Satisfies(const Configuration& q) const;
  /// The nearest point of the space in each object: position clamped to the bounds, each
  /// offset scaled back onto its ball when outside it, the quaternion normalised. q must
  /// have PartCount() offsets and a non-zero quaternion.
  Configuration Clamp(const Configuration& q) const;
  /// The robot at `robot` with every active part at its original pose (offsets zero).
  Configuration AtRest(const Pose& robot) const;

  /// core/space/interpolation.h's Interpolate with this space's interpolation mode.
  Configuration Interpolate(const Configuration& a, const Configuration& b, double t) const;

  /// The offset index of Scene::parts[scene_part], or nullopt when it is not active (or
  /// the space was not built from a scene).
  std::optional<std::size_t> OffsetIndexOfPart(std::size_t scene_part) const;
  /// The ObjectSet of some scene parts (indices into Scene::parts, e.g.
  /// ContactSet::active), with or without the robot; each part must be active here.
  ObjectSet ObjectsOfParts(const std::vector<std::size_t>& scene_parts, bool with_robot) const;

  std::size_t PartCount() const { return params_.plays.size(); }
  const Eigen::Vector3d& BoundsMin() const { return params_.bounds_min; }
  const Eigen::Vector3d& BoundsMax() const { return params_.bounds_max; }
  double RobotRadius() const { return params_.robot_radius; }
  double Play(std::size_t offset_index) const { return params_.plays.at(offset_index); }
  const std::vector<double>& Plays() const { return params_.plays; }
  double ObstacleWeight() const { return params_.obstacle_weight; }
  ObstacleInterpolation InterpolationMode() const { return params_.interpolation; }
  const ConfigSpaceParams& Params() const { return params_; }

 private:
  ConfigSpaceParams params_;
  double position_tolerance_ = 0.0;  ///< kTolerance * bounds diagonal
};

}  // namespace nudge
