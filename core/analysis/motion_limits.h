#pragma once
// The resolution of a run, refused up front when it is too fine for the scene.
//
// CollisionChecker::CheckMotion samples a motion at MotionSteps poses and never checks
// more than kMaxMotionPoses (core/space/interpolation.h): a motion that needs more is not free.
// A resolution at which some motion of the scene would need more is refused before any
// planning, with a message naming what set it: `--resolution`, the scene's
// `planner.resolution` (file:line), or, for the default resolution (DefaultResolution,
// core/plan/planner.h), the part whose play / 10 it is (`parts[i].play` at its line, or
// `--active`) or the robot whose radius / 100 it is (`robot.scale`, else `robot.mesh`).
//
// The longest motion any step of a run can make (LongestMotion): the robot's reference
// point stays in the bounds (ConfigSpace::Satisfies, up to its tolerance) and a rotation
// turns at most pi, so no robot point moves more than the bounds' diagonal plus pi times
// the robot's bounding radius (MotionSweepBound); with linear obstacle interpolation an
// offset changes by at most twice the largest play on top. The finest checks of a run are
// at resolution / FinestCheckFactor() (the 10x re-verification and its repair, the local
// optimiser's and displacement zeroing's fine checks); the penetration pass samples at
// the resolution itself.

#include <optional>
#include <string>

#include "core/scene/planner_options.h"
#include "core/scene/scene.h"

namespace nudge {

/// How many times finer than the resolution a run's finest motion checks are (10: the
/// re-verification factor of core/path/path_postprocess.h and core/analysis/local_optimiser.h).
int FinestCheckFactor();

/// The bound on any motion's MotionSweepBound in `scene` under `mode` (header comment),
/// scene units; grown by 1e-6 for the tolerances ConfigSpace allows (1e-9 relative).
double LongestMotion(const Scene& scene, ObstacleInterpolation mode);

/// The finest resolution at which LongestMotion, checked FinestCheckFactor() times finer,
/// needs at most kMaxMotionPoses poses.
double FinestResolution(const Scene& scene, ObstacleInterpolation mode);

/// What set a run's resolution: where to point a message about it.
struct ResolutionOrigin {
  std::string file;          ///< the scene file, or "" for a command-line option
  std::optional<int> line;   ///< 1-based line of `key` in `file`
  std::string key;           ///< "--resolution", "planner.resolution", "parts[1].play",
                             ///< "--active", "robot.scale", "robot.mesh", ...
  /// How the key gave the resolution, e.g. "the default resolution, play / 10 of part
  /// \"pin\""; "" when the key is the resolution itself.
  std::string how;
};

/// Where the resolution options.resolution.value_or(DefaultResolution(scene)) of a run
/// comes from: `--resolution` when resolution_on_command_line; the scene's
/// `planner.resolution` when options.resolution is it; else the default's binding term.
/// `plays_key`: when not empty, the option that set every active part's play (a study's
/// `--plays` level), named instead of the parts' keys.
ResolutionOrigin OriginOfResolution(const Scene& scene, const PlannerOptions& options,
                                    bool resolution_on_command_line,
                                    const std::string& plays_key = "");

/// Throws InputError at `origin` when `resolution` is not a finite number > 0, or when
/// it is finer than FinestResolution(scene, mode) (the message gives both, the longest
/// motion and the poses it would need).
void CheckResolution(const Scene& scene, ObstacleInterpolation mode, double resolution,
                     const ResolutionOrigin& origin);

/// options.resolution.value_or(DefaultResolution(scene)), checked by CheckResolution at
/// OriginOfResolution(scene, options, resolution_on_command_line, plays_key).
double CheckedResolution(const Scene& scene, const PlannerOptions& options,
                         bool resolution_on_command_line, const std::string& plays_key = "");

/// A note for `plan` and `check` when `--active` gave the play that sets the default
/// resolution (play / 10) finer than the robot's radius / 100 would be: the search then
/// checks finer and may take much longer (issue 22: alpha-1.5 with `--active world:1`
/// went from 0.69 s to a timeout, said only in report.json). "" otherwise.
std::string ActiveResolutionNote(const Scene& scene, const PlannerOptions& options, const ResolutionOrigin& origin);

/// One line for `nudge check`: the resolution, what set it, and the finest allowed.
std::string DescribeResolution(const Scene& scene, const PlannerOptions& options,
                               const ResolutionOrigin& origin);

}  // namespace nudge
