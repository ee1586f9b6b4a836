#pragma once
// Whether a path is valid, checked at a given resolution, and where it is not.
//
// A path is valid at resolution r when
// - every configuration is a point of the space (ConfigSpace::Satisfies: position inside
//   the bounds, each offset inside its ball),
// - the robot touches nothing at the first configuration (CollisionChecker::InCollision),
// - every segment i, path[i] to path[i + 1], is free under the space's interpolation mode
//   at resolution r (CollisionChecker::CheckMotion, which checks the poses t = k / n,
//   k = 1..n, and with teleportation the jump pose, path[i]'s robot pose with
//   path[i + 1]'s offsets, core/space/interpolation.h; so every configuration after the first is
//   checked as a segment's end).
// This is what the planner guarantees of its raw path at its resolution; before a path is
// reported it is verified again at ten times finer resolution (core/path/path_postprocess.h),
// where a discretely checked path can still collide (OMPL's checking let 9 of 87 solved
// paths through with colliding intermediate states at 10x finer steps).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/contact_set.h"
#include "core/space/plan_result.h"

namespace nudge {

/// One place where a path fails.
struct PathDefect {
  enum class Kind {
    kOutsideSpace,        ///< configuration `index` is not a point of the space
    kStartInCollision,    ///< the robot touches `contacts` at configuration 0
    kSegmentInCollision,  ///< segment `index` (path[index] to path[index + 1]) touches `contacts`
  };
  Kind kind = Kind::kSegmentInCollision;
  std::size_t index = 0;
  double fraction = 0.0;  ///< t in [0, 1] of the first pose in contact (segments only; 0: the jump pose)
  ContactSet contacts;    ///< parts touched there (empty for kOutsideSpace)
};

struct PathVerification {
  bool valid = true;   ///< never when cut_short
  /// A motion check was ended by the checker's stop (MotionCheck::cut_short): the path is
  /// neither valid nor known to fail; the verification stopped there.
  bool cut_short = false;
  std::vector<PathDefect> defects;   ///< every failing configuration and segment, in path order
  std::uint64_t motion_checks = 0;   ///< CheckMotion calls
  std::uint64_t poses_checked = 0;   ///< poses queried by them (plus the start)
};

/// Checks every configuration and segment of `path` at `resolution` (> 0) under
/// space.InterpolationMode(). An empty path is invalid (no defect can name it: `defects`
/// stays empty); a single configuration is checked alone. `checker` must have been built
/// from the scene the space was built from.
PathVerification VerifyPath(CollisionChecker& checker, const ConfigSpace& space, const Path& path,
                            double resolution);

}  // namespace nudge
