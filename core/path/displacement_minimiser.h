#pragma once
// Displacement minimisation (after shortcutting, core/path/path_postprocess.h): shrinks each
// active part's offset at each configuration of a valid path as far as the path stays
// valid, so that the displacement reported is what this path needs, not what the sampler
// happened to pick. A part whose offsets all shrink to zero was not needed by the path.
//
// For each configuration j and active part p with a non-zero offset o, in order:
//   1. try o = 0;
//   2. per axis x, y, z with a non-zero component: try that component 0, else bisect it
//      between 0 (known to fail) and its value (known valid);
//   3. bisect a scale factor s in [0, 1] of the whole offset (o -> s o);
//   4. (first pass only, `seeds`) restart 2 and 3 from other valid starting points no
//      longer than the result of 3: that length along each of +-x, +-y, +-z, and the
//      part's offsets at the other configurations; keep the shortest result. This gets out
//      of the local minima of 2 and 3 when the sampler pointed the offset the wrong way
//      (a tab pushed along the robot's travel instead of into the wall).
// Bisection stops when the bracket is below `tolerance` in scene units; the valid end is
// kept, so every accepted change keeps the path valid. Passes over the whole path repeat
// until one changes no offset by more than the tolerance, or `max_passes` ran.
//
// Validity is that of core/path/path_verifier.h at `resolution`, re-checked only where the
// change can matter: changing configuration j's offset of part p changes only the robot's
// contacts with part p, at configuration j (j = 0: the start query) and on the segments
// that use that offset: with teleportation only segment j - 1 (its poses t > 0 carry
// path[j]'s offsets, and segment j's carry path[j + 1]'s), with linear interpolation
// segments j - 1 and j. With teleportation the poses checked do not depend on the offsets,
// so those segments are re-checked against part p alone (CollisionChecker::TouchesPart at
// exactly CheckMotion's poses); with linear interpolation the step count depends on the
// offsets and the whole segment is re-checked with CheckMotion.
//
// The result is a local minimum of these moves: exact (to the tolerance) when what limits
// a part is one constraint along an axis or along the offset's own direction, an upper
// bound on what the path needs otherwise. Deterministic: no random draws.

#include <atomic>
#include <cstddef>
#include <cstdint>

#include "core/space/collision_checker.h"
#include "core/space/config_space.h"
#include "core/space/plan_result.h"
#include "core/util/work_budget.h"

namespace nudge {

struct MinimiserOptions {
  int max_passes = 4;       ///< >= 1
  bool seeds = true;        ///< step 4
  /// Bisection bracket, scene units; <= 0: resolution / 20.
  double tolerance = 0.0;
};

struct MinimiserStats {
  int passes = 0;
  std::uint64_t evaluations = 0;     ///< candidate offsets checked
  std::uint64_t motion_checks = 0;   ///< segment re-checks (CheckMotion or per-part)
  std::uint64_t poses_checked = 0;   ///< collision queries made by them
  std::size_t offsets_zeroed = 0;    ///< (configuration, part) offsets set to exactly 0
  std::size_t offsets_shrunk = 0;    ///< offsets made shorter but not 0 (counted once per pass)
  double tolerance = 0.0;            ///< the tolerance used
};

/// Minimises the offsets of `path` in place (see the header comment). `path` must be
/// valid at `resolution` (core/path/path_verifier.h) for the result to be; only offsets change,
/// never the robot's poses or the number of configurations. Stops early, leaving a valid
/// path, when `budget` is exhausted, its stop interrupted included (asked before each
/// (configuration, part), with this call's motion checks); offsets not reached by then keep
/// their values, so the displacements are then upper bounds of what the path needs.
MinimiserStats MinimiseDisplacements(CollisionChecker& checker, const ConfigSpace& space,
                                     Path& path, double resolution,
                                     const MinimiserOptions& options = {},
                                     const WorkBudget& budget = WorkBudget());

}  // namespace nudge
