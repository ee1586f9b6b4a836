#pragma once
// OMPL's RRTConnect with an FCL state validity checker on a scene with no active parts:
// the reference planner `nudge-bench ompl` compares nudge's planner against (benchmark
// only; nothing outside tools/bench/ links OMPL).
//
// The problem is the one nudge plans (OMPL.app's SE3 rigid-body problem):
// - space: ompl::base::SE3StateSpace, position bounds = scene.bounds, rotation free;
//   distance OMPL's default (|dp| + acos|q_a . q_b|, subspace weights 1);
// - validity: the robot's mesh and every part's mesh as fcl::BVHModel<fcl::OBBRSS<double>>
//   built from the scene's triangles (parts at their poses), fcl::collide with the default
//   request (first contact); a state is valid when the robot touches no part. Plain FCL
//   surface contact, as OMPL.app does (no contact tolerance, no solid semantics);
// - motion validation: OMPL's DiscreteMotionValidator. Its step count is
//   CompoundStateSpace::validSegmentCount = the MAX over the two subspaces of
//   ceil(subspace distance / subspace longest valid segment). The fractions are set per
//   subspace from nudge's resolution `res` (scene units; core/space/interpolation.h's
//   MotionSteps = ceil((|dp| + R * angle) / res), R the robot's bounding radius):
//     R^3:  fraction = res / (R^3 extent = bounds diagonal)  -> segment length res,
//     SO(3): fraction = res / (pi R)   (SO(3) distance = angle / 2, extent pi / 2)
//            -> a step turns the robot by res / R, so no point moves more than res.
//   A pure translation or a pure rotation is thus checked at exactly nudge's step count;
//   a mixed motion gets max(translation steps, rotation steps) instead of their sum, so a
//   robot point may move up to 2 res between two of OMPL's checks (never more).
//   Without a resolution, OMPL's own default: each subspace's fraction 0.01 of its extent.
// - RRTConnect's range: OMPL's default (0.2 x the space's maximum extent) unless given.
// - seeds: the planner's only random source is its state sampler; a SeededSe3Sampler
//   (uniform position in the bounds, uniform rotation) is installed with
//   RNG::setLocalSeed(seed folded to 32 bits, never 0), so a run is reproducible from its
//   seed alone.
// Time: the wall-clock time of planner->solve() (its lazy setup included), the FCL trees
// built beforehand (once per scene, as nudge's checker).
//
// Scenes with k > 0 active parts: the naive augmented space (what a designer would write
// with OMPL alone, issue 20's "Active-obstacle problems OMPL cannot do"):
// - space: ompl::base::CompoundStateSpace SE3 x (R^3)^k, subspace weights 1, each R^3 the
//   world-frame offset of one active part (Scene::ActivePartIndices() order) with bounds
//   [-play, play] per axis; start and goal: the robot's start / goal pose, every offset 0;
// - validity: the robot against every passive part at its pose and every active part at
//   its pose translated by its offset, as above (active parts are never checked against
//   each other or the passive parts, core/space/collision_checker.h), and each offset
//   inside the ball of radius play (|offset| <= play), the box corners being outside;
// - motions: straight lines in the compound space (an active part slides along with the
//   robot; nudge's teleportation is not something OMPL knows); each R^3's longest valid
//   segment is `res` as for the robot's position (fraction res / (2 sqrt(3) play)), so the
//   step count is the max of the robot's and every part's;
// - sampling: the SE(3) component as above, each offset uniform in its box (the ball
//   constraint rejects the corners), each component from its own seeded RNG.

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/pose.h"
#include "core/scene/scene.h"

namespace nudge::bench {

struct OmplRunResult {
  bool solved = false;       ///< an exact solution within the time limit
  double time_s = 0.0;
  std::vector<Pose> path;    ///< RRTConnect's raw path (not simplified), start to goal
  std::vector<std::vector<Eigen::Vector3d>> offsets;  ///< per path state, the active parts' offsets
  bool invalid_endpoint = false;  ///< start or goal (offsets 0) is not valid: nothing planned
  std::uint64_t validity_checks = 0;  ///< state validity checker calls
  std::uint64_t motion_checks = 0;    ///< checkMotion calls (valid + invalid)
};

/// How the motion validator was configured (for the report).
struct OmplResolution {
  double position_fraction = 0.0;   ///< R^3 longest valid segment fraction
  double rotation_fraction = 0.0;   ///< SO(3) longest valid segment fraction
  double position_segment = 0.0;    ///< the resulting R^3 segment length (scene units)
  double rotation_segment = 0.0;    ///< the resulting SO(3) segment (OMPL distance = angle / 2)
  double range = 0.0;               ///< RRTConnect's range as used
};

class OmplRrtConnect {
 public:
  /// Builds the FCL geometry of `scene` and its space (SE(3), or the augmented space when
  /// the scene has active parts, see above). resolution > 0 as above, or
  /// nullopt for OMPL's default fractions; range: RRTConnect's range, nullopt for OMPL's
  /// default.
  OmplRrtConnect(const Scene& scene, std::optional<double> resolution, std::optional<double> range);
  ~OmplRrtConnect();
  OmplRrtConnect(const OmplRrtConnect&) = delete;
  OmplRrtConnect& operator=(const OmplRrtConnect&) = delete;

  /// OMPL's validity checker at the robot pose `robot` with the active parts at `offsets`
  /// (one per active part), counted in no run: cross-checks the two planners' checkers.
  bool IsValid(const Pose& robot, const std::vector<Eigen::Vector3d>& offsets) const;

  /// One run from scene.robot.start to scene.robot.goal with a fresh planner, ended by
  /// time_limit_s of wall-clock time, or, when `stop` is given, when it is raised instead
  /// (a CpuClockAlarm's flag: tools/bench/cpu_clock_alarm.h).
  OmplRunResult Solve(std::uint64_t seed, double time_limit_s, const std::atomic<bool>* stop = nullptr);
  const OmplResolution& Resolution() const { return resolution_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  OmplResolution resolution_;
};

}  // namespace nudge::bench
