#pragma once
// How the Shoot step draws the robot's rotation (PlannerOptions::rotation_sampler; beyond
// the paper, which draws it uniformly).
//
// - RotationSampler::kUniform: uniform (Haar) over SO(3) (Rng::UniformRotation).
// - RotationSampler::kAligned: a mixture. With probability aligned_fraction (AlignedRotationSettings; 0.5) the rotation is
//   one of the *assembly-aligned* rotations (below), drawn uniformly from that finite set,
//   then composed with a small random rotation: exactly the aligned rotation with
//   probability exact_fraction (0.5), else perturbed by exp(v), v uniform in the ball of radius
//   max_perturbation_deg (3 deg; through the map of AlignedRotationSampler::SmallRotation). Otherwise
//   the rotation is uniform over SO(3).
//
// The assembly-aligned set: C R for R in the references (the robot's start and goal
// rotations, core/plan/rrt_planner.h passes them) and C one of the 24 rotations of the cube
// about the world axes (CubeRotations()), then R C for the first
// AlignedRotationSettings::own_axes_references of them (the planner: the start and the goal),
// without repeats (q and -q are one rotation). C R turns the robot about the world's axes,
// R C about its own: an assembly modelled along the world axes wants the first, one placed
// at any angle in the world, with the robot mounted along its features, the second; for a
// reference that is a cube rotation (the identity) they are one set. Why CAD assemblies call
// for it: docs/algorithms.md, "Assembly-aligned rotations".
//
// Contract: the mixture is deterministic in the Rng's stream: draws in a fixed order (see
// Sample()); each aligned rotation is drawn with probability >= aligned_fraction / (the
// set's size), and the uniform share keeps the sampler dense in SO(3). An
// AlignedRotationSampler is a plain value: copy it per tree or thread; the Rng is the
// caller's.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "core/scene/planner_options.h"
#include "core/util/rng.h"

namespace nudge {

/// The mixture's shape (the defaults are what PlannerOptions' kAligned uses).
struct AlignedRotationSettings {
  /// Probability that a kAligned draw is from the aligned set (else uniform over SO(3)).
  double aligned_fraction = 0.5;
  /// Probability that an aligned draw is the aligned rotation itself (else perturbed).
  double exact_fraction = 0.5;
  /// Radius of the ball the perturbation's rotation vector is drawn from, degrees (> 0).
  double max_perturbation_deg = 3.0;
  /// The first this many references also give R C (the quarter turns about the robot's own
  /// axes at R), after every C R: see the header comment.
  std::size_t own_axes_references = 0;
};

class AlignedRotationSampler {
 public:
  /// The 24 rotations of the cube about the world axes (every rotation mapping each world
  /// axis to a signed world axis), identity first; unit quaternions with w >= 0.
  static const std::array<Eigen::Quaterniond, 24>& CubeRotations();
  /// The rotation with rotation vector close to v: the unit quaternion of (1, v / 2)
  /// normalised (a Cayley-type map built from + * / and sqrt only, so bit-identical on
  /// every IEEE platform): axis v / |v|, angle 2 atan(|v| / 2), which is |v| to within
  /// |v|^3 / 12.
  static Eigen::Quaterniond SmallRotation(const Eigen::Vector3d& v);

  /// kind kUniform ignores `references`; kAligned needs at least one (aborts otherwise);
  /// each must be a unit quaternion. Aborts on fractions outside [0, 1] or a perturbation
  /// radius <= 0.
  AlignedRotationSampler(RotationSampler kind, std::span<const Eigen::Quaterniond> references,
                         AlignedRotationSettings settings = {});

  /// One rotation. Draws, in order: for kAligned one Uniform01 (aligned or uniform); if
  /// aligned, one UniformIndex over the set, one Uniform01 (exact or perturbed), and for a
  /// perturbation the rotation vector's coordinates x, y, z (each one Uniform01, the triple
  /// redrawn until it lies in the ball); if uniform, Rng::UniformRotation. kUniform:
  /// Rng::UniformRotation only (the same stream as without this sampler).
  Eigen::Quaterniond Sample(Rng& rng) const;

  RotationSampler Kind() const { return kind_; }
  /// The assembly-aligned set (empty for kUniform).
  const std::vector<Eigen::Quaterniond>& AlignedSet() const { return aligned_; }

 private:
  RotationSampler kind_;
  AlignedRotationSettings settings_;
  double max_perturbation_rad_ = 0.0;
  std::vector<Eigen::Quaterniond> aligned_;
};

}  // namespace nudge
