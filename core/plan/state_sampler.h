#pragma once
// The planner's Shoot step (the paper's sections II.C and III.A): where the tree is
// pulled next.
//
// Sample() returns the goal with probability goal_bias; otherwise each object is drawn by
// its sampler:
// - robot position: uniform in the bounds (RobotSampler::kUniform), or uniform in the
//   tree's enlarged neighbourhood (kNeighbourhood);
// - robot rotation: by PlannerOptions::rotation_sampler (core/plan/rotation_sampler.h): uniform
//   (Haar) over SO(3) (kUniform), or the mixture with the assembly-aligned rotations of the
//   reference rotations given to the constructor (kAligned; the planner passes the robot's
//   start and goal rotations; none given: the identity);
// - each active part's offset: uniform in its ball of radius play (ObstacleSampler::
//   kUniform, section III.A), or uniform in the tree's enlarged neighbourhood intersected
//   with the ball (kNeighbourhood, the naive baseline of section II).
// The enlarged neighbourhood is the box the tree's nodes span, widened by a margin on each
// side and cut to the limits; why it keeps growing wherever the tree can grow:
// docs/algorithms.md, "The enlarged neighbourhood".
//
// Contract: the sampler keeps the tree's box incrementally: pass the same tree's nodes on
// every call (e.g. NearestNeighbors::Configurations()), in insertion order, only ever
// appended. A shorter span than last time is taken as a new tree and the box is
// recomputed. For a bidirectional planner use one sampler per tree. A sampler is not
// thread-safe (it caches the tree's box): each thread, and each tree, owns one. Order of
// the draws (fixed, for reproducibility): one Uniform01 for the goal bias, then the robot
// position (x, y, z), the rotation (AlignedRotationSampler::Sample's draws), then each
// offset in order. SampleUniform() draws the rotation uniformly whatever the setting.
//
// Far parts (SetPartReach, core/plan/part_reach.h): an active part the tree cannot touch
// yet keeps offset zero in Sample and SampleSpace and draws nothing (its place in the order
// is skipped); without SetPartReach every part is drawn. SampleUniform draws every part.

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/space/config_space.h"
#include "core/space/configuration.h"
#include "core/scene/planner_options.h"
#include "core/util/rng.h"
#include "core/plan/part_reach.h"
#include "core/plan/rotation_sampler.h"

namespace nudge {

/// Shape of the enlarged neighbourhood (docs/algorithms.md, "The enlarged neighbourhood").
struct NeighbourhoodSettings {
  double enlarge = 0.5;      ///< >= 0: margin as a fraction of the tree's extent per axis
  double min_margin = 0.05;  ///< > 0: least margin as a fraction of the DOF's range
};

/// The box the neighbourhood samplers draw from (for tests and diagnostics).
struct NeighbourhoodBox {
  Eigen::Vector3d position_min, position_max;
  std::vector<Eigen::Vector3d> offset_min, offset_max;  ///< per offset, before the ball cut
};

class StateSampler {
 public:
  /// Uses options.goal_bias (in [0, 1]), robot_sampler, rotation_sampler and
  /// obstacle_sampler; aborts on a goal bias outside [0, 1] or invalid neighbourhood
  /// settings. `reference_rotations` are the aligned sampler's references (unit
  /// quaternions; empty: the identity), the first `own_axes_references` of them also turned
  /// about the robot's own axes (AlignedRotationSettings::own_axes_references).
  StateSampler(const ConfigSpace& space, const PlannerOptions& options,
               NeighbourhoodSettings neighbourhood = {},
               std::span<const Eigen::Quaterniond> reference_rotations = {},
               std::size_t own_axes_references = 0);

  /// A shot: `goal` (returned as given) with probability goal_bias, else SampleSpace().
  Configuration Sample(Rng& rng, std::span<const Configuration> tree, const Configuration& goal);
  /// A configuration from the configured samplers, no goal bias. `tree` must be non-empty
  /// when a neighbourhood sampler is configured (it is not read otherwise).
  Configuration SampleSpace(Rng& rng, std::span<const Configuration> tree);
  /// Uniform over the whole space: position uniform in the bounds, rotation uniform over
  /// SO(3), each offset uniform in its ball.
  Configuration SampleUniform(Rng& rng) const;
  const AlignedRotationSampler& Rotations() const { return rotations_; }

  /// The neighbourhood box for this tree (updates the incremental box like SampleSpace);
  /// tree must be non-empty.
  NeighbourhoodBox Neighbourhood(std::span<const Configuration> tree);

  const ConfigSpace& Space() const { return space_; }

  /// Holds the offsets of parts `reach` says are asleep at zero (see the header); the
  /// sampler updates it with the tree given to Sample / SampleSpace.
  void SetPartReach(PartReach reach) { reach_ = std::move(reach); }
  const PartReach& Reach() const { return reach_; }

 private:
  void UpdateTreeBox(std::span<const Configuration> tree);
  bool UsesTree() const;
  /// Position uniform in the bounds, rotation from the rotation sampler (configured_rotation)
  /// or uniform, each offset uniform in its ball: the draws in the order the header gives.
  /// With only_awake, parts reach_ holds asleep keep offset zero and draw nothing.
  Configuration SampleWhole(Rng& rng, bool configured_rotation, bool only_awake) const;

  ConfigSpace space_;
  double goal_bias_;
  RobotSampler robot_sampler_;
  ObstacleSampler obstacle_sampler_;
  NeighbourhoodSettings neighbourhood_;
  AlignedRotationSampler rotations_;
  PartReach reach_;

  // Box spanned by the first seen_ nodes of the tree.
  std::size_t seen_ = 0;
  Eigen::Vector3d tree_position_min_, tree_position_max_;
  std::vector<Eigen::Vector3d> tree_offset_min_, tree_offset_max_;
};

}  // namespace nudge
