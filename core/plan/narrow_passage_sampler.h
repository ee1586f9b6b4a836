#pragma once
// Shots in narrow passages (PlannerOptions::narrow_sampler, beyond the paper): with
// probability kShare a shot's robot pose is drawn by a test that accepts poses near the
// boundary of the robot's free space, or in a passage between two obstacles, instead of
// uniformly. Why: RRT's shots pull the tree towards the large Voronoi regions of open
// space; a passage the robot fits only at a few poses (the alpha puzzle's twist,
// bugtrap's exit, a slot the robot must turn in) has a tiny volume, so a uniform shot lands
// in it almost never and the tree reaches it only by chance.
// - kGaussian (Boor, Overmars, van der Stappen: "The Gaussian sampling strategy for
//   probabilistic roadmap planners", ICRA 1999): q1 drawn as a normal shot, q2 a
//   perturbation of q1 (below); when exactly one of them is blocked, the free one is the
//   shot: a free pose within the perturbation's reach of an obstacle.
// - kBridge (Hsu, Jiang, Reif, Sun: "The bridge test for sampling narrow passages with
//   probabilistic roadmap planners", ICRA 2003): q1 and q2 as above; when both are blocked
//   and their midpoint (ConfigSpace::Interpolate at 0.5, the robot only) is free, the
//   midpoint is the shot: a free pose between two obstacles.
// Blocked means touching a passive part: active parts can move within their play, so at
// their rest poses they do not make a passage (the shot's offsets are the normal shot's,
// drawn by the obstacle sampler). The perturbation: the position moved uniformly in a ball
// of radius kReach x R (R the robot's bounding radius), the rotation turned by a rotation
// vector uniform in the ball of radius kReach (radians): no robot point moves more than
// about 2 kReach R, a scale of the robot itself, not of any scene. Up to kTries tests per
// shot; when none passes, the last q1 is the shot (it is a normal shot).
//
// Determinism: the draws come from the planner's Rng in a fixed order (one Uniform01 for
// the share; per try q1 as StateSampler::SampleSpace draws it, then the perturbation's
// position and rotation vector).

#include <cstdint>
#include <span>

#include "core/scene/planner_options.h"
#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/configuration.h"
#include "core/plan/state_sampler.h"
#include "core/util/rng.h"

namespace nudge {

class NarrowPassageSampler {
 public:
  static constexpr double kShare = 0.5;  ///< share of the shots that try the test
  static constexpr int kTries = 32;      ///< tests per shot at most
  static constexpr double kReach = 0.25;  ///< perturbation, x R and in radians

  NarrowPassageSampler(const ConfigSpace& space, NarrowSampler kind);

  /// A shot: base.SampleSpace(rng, tree), or (kind not kOff, with probability kShare) the
  /// first pose that passes the test, as above. Adds the collision queries made to `checks`.
  Configuration Sample(Rng& rng, StateSampler& base, std::span<const Configuration> tree,
                       CollisionChecker& checker, std::uint64_t& checks) const;

 private:
  bool Blocked(CollisionChecker& checker, const Configuration& q, std::uint64_t& checks) const;
  Configuration Perturbed(Rng& rng, const Configuration& q) const;

  ConfigSpace space_;
  NarrowSampler kind_;
};

}  // namespace nudge
