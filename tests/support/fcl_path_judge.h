#pragma once
// An independent judge of a planned path (issue 18): FCL re-checks every pose of the path
// at ten times the planner's resolution, so that a bug shared by the planner and its own
// motion check (the step count, the interpolation, Bullet's answer) cannot pass a path
// through a wall unseen.
//
// Between the path and FCL there is no product code but the scene's geometry as loaded
// (meshes in their local frames, part poses, plays): the judge places the meshes itself
// (robot: rotation * p + position; a part: its pose, then its offset added in the world,
// one offset per part of play > 0 in file order), interpolates itself (robot linear in
// position and slerp in rotation; offsets jump to the target for t > 0 with teleportation,
// plus the jump pose "robot still at the start, offsets already the target's", or move
// linearly), and counts its own steps: n = ceil(sweep / (resolution / 10)) with sweep =
// |translation| + robot radius * rotation angle (+ the largest offset change when linear).
// A step count that is not finite or would take the path over kMaxPoses fails the verdict;
// it is never clamped, because a clamped count is how a path through a wall got "solved".
//
// At every pose the robot is checked against every part with the scene's semantics
// (../shared/SCENE-FORMAT.md): FCL collide (BVHModel<OBBRSS>), then FCL distance below
// the contact tolerance (touching counts), then solid containment for closed meshes (the
// robot wholly inside a closed part, or a part wholly inside a closed robot), by a
// ray-parity test of one vertex written here. Closedness is the judge's own: every
// undirected edge shared by an even number of distinct triangles after welding vertices by
// exact position.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/space/plan_result.h"
#include "core/scene/planner_options.h"
#include "core/scene/scene.h"

namespace nudge::judge {

/// The judge's answer on a path: free, or the first bad pose in path order and the first
/// part (in file order) it touches there.
struct PathVerdict {
  bool free = true;
  std::string failure;       ///< empty when free; else the segment, t, pose and part or the reason
  std::size_t segment = 0;   ///< the segment path[segment] -> path[segment + 1] (0 for path[0])
  double t = 0.0;            ///< fraction along it of the bad pose (0: path[0] or the jump pose)
  bool jump_pose = false;    ///< the bad pose is the segment's teleportation jump pose
  std::string part;          ///< the part touched; empty when the path could not be judged
  std::uint64_t poses = 0;   ///< poses checked
};

class FclPathJudge {
 public:
  static constexpr double kFiner = 10.0;                 ///< judge resolution = planner's / 10
  /// Poses per path; more fails the verdict. A pose costs 0.3 to 300 us (the most for
  /// fig1-screws' pentagon inside its housing), so a million is what a test may wait for;
  /// the tests' longest raw paths took 41,000 when this was written.
  static constexpr std::uint64_t kMaxPoses = 1'000'000;

  /// Builds FCL models of the robot and every part. contact_tolerance: the planner's
  /// (CollisionChecker::ContactTolerance()); nullopt: the scene format's default,
  /// 1e-9 times the diagonal of the box holding every part and the robot at start and goal,
  /// computed here.
  explicit FclPathJudge(const Scene& scene, std::optional<double> contact_tolerance = std::nullopt);
  ~FclPathJudge();
  FclPathJudge(const FclPathJudge&) = delete;
  FclPathJudge& operator=(const FclPathJudge&) = delete;

  /// Judges every pose of `path` as the planner promises it free under `mode`, sampled at
  /// planner_resolution / kFiner.
  PathVerdict Judge(const Path& path, ObstacleInterpolation mode, double planner_resolution) const;

  double ContactTolerance() const;
  /// The parts of play > 0 in file order: the names of a configuration's offsets.
  std::vector<std::string> ActivePartNames() const;

 private:
  struct Geometry;
  std::unique_ptr<Geometry> geometry_;
};

}  // namespace nudge::judge
