#pragma once
// Zeroing the displacement of a part the path need not move (after displacement
// minimisation, core/path/path_postprocess.h). The minimiser (core/path/displacement_minimiser.h)
// only shrinks offsets along a fixed robot path: where the robot passes close to a part
// that part keeps moving out of its way, although the robot passing a little further off
// would leave it alone. This step moves the robot instead, locally, and keeps the change
// only if the path stays valid and no other part moves further.
//
// Contract: for one active part with a non-zero offset, its offsets are set to 0 and the robot poses
// that then touch it are pushed off it (in place, or at configurations inserted on a
// segment; a passive part touched inside a walked segment is pushed off the same way). The
// attempt is kept only when every segment it walked is free at `resolution`
// and at `fine_resolution`, no other part's largest displacement grew, and it used at most
// `max_pushes` moves and 4 n + 256 configurations (n: before the attempt); otherwise the
// path is left as it was. Start and goal never move. `ceiling` (the path before
// minimisation, for core/path/path_repair.h) is kept parallel: the same insertions (offsets
// interpolated as the path's) and the same robot poses.
//
//   5. when the attempt fails (not for the budget or the interrupt) and rotations are on, a
//      second attempt runs on the path with the robot turned upright (the nearer of the
//      start's and the goal's rotations) at every interior configuration of the stretch
//      where p is displaced, one more either side, where that pose touches nothing but p
//      at rest (a pose the tilt alone keeps from being pushed off p is the one to turn;
//      step 2 pushes it off p); the segments of those configurations are walked too. A tilt the search
//      happened to give the robot is what keeps it against a part in a narrow passage
//      that it passes upright. Kept on the same terms as 4.
// ZeroDisplacements tries every active part with a non-zero offset, in slot order, in
// passes until one zeroes none (at most 3: a part zeroed later in a pass can leave room for
// one that failed before it).
// Limits: asks `budget` (core/util/work_budget.h, with this call's motion checks; its stop's
// interrupt included) before each segment check and push; when it stops it the attempt under way
// is undone, so the path stays as valid as it came. Deterministic: no random draws, every
// choice in a fixed order. The steps and the push: docs/algorithms.md, "Zeroing a part's
// displacement".

#include <cstddef>
#include <cstdint>
#include <functional>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/depth_query.h"
#include "core/space/plan_result.h"
#include "core/util/work_budget.h"

namespace nudge {

struct ZeroingOptions {
  /// Resolution of the walk (scene units); <= 0: resolution / 10.
  double fine_resolution = 0.0;
  /// Pushes per part; <= 0: 2 n + 64 (n: configurations before the attempt).
  int max_pushes = 0;
  /// A push's search reaches at most this times the part's largest removed offset (plus
  /// 8 fine steps); the margin comes on top, and a shift like a neighbour's (the header
  /// comment) is as long as that neighbour's.
  double reach = 4.0;
  /// Try rotations when no translation clears a pose.
  bool rotations = true;
};

struct ZeroingStats {
  std::size_t parts_tried = 0;     ///< parts with a non-zero offset that an attempt was made for (first pass)
  std::size_t parts_zeroed = 0;    ///< of them, left with every offset 0
  std::size_t pushes = 0;          ///< robot poses pushed or offsets carried over a jump, attempts kept
  std::size_t rotation_pushes = 0; ///< of them, by a rotation
  std::size_t configurations_inserted = 0;  ///< in the attempts kept
  /// Second attempts (the robot turned upright about the part first), and of them kept.
  std::size_t second_attempts = 0;
  std::size_t upright_zeroed = 0;
  std::uint64_t motion_checks = 0; ///< CheckMotion calls, all attempts
  std::uint64_t pose_queries = 0;  ///< single-pose collision queries, all attempts
  /// The budget (its stop's interrupt included) ended an attempt (undone), or the pass
  /// before it had tried every part still moved; the path is still valid (report.json's
  /// postprocess.zeroing.cut_short).
  bool ended_early = false;
};

/// Tries to zero the offsets of slot `slot` in `path` (valid at `resolution`), see the
/// header comment; returns whether it did (then `path` and `ceiling` changed). `analyser`
/// may be null (then no escape-direction candidate); it must come from a scene with the
/// checker's active parts in the same order. Adds its counts into `stats`.
bool ZeroPartDisplacement(CollisionChecker& checker, const ConfigSpace& space, Path& path, Path& ceiling,
                          std::size_t slot, double resolution, const ZeroingOptions& options,
                          PenetrationDepthAnalyser* analyser, const WorkBudget& budget, ZeroingStats& stats);

/// ZeroPartDisplacement for every active part with a non-zero offset along `path` (also
/// one below the resolution: a part the path need not move ends at exactly 0), in slot
/// order. `analyser` (may be empty, or answer null) is asked at most
/// once, when the first attempt starts.
ZeroingStats ZeroDisplacements(CollisionChecker& checker, const ConfigSpace& space, Path& path, Path& ceiling,
                               double resolution, const ZeroingOptions& options = {},
                               const std::function<PenetrationDepthAnalyser*()>& analyser = {},
                               const WorkBudget& budget = WorkBudget());

}  // namespace nudge
