#pragma once
// Shortening of a valid path (the first step after a solution, core/path/path_postprocess.h).
//
// Random shortcuts (as OMPL's PathSimplifier::shortcutPath): two points are drawn uniformly
// by robot arc length along the path (core/path/path_length.h); when they lie on different
// segments, i at fraction t_a and j at t_b, the path between them is replaced by the
// straight motion c_a -> c_b, where c_a = Interpolate(path[i], path[i + 1], t_a) and c_b
// likewise (a point within `resolution` of a waypoint, in robot distance, snaps to it).
// With teleportation the configuration c_b carries path[j + 1]'s offsets, so the new
// motion c_a -> c_b moves the active parts to those offsets for every t > 0, as any segment
// does; with linear interpolation the offsets of c_a and c_b are interpolated too. A
// shortcut is kept only if it makes the robot path strictly shorter and each of the new
// segments path[i] -> c_a, c_a -> c_b, c_b -> path[j + 1] is free (CheckMotion at
// `resolution`, checked in path order). When they are not, the shortcut is tried once
// more carrying the offsets: the robot makes the same straight motion from c_a with the
// parts kept at c_a's offsets, to c_b's robot pose, where the parts jump to c_b's offsets
// with the robot at rest (as the planner's goal connection does); same robot length, one
// more waypoint. Then a deterministic pass removes every waypoint whose neighbours connect
// directly (never longer, by the triangle inequality).
//
// Keeps the path valid at `resolution` (core/path/path_verifier.h) if it was, keeps its first
// and last configurations, and never makes it longer. Reproducible: the draws come from
// the given Rng only (two Uniform draws per attempt).

#include <cstddef>
#include <cstdint>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/plan_result.h"
#include "core/util/rng.h"
#include "core/util/work_budget.h"

namespace nudge {

struct ShortcutOptions {
  /// Random shortcut attempts; 0: 50 + 5 per waypoint of the input, at most 600.
  int attempts = 0;
  /// Stop the random attempts after this many failures in a row (> 0).
  int max_failures_in_a_row = 80;
  /// Run the waypoint-removal pass after the random attempts.
  bool remove_waypoints = true;
};

struct ShortcutStats {
  int attempts = 0;             ///< random attempts made
  int accepted = 0;             ///< random shortcuts kept
  int carried = 0;              ///< of them, kept by carrying the offsets
  int waypoints_removed = 0;    ///< by the removal pass
  std::size_t waypoints_before = 0;
  std::size_t waypoints_after = 0;
  double length_before = 0.0;   ///< RobotPathLength
  double length_after = 0.0;
  std::uint64_t motion_checks = 0;
  std::uint64_t poses_checked = 0;
};

/// Shortens `path` in place (see the header comment). Stops early, leaving a valid path,
/// when `budget` is exhausted, its stop interrupted included (asked before each random
/// attempt and each waypoint of the removal pass, with this call's motion checks).
ShortcutStats ShortcutPath(CollisionChecker& checker, const ConfigSpace& space, Path& path,
                           double resolution, Rng& rng, const ShortcutOptions& options = {},
                           const WorkBudget& budget = WorkBudget());

}  // namespace nudge
